#pragma once
// Loop timing statistics: loop period, jitter (period - nominal) and engine step time, each as
// p50 / p99 / max. Samples go into buffers reserved at construction (the loop itself never
// allocates); beyond the capacity samples are still counted and the maxima stay exact, only the
// percentiles are then over the first `capacity` samples (reported as such).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ehsa::hil {

struct Percentiles {
  std::size_t count = 0;  ///< samples the percentiles are computed from
  double p50 = 0.0, p99 = 0.0, max = 0.0, min = 0.0, mean = 0.0;
};

// Nearest-rank percentile (the smallest sample with at least q of the samples <= it) of a
// sorted range; q in [0, 1]. Empty: 0.
double nearest_rank(const std::vector<double>& sorted, double q);
Percentiles summarize(std::vector<double> samples);

class LoopStats {
 public:
  LoopStats(std::size_t capacity, double nominal_period_s);

  // One iteration: measured period (s, <= 0 for the first, which has none) and step time (s).
  void record(double period_s, double step_s) noexcept;

  std::uint64_t iterations() const noexcept { return iterations_; }
  std::size_t capacity() const noexcept { return capacity_; }
  double nominal_period_s() const noexcept { return nominal_s_; }
  Percentiles period() const;
  Percentiles jitter() const;  ///< period - nominal (s), signed; max is the largest late value
  Percentiles step() const;
  double max_period_s() const noexcept { return max_period_s_; }
  double max_step_s() const noexcept { return max_step_s_; }

 private:
  std::size_t capacity_;
  double nominal_s_;
  std::vector<double> period_s_;
  std::vector<double> step_s_;
  std::uint64_t iterations_ = 0;
  double max_period_s_ = 0.0;
  double max_step_s_ = 0.0;
};

}  // namespace ehsa::hil
