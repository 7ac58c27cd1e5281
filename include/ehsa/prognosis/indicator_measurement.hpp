#pragma once
// The pieces GrowthModel and ShapeGrowthModel share: the indicator's measurement noise,
// sd(v) = r0 + r1 |x| for y = x + v, and the adaptation hook's check of a noise scale.
#include <cmath>

#include "ehsa/core/status.hpp"

namespace ehsa::prognosis {

// r0 + r1 |x|: the measurement noise sd at indicator x.
inline double indicator_measurement_sd(double r0, double r1, double x) noexcept {
  return r0 + r1 * std::fabs(x);
}

// ParticleFilter's innovation loop sets a model's noise scale through this: finite and > 0,
// otherwise the scale is left as it was and kInvalidArgument returned.
inline core::Status set_checked_noise_scale(double scale, double& target) noexcept {
  if (!std::isfinite(scale) || !(scale > 0.0)) return core::Status::kInvalidArgument;
  target = scale;
  return core::Status::kOk;
}

}  // namespace ehsa::prognosis
