#include "ehsa/prognosis/growth_model.hpp"

namespace ehsa::prognosis {

core::Status GrowthModel::configure(const GrowthModelConfig& c) noexcept {
  const double values[] = {c.power_exponent, c.x0_mean, c.x0_sd, c.a0_mean, c.a0_sd,
                           c.x_noise_sd_per_sqrt_time, c.a_noise_sd_per_sqrt_time,
                           c.measurement_sd, c.measurement_sd_relative};
  for (double v : values)
    if (!std::isfinite(v)) return core::Status::kNotFinite;
  if (c.x0_sd < 0.0 || c.a0_sd < 0.0 || c.x_noise_sd_per_sqrt_time < 0.0 ||
      c.a_noise_sd_per_sqrt_time < 0.0 || c.measurement_sd_relative < 0.0)
    return core::Status::kInvalidArgument;
  // No silent zero measurement noise: it would make every likelihood a Dirac.
  if (!(c.measurement_sd > 0.0)) return core::Status::kInvalidArgument;
  if (c.form == GrowthForm::kPowerLaw && (!(c.power_exponent > 0.0) || c.power_exponent == 1.0))
    return core::Status::kInvalidArgument;
  if (c.form != GrowthForm::kExponential && c.form != GrowthForm::kPowerLaw &&
      c.form != GrowthForm::kLinear)
    return core::Status::kInvalidArgument;
  config_ = c;
  x_noise_ = c.x_noise_sd_per_sqrt_time;
  a_noise_ = c.a_noise_sd_per_sqrt_time;
  inv_measurement_sd_ = 1.0 / c.measurement_sd;
  noise_scale_ = 1.0;
  configured_ = true;
  return core::Status::kOk;
}

}  // namespace ehsa::prognosis
