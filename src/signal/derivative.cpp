#include "ehsa/signal/derivative.hpp"

#include <cmath>

#include "ehsa/signal/low_pass.hpp"

namespace ehsa::signal {

using core::Status;

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

Status Derivative::configure(double bandwidth_hz, double sample_hz) noexcept {
  const Status s = validate_cutoff(bandwidth_hz, sample_hz);
  if (!ok(s)) return s;
  const double k = std::tan(kPi * bandwidth_hz / sample_hz);
  beta_ = 2.0 * k / (1.0 + k);
  sample_hz_ = sample_hz;
  bandwidth_hz_ = bandwidth_hz;
  tau_s_ = 1.0 / (2.0 * sample_hz * k);
  configured_ = true;
  return Status::kOk;
}

void Derivative::reset(double value, double slope_per_s) noexcept {
  x1_ = value;
  y1_ = slope_per_s;
}

}  // namespace ehsa::signal
