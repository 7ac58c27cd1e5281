#pragma once
// Summary of a failure-time pmf P(T = k), k = 0..K (RUL = k dt), plus the mass beyond the
// horizon K (Acuna & Orchard 2018 via seed 001 sec. 6.2). Allocation-free, fixed capacity.
// Times (RUL values, the horizon, the bin width) are in the unit of the prediction step dt,
// whatever that is: the PHM engine predicts in flight hours, a test may use seconds. The fields
// carry no unit suffix for that reason.
//
// Conventions:
// - total mass = sum_k P(T = k) + mass_beyond_horizon (1 up to rounding for normalised weights).
// - mean is conditional on failure within the horizon: sum k dt P(k) / sum P(k); NaN when the
//   horizon holds no mass. mass_beyond_horizon says how much was left out of it.
// - quantiles (median, interval) are taken on the total mass: the smallest k dt with
//   cumulative mass >= q * total; +inf when the quantile lies beyond the horizon (the mass
//   there is real and is never dropped).
// - histogram bin b counts RUL in [b w, (b + 1) w); RUL at or beyond bins * w goes to
//   histogram_overflow (mass within the horizon) — mass_beyond_horizon is separate.
#include <array>
#include <cstddef>

#include "ehsa/core/status.hpp"

namespace ehsa::prognosis {

struct RulSummaryConfig {
  double interval_lower_quantile = 0.05;
  double interval_upper_quantile = 0.95;
  double histogram_bin_width = 0.0;  // RUL time per bin (> 0), same unit as dt
  std::size_t histogram_bins = 0;      // 1 .. kMaxHistogramBins
};

struct RulSummary {
  static constexpr std::size_t kMaxHistogramBins = 64;
  double mean = 0.0;            // (unit of dt)
  double median = 0.0;          // (unit of dt), +inf beyond the horizon
  double interval_lower = 0.0;  // (unit of dt)
  double interval_upper = 0.0;  // (unit of dt), +inf beyond the horizon
  double mass_beyond_horizon = 0.0;
  double mass_within_horizon = 0.0;
  double horizon = 0.0;              // K dt (unit of dt)
  double histogram_bin_width = 0.0;  // (unit of dt)
  std::size_t histogram_bins = 0;
  std::array<double, kMaxHistogramBins> histogram{};
  double histogram_overflow = 0.0;
};

core::Status validate(const RulSummaryConfig& config) noexcept;

// pmf: count = K + 1 values (k = 0..K), dt > 0.
core::Status summarize_failure_pmf(const double* pmf, std::size_t count, double mass_beyond,
                                   double dt, const RulSummaryConfig& config,
                                   RulSummary& out) noexcept;

}  // namespace ehsa::prognosis
