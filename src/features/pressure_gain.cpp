#include "ehsa/features/pressure_gain.hpp"

#include <cmath>

namespace ehsa::features {

using core::Status;

namespace {
bool positive_finite(double v) noexcept { return std::isfinite(v) && v > 0.0; }
}  // namespace

Status PressureGainFeature::configure(const PressureGainConfig& config) noexcept {
  if (!positive_finite(config.spool_band_m) || !positive_finite(config.max_rod_speed_m_s) ||
      !positive_finite(config.min_spool_spread_m) || !positive_finite(config.min_dp_spread_pa) ||
      config.min_samples < 3 ||
      (config.regression != GainRegression::kSpoolOnPressure &&
       config.regression != GainRegression::kPressureOnSpool) ||
      !positive_finite(config.max_dp_rate_pa_s) || !std::isfinite(config.dp_min_pa) ||
      !std::isfinite(config.dp_max_pa) || !(config.dp_min_pa < config.dp_max_pa)) {
    return Status::kInvalidArgument;
  }
  config_ = config;
  configured_ = true;
  begin(centre_m_);
  return Status::kOk;
}

void PressureGainFeature::begin(double spool_centre_m) noexcept {
  centre_m_ = std::isfinite(spool_centre_m) ? spool_centre_m : 0.0;
  x0_ = y0_ = 0.0;
  sx_ = sy_ = sxx_ = sxy_ = syy_ = 0.0;
  n_ = 0;
  skipped_ = 0;
}

Status PressureGainFeature::add(double spool_m, double dp_pa, double rod_speed_m_s,
                                double dp_rate_pa_s) noexcept {
  if (!configured_) return Status::kNotInitialized;
  if (!std::isfinite(spool_m) || !std::isfinite(dp_pa) || !std::isfinite(rod_speed_m_s) ||
      !std::isfinite(dp_rate_pa_s)) {
    return Status::kNotFinite;
  }
  if (std::fabs(spool_m - centre_m_) > config_.spool_band_m ||
      std::fabs(rod_speed_m_s) > config_.max_rod_speed_m_s || dp_pa < config_.dp_min_pa ||
      dp_pa > config_.dp_max_pa || std::fabs(dp_rate_pa_s) > config_.max_dp_rate_pa_s) {
    ++skipped_;
    return Status::kOk;
  }
  if (n_ == 0) {
    x0_ = spool_m;
    y0_ = dp_pa;
  }
  const double dx = spool_m - x0_;
  const double dy = dp_pa - y0_;
  sx_ += dx;
  sy_ += dy;
  sxx_ += dx * dx;
  sxy_ += dx * dy;
  syy_ += dy * dy;
  ++n_;
  return Status::kOk;
}

Status PressureGainFeature::finish(double& value) const noexcept {
  if (!configured_) return Status::kNotInitialized;
  if (n_ < config_.min_samples) return Status::kNotReady;
  const double n = static_cast<double>(n_);
  const double sxy_c = sxy_ - sx_ * sy_ / n;  // n * cov(x_s, dP)
  double slope = 0.0;
  if (config_.regression == GainRegression::kSpoolOnPressure) {
    const double syy_c = syy_ - sy_ * sy_ / n;  // n * var(dP)
    const double spread_pa = std::sqrt(syy_c > 0.0 ? syy_c / n : 0.0);
    if (!(spread_pa >= config_.min_dp_spread_pa)) return Status::kNotReady;
    slope = sxy_c / syy_c;
  } else {
    const double sxx_c = sxx_ - sx_ * sx_ / n;  // n * var(x_s)
    const double spread_m = std::sqrt(sxx_c > 0.0 ? sxx_c / n : 0.0);
    if (!(spread_m >= config_.min_spool_spread_m)) return Status::kNotReady;
    slope = sxy_c / sxx_c;
  }
  if (!std::isfinite(slope)) return Status::kDegenerate;
  value = std::fabs(slope);
  return Status::kOk;
}

}  // namespace ehsa::features
