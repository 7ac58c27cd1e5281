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
      !positive_finite(config.min_speed_spread_m_s) ||
      (config.regression != GainRegression::kSpoolOnPressure &&
       config.regression != GainRegression::kPressureOnSpool &&
       config.regression != GainRegression::kSpoolOnPressureAndSpeed) ||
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
  x0_ = y0_ = v0_ = 0.0;
  sx_ = sy_ = sxx_ = sxy_ = syy_ = 0.0;
  sv_ = svv_ = syv_ = sxv_ = 0.0;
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
    v0_ = rod_speed_m_s;
  }
  const double dx = spool_m - x0_;
  const double dy = dp_pa - y0_;
  sx_ += dx;
  sy_ += dy;
  sxx_ += dx * dx;
  sxy_ += dx * dy;
  syy_ += dy * dy;
  if (config_.regression == GainRegression::kSpoolOnPressureAndSpeed) {
    const double dv = rod_speed_m_s - v0_;
    sv_ += dv;
    svv_ += dv * dv;
    syv_ += dy * dv;
    sxv_ += dx * dv;
  }
  ++n_;
  return Status::kOk;
}

Status PressureGainFeature::finish(double& value) const noexcept {
  double speed_coefficient_s = 0.0;
  return finish(value, speed_coefficient_s);
}

Status PressureGainFeature::finish(double& value, double& speed_coefficient_s) const noexcept {
  if (!configured_) return Status::kNotInitialized;
  if (n_ < config_.min_samples) return Status::kNotReady;
  const double n = static_cast<double>(n_);
  const double sxy_c = sxy_ - sx_ * sy_ / n;  // n * cov(x_s, dP)
  double slope = 0.0, b = 0.0;
  if (config_.regression == GainRegression::kSpoolOnPressureAndSpeed) {
    // Normal equations of x_s = c + a dP + b v on centred sums (Cramer's rule, 2 x 2).
    const double spp = syy_ - sy_ * sy_ / n;  // n * var(dP)
    const double svv = svv_ - sv_ * sv_ / n;  // n * var(v)
    const double spv = syv_ - sy_ * sv_ / n;  // n * cov(dP, v)
    const double svx = sxv_ - sx_ * sv_ / n;  // n * cov(v, x_s)
    const double spread_pa = std::sqrt(spp > 0.0 ? spp / n : 0.0);
    const double spread_m_s = std::sqrt(svv > 0.0 ? svv / n : 0.0);
    if (!(spread_pa >= config_.min_dp_spread_pa) || !(spread_m_s >= config_.min_speed_spread_m_s))
      return Status::kNotReady;
    const double det = spp * svv - spv * spv;  // n^2 var(dP) var(v) (1 - r^2)
    if (!(det >= kMinSpeedIndependence * spp * svv)) return Status::kNotReady;
    slope = (svv * sxy_c - spv * svx) / det;
    b = (spp * svx - spv * sxy_c) / det;
  } else if (config_.regression == GainRegression::kSpoolOnPressure) {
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
  if (!std::isfinite(slope) || !std::isfinite(b)) return Status::kDegenerate;
  value = std::fabs(slope);
  speed_coefficient_s = b;
  return Status::kOk;
}

}  // namespace ehsa::features
