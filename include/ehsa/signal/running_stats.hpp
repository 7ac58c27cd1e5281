#pragma once
// Running mean and variance by Welford's update (Welford 1962; Knuth TAOCP vol. 2, 4.2.2):
// numerically stable where the textbook sum(x^2) - n mean^2 cancels catastrophically (data
// with a large offset, e.g. a pressure of 2e7 Pa varying by a few Pa).
#include <cstdint>

#include "ehsa/core/status.hpp"

namespace ehsa::signal {

class RunningStats {
 public:
  // kNotFinite for NaN/Inf: the sample is refused and the statistics are unchanged.
  core::Status update(double x) noexcept;
  void reset() noexcept;

  std::uint64_t count() const noexcept { return n_; }
  double mean() const noexcept { return mean_; }  ///< 0 when empty
  // Sample variance (divisor n - 1); 0 when fewer than two samples.
  double variance() const noexcept;
  // Population variance (divisor n); 0 when empty.
  double population_variance() const noexcept;
  double stddev() const noexcept;  ///< sqrt(variance())
  double min() const noexcept { return min_; }  ///< 0 when empty
  double max() const noexcept { return max_; }  ///< 0 when empty

 private:
  std::uint64_t n_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;  // sum of squared deviations from the running mean
  double min_ = 0.0;
  double max_ = 0.0;
};

}  // namespace ehsa::signal
