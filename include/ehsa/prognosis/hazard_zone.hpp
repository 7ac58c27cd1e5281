#pragma once
// Hazard zone of the long-term prediction (seed 001 sec. 6.2; Acuna & Orchard 2018): the
// failure threshold is a random variable with a pdf on [lower, upper]; h(x) = P(threshold <= x)
// is the probability that a particle whose fault indicator is x is in the hazard zone.
// Allocation-free; the truncated-normal cdf is tabulated at configure time so that the
// prediction's inner loop needs no erf().
#include <array>
#include <cstddef>
#include <cstdint>

#include "ehsa/core/status.hpp"

namespace ehsa::prognosis {

class HazardZone {
 public:
  // Table nodes for the truncated normal: 256 intervals. Linear interpolation of the cdf F has
  // error <= (upper - lower)^2 / 256^2 / 8 * max|F''|, max|F''| = phi(1) / (sd^2 Z) with
  // Z = Phi((upper - mean) / sd) - Phi((lower - mean) / sd).
  static constexpr std::size_t kTableIntervals = 256;

  enum class Kind : std::uint8_t { kNone, kUniform, kTruncatedNormal };

  // Uniform threshold on [lower, upper]; lower == upper is a crisp threshold: h(x) = [x >= lower].
  core::Status set_uniform(double lower, double upper) noexcept;
  // Normal(mean, sd) truncated to [lower, upper], lower < upper, sd > 0.
  core::Status set_truncated_normal(double mean, double sd, double lower, double upper) noexcept;

  bool configured() const noexcept { return kind_ != Kind::kNone; }
  Kind kind() const noexcept { return kind_; }
  double lower() const noexcept { return lower_; }
  double upper() const noexcept { return upper_; }

  // h(x) in [0, 1]: 0 below lower, 1 at or above upper, NaN -> 1 (an undefined state is
  // treated as failed rather than silently healthy).
  double probability(double x) const noexcept {
    if (!(x < upper_)) return 1.0;  // also catches NaN
    if (x < lower_) return 0.0;
    const double s = (x - lower_) * inv_step_;
    if (kind_ == Kind::kUniform) return s;
    std::size_t j = static_cast<std::size_t>(s);
    if (j >= kTableIntervals) j = kTableIntervals - 1;
    const double f = s - static_cast<double>(j);
    return cdf_[j] + f * (cdf_[j + 1] - cdf_[j]);
  }

 private:
  Kind kind_ = Kind::kNone;
  double lower_ = 0.0;
  double upper_ = 0.0;
  double inv_step_ = 0.0;  // uniform: 1 / (upper - lower); table: kTableIntervals / (upper - lower)
  std::array<double, kTableIntervals + 1> cdf_{};
};

}  // namespace ehsa::prognosis
