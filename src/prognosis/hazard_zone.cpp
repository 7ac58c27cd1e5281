#include "ehsa/prognosis/hazard_zone.hpp"

#include <cmath>

namespace ehsa::prognosis {
namespace {
double std_normal_cdf(double z) noexcept { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }
}  // namespace

core::Status HazardZone::set_uniform(double lower, double upper) noexcept {
  if (!std::isfinite(lower) || !std::isfinite(upper)) return core::Status::kNotFinite;
  if (upper < lower) return core::Status::kInvalidArgument;
  kind_ = Kind::kUniform;
  lower_ = lower;
  upper_ = upper;
  // Crisp threshold: probability() returns 1 for x >= upper and 0 below, never reaching s.
  inv_step_ = upper > lower ? 1.0 / (upper - lower) : 0.0;
  return core::Status::kOk;
}

core::Status HazardZone::set_truncated_normal(double mean, double sd, double lower,
                                              double upper) noexcept {
  if (!std::isfinite(mean) || !std::isfinite(sd) || !std::isfinite(lower) ||
      !std::isfinite(upper))
    return core::Status::kNotFinite;
  if (!(sd > 0.0) || !(upper > lower)) return core::Status::kInvalidArgument;
  const double f_lo = std_normal_cdf((lower - mean) / sd);
  const double f_hi = std_normal_cdf((upper - mean) / sd);
  const double z = f_hi - f_lo;
  if (!(z > 0.0)) return core::Status::kInvalidArgument;  // bounds far out in one tail
  const double step = (upper - lower) / static_cast<double>(kTableIntervals);
  for (std::size_t j = 0; j <= kTableIntervals; ++j) {
    const double x = lower + step * static_cast<double>(j);
    cdf_[j] = (std_normal_cdf((x - mean) / sd) - f_lo) / z;
  }
  cdf_[0] = 0.0;
  cdf_[kTableIntervals] = 1.0;
  kind_ = Kind::kTruncatedNormal;
  lower_ = lower;
  upper_ = upper;
  inv_step_ = 1.0 / step;
  return core::Status::kOk;
}

}  // namespace ehsa::prognosis
