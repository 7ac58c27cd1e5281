#include "ehsa/prognosis/rul_summary.hpp"

#include <cmath>
#include <limits>

namespace ehsa::prognosis {

core::Status validate(const RulSummaryConfig& c) noexcept {
  if (!std::isfinite(c.interval_lower_quantile) || !std::isfinite(c.interval_upper_quantile) ||
      !std::isfinite(c.histogram_bin_width))
    return core::Status::kNotFinite;
  if (!(c.interval_lower_quantile > 0.0) || !(c.interval_upper_quantile < 1.0) ||
      !(c.interval_lower_quantile < c.interval_upper_quantile))
    return core::Status::kInvalidArgument;
  if (!(c.histogram_bin_width > 0.0)) return core::Status::kInvalidArgument;
  if (c.histogram_bins == 0) return core::Status::kInvalidArgument;
  if (c.histogram_bins > RulSummary::kMaxHistogramBins) return core::Status::kCapacityExceeded;
  return core::Status::kOk;
}

core::Status summarize_failure_pmf(const double* pmf, std::size_t count, double mass_beyond,
                                   double dt, const RulSummaryConfig& config,
                                   RulSummary& out) noexcept {
  if (pmf == nullptr || count == 0) return core::Status::kEmpty;
  if (!std::isfinite(dt) || !(dt > 0.0) || !std::isfinite(mass_beyond) || mass_beyond < 0.0)
    return core::Status::kInvalidArgument;
  const core::Status s = validate(config);
  if (s != core::Status::kOk) return s;

  RulSummary r;
  r.histogram_bin_width = config.histogram_bin_width;
  r.histogram_bins = config.histogram_bins;
  r.horizon = static_cast<double>(count - 1) * dt;
  r.mass_beyond_horizon = mass_beyond;
  double within = 0.0, first_moment = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const double rul = static_cast<double>(k) * dt;
    within += pmf[k];
    first_moment += rul * pmf[k];
    const double b = std::floor(rul / config.histogram_bin_width);
    if (b < static_cast<double>(config.histogram_bins))
      r.histogram[static_cast<std::size_t>(b)] += pmf[k];
    else
      r.histogram_overflow += pmf[k];
  }
  r.mass_within_horizon = within;
  r.mean = within > 0.0 ? first_moment / within : std::numeric_limits<double>::quiet_NaN();

  const double total = within + mass_beyond;
  if (!(total > 0.0)) return core::Status::kDegenerate;
  const double inf = std::numeric_limits<double>::infinity();
  const double targets[3] = {0.5 * total, config.interval_lower_quantile * total,
                             config.interval_upper_quantile * total};
  double* results[3] = {&r.median, &r.interval_lower, &r.interval_upper};
  for (std::size_t q = 0; q < 3; ++q) {
    *results[q] = inf;
    double cum = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
      cum += pmf[k];
      if (cum >= targets[q]) {
        *results[q] = static_cast<double>(k) * dt;
        break;
      }
    }
  }
  out = r;
  return core::Status::kOk;
}

}  // namespace ehsa::prognosis
