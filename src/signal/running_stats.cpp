#include "ehsa/signal/running_stats.hpp"

#include <cmath>

namespace ehsa::signal {

using core::Status;

Status RunningStats::update(double x) noexcept {
  if (!std::isfinite(x)) return Status::kNotFinite;
  ++n_;
  if (n_ == 1) {
    mean_ = x;
    m2_ = 0.0;
    min_ = x;
    max_ = x;
    return Status::kOk;
  }
  // Welford: the deviation from the old and from the new mean, so m2 only ever adds
  // non-negative products of small numbers.
  const double delta = x - mean_;
  mean_ += delta / static_cast<double>(n_);
  m2_ += delta * (x - mean_);
  if (x < min_) min_ = x;
  if (x > max_) max_ = x;
  return Status::kOk;
}

void RunningStats::reset() noexcept {
  n_ = 0;
  mean_ = 0.0;
  m2_ = 0.0;
  min_ = 0.0;
  max_ = 0.0;
}

double RunningStats::variance() const noexcept {
  return n_ < 2 ? 0.0 : m2_ / static_cast<double>(n_ - 1);
}

double RunningStats::population_variance() const noexcept {
  return n_ == 0 ? 0.0 : m2_ / static_cast<double>(n_);
}

double RunningStats::stddev() const noexcept { return std::sqrt(variance()); }

}  // namespace ehsa::signal
