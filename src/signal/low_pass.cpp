#include "ehsa/signal/low_pass.hpp"

#include <cmath>

namespace ehsa::signal {

using core::Status;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kSqrt2 = 1.41421356237309504880;

}  // namespace

Status validate_cutoff(double cutoff_hz, double sample_hz) noexcept {
  if (!std::isfinite(cutoff_hz) || !std::isfinite(sample_hz)) return Status::kInvalidArgument;
  if (sample_hz <= 0.0 || cutoff_hz <= 0.0) return Status::kInvalidArgument;
  // At or above Nyquist the prewarped tan() is infinite or folds back: no such digital filter.
  if (cutoff_hz >= 0.5 * sample_hz) return Status::kInvalidArgument;
  return Status::kOk;
}

// ---------------------------------------------------------------------------------- LowPass1
Status LowPass1::configure(double cutoff_hz, double sample_hz) noexcept {
  const Status s = validate_cutoff(cutoff_hz, sample_hz);
  if (!ok(s)) return s;
  // Prewarping: the analogue prototype's cut-off is (2 f_s) tan(pi f_c / f_s), so after the
  // bilinear map s = 2 f_s (1 - z^-1) / (1 + z^-1) the digital -3 dB point is f_c exactly.
  const double k = std::tan(kPi * cutoff_hz / sample_hz);
  b0_ = k / (1.0 + k);
  cutoff_hz_ = cutoff_hz;
  sample_hz_ = sample_hz;
  configured_ = true;
  reset(y1_);
  return Status::kOk;
}

Status LowPass1::update(double x) noexcept {
  if (!configured_) return Status::kNotInitialized;
  if (!std::isfinite(x)) return Status::kNotFinite;
  // y = b0 x + b0 x1 - a1 y1 with -a1 = 1 - 2 b0, rearranged so a constant input is a fixed point.
  y1_ = detail::accumulate(y1_, y1_lo_, b0_ * ((x + x1_) - 2.0 * y1_));
  x1_ = x;
  return Status::kOk;
}

void LowPass1::reset(double value) noexcept {
  x1_ = value;
  y1_ = value;
  y1_lo_ = 0.0;
}

FirstOrderCoefficients LowPass1::coefficients() const noexcept {
  FirstOrderCoefficients c;
  if (!configured_) return c;
  const double k = std::tan(kPi * cutoff_hz_ / sample_hz_);
  c.b0 = b0_;
  c.b1 = b0_;
  c.a1 = (k - 1.0) / (k + 1.0);
  return c;
}

// ---------------------------------------------------------------------------------- LowPass2
Status LowPass2::configure(double cutoff_hz, double sample_hz) noexcept {
  const Status s = validate_cutoff(cutoff_hz, sample_hz);
  if (!ok(s)) return s;
  const double k = std::tan(kPi * cutoff_hz / sample_hz);  // prewarping, as in LowPass1
  const double k2 = k * k;
  const double d = 1.0 + kSqrt2 * k + k2;
  b0_ = k2 / d;
  a1_ = 2.0 * (k2 - 1.0) / d;
  a2_ = (1.0 - kSqrt2 * k + k2) / d;
  cutoff_hz_ = cutoff_hz;
  sample_hz_ = sample_hz;
  configured_ = true;
  reset(y1_);
  return Status::kOk;
}

void LowPass2::reset(double value) noexcept {
  x1_ = value;
  x2_ = value;
  y1_ = value;
  dy1_ = 0.0;
  y1_lo_ = 0.0;
}

BiquadCoefficients LowPass2::coefficients() const noexcept {
  BiquadCoefficients c;
  if (!configured_) return c;
  c.b0 = b0_;
  c.b1 = 2.0 * b0_;
  c.b2 = b0_;
  c.a1 = a1_;
  c.a2 = a2_;
  return c;
}

}  // namespace ehsa::signal
