#pragma once
// A degradation model on the PHYSICAL state of a hydraulic filter (issue 11; seed 001 sec. 6.2,
// HELICOPTER.md sec. 4.4): the clogging ratio c = V_occ / V_cap and its rate a = dc/dt, a random
// walk (the "time-dependent tunable model" on the defect size, as the seed asks: "percentage of
// occluded volume"). State [c, a].
//
// Transition over dt (exact for the deterministic part, dc/dt = a):
//   c' = c + a dt + q_c sqrt(dt) n1,   a' = a + s q_a sqrt(dt) n2,   c' clamped to [c_min, c_max]
// (n1, n2 ziggurat normals drawn in this order, as GrowthModel draws them; s the adaptation
// scale ParticleFilter's innovation loop sets; q_c, q_a sd per unit of time, Wiener increments).
// c_max < 1 keeps h finite; c_min < 0 lets the particles spread symmetrically around a clean
// filter (the measurement noise does).
//
// Measurement (non-linear): the chain's indicator y = F / F_0 - 1 of the rising feature F_fo1
// over its clean-filter baseline F_0 (HELICOPTER.md sec. 3.3, the viscous cake term at the
// reference flow and temperature, dP_cake / dP_clean over the open area A_f (1 - c)^n):
//   y = h(c) + v,  h(c) = kappa c / (1 - c)^n,  sd(v) = r0 + r1 |h(c)|
// kappa = 0.96 at 30 l/min and 40 C for n = 1 (the calibration table of sec. 3.3: h(0.2) = 0.24),
// end of life at c = 0.9 (h = 8.64), the 60-80 psid hazard zone c 0.883-0.913.
// indicator(s) = predicted_measurement(s) = h(c): the hazard zone and the failure threshold stay
// in indicator units, so the chain and the predictor use this model unchanged.
//
// Arithmetic: the power (1 - c)^-n as exp_det(-n log_positive(1 - c)) (det_math.hpp: +, *, /
// only, the same bits on every IEEE-754 target); n = 1, the reference, is one exact division.
// No heap, no exceptions, no clock.
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "ehsa/core/rng.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/prognosis/det_math.hpp"
#include "ehsa/prognosis/indicator_measurement.hpp"
#include "ehsa/prognosis/ziggurat.hpp"

namespace ehsa::prognosis {

constexpr double kClogMaxExponent = 4.0;  ///< n's upper bound: (1 - c_max)^-4 stays finite
constexpr double kClogDefaultMin = -0.2;  ///< c_min: h increasing on [c_min, 1) for n <= 4
constexpr double kClogDefaultMax = 0.999;
// Iterations of clog_from_indicator for n != 1 (safeguarded Newton): Newton converges in
// about 6 from the n = 1 start, bisection alone would reach 2^-60 of the bracket in 60.
constexpr int kClogInverseIterations = 60;

// h(c) = kappa c / (1 - c)^n for finite c < 1 (the model keeps c in [c_min, c_max], so 1 - c is
// positive and normal); +inf for c >= 1, NaN for NaN and -inf.
inline double clog_indicator(double c, double kappa, double n) noexcept {
  const double open = 1.0 - c;  // the open share of the element's area
  if (!(open > 0.0)) return open == open ? std::numeric_limits<double>::infinity() : open;
  if (!(open < std::numeric_limits<double>::infinity()))
    return std::numeric_limits<double>::quiet_NaN();
  if (n == 1.0) return kappa * c / open;
  return kappa * c * exp_det(-n * log_positive(open));
}

// dh/dc = kappa (1 + (n - 1) c) / (1 - c)^(n + 1) (> 0 on [c_min, 1) when 1 + (n - 1) c_min > 0).
inline double clog_indicator_slope(double c, double kappa, double n) noexcept {
  const double open = 1.0 - c;
  if (!(open > 0.0)) return open == open ? std::numeric_limits<double>::infinity() : open;
  if (!(open < std::numeric_limits<double>::infinity()))
    return std::numeric_limits<double>::quiet_NaN();
  if (n == 1.0) return kappa / (open * open);
  return kappa * (1.0 + (n - 1.0) * c) * exp_det(-(n + 1.0) * log_positive(open));
}

// The inverse of h on [c_min, c_max]: the clogging ratio whose indicator is y (the prior at
// detection). y below h(c_min) gives c_min, above h(c_max) c_max, NaN gives NaN. n = 1 in closed
// form, c = y / (kappa + y); otherwise Newton from that value, each step kept inside the bracket
// that h's monotonicity gives (a step that leaves it bisects), at most kClogInverseIterations.
inline double clog_from_indicator(double y, double kappa, double n,
                                  double c_min = kClogDefaultMin,
                                  double c_max = kClogDefaultMax) noexcept {
  if (y != y) return y;
  if (!(y > clog_indicator(c_min, kappa, n))) return c_min;
  if (!(y < clog_indicator(c_max, kappa, n))) return c_max;
  double c = y / (kappa + y);  // kappa + y > 0: y > h(c_min) > -kappa
  if (c < c_min) c = c_min;
  if (c > c_max) c = c_max;
  if (n == 1.0) return c;
  double lo = c_min, hi = c_max;  // h(lo) < y < h(hi)
  for (int i = 0; i < kClogInverseIterations; ++i) {
    const double g = clog_indicator(c, kappa, n) - y;
    if (g == 0.0) break;
    if (g < 0.0) lo = c;
    else hi = c;
    double next = c - g / clog_indicator_slope(c, kappa, n);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // NaN too
    if (next == c) break;
    c = next;
  }
  return c;
}

struct ClogGrowthModelConfig {
  // Measurement map h (HELICOPTER.md sec. 3.3).
  double kappa = 0.96;      ///< h's gain (-), > 0: F/F_0 - 1 per unit of c / (1 - c)^n
  double exponent = 1.0;    ///< n (-), [0, kClogMaxExponent]; 0 the fixed-area cake, 1 reference
  double c_min = kClogDefaultMin;  ///< c is kept in [c_min, c_max] (-); 1 + (n - 1) c_min > 0
  double c_max = kClogDefaultMax;  ///< (-), < 1 (h finite), > c_min
  // Prior of the initial particle set (normal; sd >= 0).
  double c0_mean = 0.0;     ///< (-)
  double c0_sd = 0.0;       ///< (-)
  double rate0_mean = 0.0;  ///< a0 (1 per unit of time)
  double rate0_sd = 0.0;
  // Process noise, standard deviation over one unit of time (>= 0).
  double c_noise_sd_per_sqrt_time = 0.0;
  double rate_noise_sd_per_sqrt_time = 0.0;
  // Measurement noise of the indicator (> 0, required) and its growth with it (>= 0).
  double measurement_sd = 0.0;
  double measurement_sd_relative = 0.0;
};

class ClogGrowthModel {
 public:
  using State = std::array<double, 2>;
  static constexpr std::size_t kStateDim = 2;
  static constexpr std::size_t kC = 0;     // clogging ratio (-)
  static constexpr std::size_t kRate = 1;  // dc/dt (1 per unit of time)

  core::Status configure(const ClogGrowthModelConfig& c) noexcept {
    const double v[] = {c.kappa, c.exponent, c.c_min, c.c_max, c.c0_mean, c.c0_sd,
                        c.rate0_mean, c.rate0_sd, c.c_noise_sd_per_sqrt_time,
                        c.rate_noise_sd_per_sqrt_time, c.measurement_sd,
                        c.measurement_sd_relative};
    for (double x : v)
      if (!std::isfinite(x)) return core::Status::kNotFinite;
    if (!(c.kappa > 0.0) || !(c.exponent >= 0.0 && c.exponent <= kClogMaxExponent) ||
        !(c.c_max < 1.0) || !(c.c_min < c.c_max) || !(c.c_min >= -1.0) ||
        // h increasing on [c_min, c_max] (its slope's numerator), so h is invertible there
        !(1.0 + (c.exponent - 1.0) * c.c_min > 0.0) || c.c0_sd < 0.0 || c.rate0_sd < 0.0 ||
        c.c_noise_sd_per_sqrt_time < 0.0 || c.rate_noise_sd_per_sqrt_time < 0.0 ||
        !(c.measurement_sd > 0.0) || c.measurement_sd_relative < 0.0)
      return core::Status::kInvalidArgument;
    config_ = c;
    noise_scale_ = 1.0;
    configured_ = true;
    return core::Status::kOk;
  }
  bool configured() const noexcept { return configured_; }
  const ClogGrowthModelConfig& config() const noexcept { return config_; }

  State sample_initial(core::Rng& rng) const noexcept {
    const double c = rng.normal(config_.c0_mean, config_.c0_sd);
    const double a = rng.normal(config_.rate0_mean, config_.rate0_sd);
    return State{clamp_c(c), a};
  }

  State transition(const State& s, double dt, core::Rng& rng) const noexcept {
    const double c = s[kC];
    const double a = s[kRate];
    const double sqrt_dt = std::sqrt(dt);
    // Two draws per particle, in this order (GrowthModel's grouping of the products).
    double c_next = c + a * dt;
    c_next += config_.c_noise_sd_per_sqrt_time * sqrt_dt * ziggurat_normal(rng);
    const double a_next =
        a + noise_scale_ * config_.rate_noise_sd_per_sqrt_time * sqrt_dt * ziggurat_normal(rng);
    return State{clamp_c(c_next), a_next};
  }

  // h(c) (the indicator) and its slope at c, with this model's kappa and n.
  double h(double c) const noexcept { return clog_indicator(c, config_.kappa, config_.exponent); }
  double h_slope(double c) const noexcept {
    return clog_indicator_slope(c, config_.kappa, config_.exponent);
  }

  // log p(y | c) up to a constant; y = h(c) + v with GrowthModel's noise model in y.
  double log_likelihood(const State& s, double measurement) const noexcept {
    const double y = h(s[kC]);
    const double sd = measurement_sd_at(y);
    const double e = (measurement - y) / sd;
    if (config_.measurement_sd_relative == 0.0) return -0.5 * e * e;
    return -0.5 * e * e - log_positive(sd);
  }
  double predicted_measurement(const State& s) const noexcept { return h(s[kC]); }
  double measurement_variance(double predicted) const noexcept {
    const double sd = measurement_sd_at(predicted);
    return sd * sd;
  }
  double measurement_sd_at(double y) const noexcept {
    return indicator_measurement_sd(config_.measurement_sd, config_.measurement_sd_relative, y);
  }
  // The value compared with the hazard zone: h(c), in the chain's indicator units.
  double indicator(const State& s) const noexcept { return h(s[kC]); }

  core::Status set_noise_scale(double scale) noexcept {
    return set_checked_noise_scale(scale, noise_scale_);
  }
  double noise_scale() const noexcept { return noise_scale_; }

 private:
  double clamp_c(double c) const noexcept {
    if (c > config_.c_max) return config_.c_max;
    if (c < config_.c_min) return config_.c_min;
    return c;  // NaN passes through, as in GrowthModel (the likelihood then rejects it)
  }

  ClogGrowthModelConfig config_{};
  double noise_scale_ = 1.0;
  bool configured_ = false;
};

}  // namespace ehsa::prognosis
