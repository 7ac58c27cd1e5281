#pragma once
// Time-varying tunable degradation model: the "one time-dependent tunable model" of seed 001
// sec. 6.2 (after Orchard & Vachtsevanos 2009 and De Martin et al. 2017). State
// [x, a]: x the fault indicator (the feature), a the growth parameter, which does a random
// walk so the filter tunes it as measurements arrive.
//
//   exponential: dx/dt = a x        -> x_{k+1} = x_k exp(a dt)             (exact)
//   power law:   dx/dt = a x^p      -> x_{k+1}^{1-p} = x_k^{1-p} + (1-p) a dt (exact, p != 1)
//   linear:      dx/dt = a          -> x_{k+1} = x_k + a dt
//   then         x_{k+1} += q_x sqrt(dt) n_1,   a_{k+1} = a_k + s q_a sqrt(dt) n_2
//
// Process noise is a Wiener increment: its standard deviation scales with sqrt(dt) (variance
// with dt), so the spread after time T does not depend on how T is cut into steps. q_x and q_a
// are standard deviations over one unit of time. s is the adaptation scale (1 unless the
// filter's innovation loop changes it).
// Measurement: y = x + v, v ~ N(0, r(x)^2), r(x) = r0 + r1 |x|: r0 (> 0) must be configured,
// there is no default; r1 (>= 0, default 0) lets the noise grow with the fault, as a BIT
// feature's scatter does when its temperature sensitivity scales with the fault.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "ehsa/core/rng.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/prognosis/det_math.hpp"
#include "ehsa/prognosis/indicator_measurement.hpp"
#include "ehsa/prognosis/lanes.hpp"
#include "ehsa/prognosis/ziggurat.hpp"

namespace ehsa::prognosis {

// kShape and kClogging: not forms of this model (configure() refuses them) but the choice of
// another model for a chain: the shape-estimating ShapeGrowthModel (shape_growth_model.hpp), the
// filter's clogging ratio ClogGrowthModel (clog_growth_model.hpp). New values go at the end: the
// numbers are in configurations and shard files.
enum class GrowthForm : std::uint8_t { kExponential, kPowerLaw, kLinear, kShape, kClogging };


struct GrowthModelConfig {
  GrowthForm form = GrowthForm::kExponential;
  double power_exponent = 2.0;  // p of the power law, != 1, > 0
  // Prior of the initial particle set (normal; sd >= 0).
  double x0_mean = 0.0;
  double x0_sd = 0.0;
  double a0_mean = 0.0;
  double a0_sd = 0.0;
  // Process noise, standard deviation over one unit of time (>= 0).
  double x_noise_sd_per_sqrt_time = 0.0;
  double a_noise_sd_per_sqrt_time = 0.0;
  // Measurement noise standard deviation (> 0, required: 0 is rejected, never a default).
  double measurement_sd = 0.0;
  // Relative part: sd(x) = measurement_sd + measurement_sd_relative |x| (>= 0).
  double measurement_sd_relative = 0.0;
};

class GrowthModel {
 public:
  using State = std::array<double, 2>;
  static constexpr std::size_t kStateDim = 2;
  static constexpr std::size_t kX = 0;  // fault indicator
  static constexpr std::size_t kA = 1;  // growth parameter
  // Indicator values are clamped to +/- kXLimit so that blow-ups (power law) stay finite and
  // their squares do not overflow: such a particle gets a log-likelihood of about -1e300.
  static constexpr double kXLimit = 1e150;

  core::Status configure(const GrowthModelConfig& config) noexcept;
  bool configured() const noexcept { return configured_; }
  const GrowthModelConfig& config() const noexcept { return config_; }

  State sample_initial(core::Rng& rng) const noexcept {
    return State{rng.normal(config_.x0_mean, config_.x0_sd),
                 rng.normal(config_.a0_mean, config_.a0_sd)};
  }

  State transition(const State& s, double dt, core::Rng& rng) const noexcept {
    const double x = s[kX];
    const double a = s[kA];
    double x_next = x;
    switch (config_.form) {
      case GrowthForm::kExponential:
        x_next = x * exp_small(a * dt);
        break;
      case GrowthForm::kLinear:
        x_next = x + a * dt;
        break;
      case GrowthForm::kPowerLaw:
        x_next = power_law_step(x, a, dt);
        break;
      case GrowthForm::kShape:  // refused by configure(): never this model's form
      case GrowthForm::kClogging:
        break;
    }
    const double sqrt_dt = std::sqrt(dt);
    // Ziggurat draws: this runs once per particle per update and per prediction step.
    x_next += x_noise_ * sqrt_dt * ziggurat_normal(rng);
    const double a_next = a + noise_scale_ * a_noise_ * sqrt_dt * ziggurat_normal(rng);
    return State{clamp_indicator(x_next), a_next};
  }

  // n transitions at once, in place on structure-of-arrays state (comp[kX][i], comp[kA][i]:
  // the particle filter's and the predictor's layout): the same draws in the same order and
  // the same arithmetic as n calls of transition(), so the states are bit-identical, but
  // arranged so the arithmetic runs two lanes at a time (lanes.hpp). In blocks of kBlock
  // particles: pass 1 draws the block's 2 kBlock normals (serial: the generator) into stack
  // buffers, pass 2 computes the growth and adds the noise.
  void propagate(double* const* comp, std::size_t n, double dt, core::Rng& rng) const noexcept {
    // A local copy of the generator: through the reference its state would go to memory and
    // back on every draw (the stores to the arrays may alias it).
    core::Rng local = rng;
    double* const xs = comp[kX];
    double* const as = comp[kA];
    const double sqrt_dt = std::sqrt(dt);
    // Grouped as in transition(): (q_x sqrt(dt)) n_1 and ((s q_a) sqrt(dt)) n_2.
    const double x_gain = x_noise_ * sqrt_dt;
    const double a_gain = noise_scale_ * a_noise_ * sqrt_dt;
    constexpr std::size_t kBlock = 64;
    double nx[kBlock];
    double na[kBlock];
    for (std::size_t b = 0; b < n; b += kBlock) {
      const std::size_t len = n - b < kBlock ? n - b : kBlock;
      double* const x = xs + b;
      double* const a = as + b;
      // Pass 1 also finds the particles whose |a dt| is beyond exp_small's polynomial (NaN
      // included): it is serial anyway, and the compare hides under the generator's latency.
      unsigned large = 0;
      for (std::size_t i = 0; i < len; ++i) {
        large |= static_cast<unsigned>(!(std::fabs(a[i] * dt) <= kExpSmallLimit));
        nx[i] = ziggurat_normal(local);
        na[i] = ziggurat_normal(local);
      }
      switch (config_.form) {
        case GrowthForm::kExponential:
          // exp_small without its branch: the polynomial for every particle (a garbage value,
          // never a trap, beyond its range), then exp_small itself for the ones pass 1 found.
          if (large == 0) {
            std::size_t i = 0;
            for (; i + 2 <= len; i += 2) {
              const lanes::V2d av = lanes::load(a + i);
              const lanes::V2d g = lanes::load(x + i) * exp_reduced_t(av * dt);
              const lanes::V2d xn = g + x_gain * lanes::load(nx + i);
              lanes::store(x + i, clamp_lanes(xn));
              lanes::store(a + i, av + a_gain * lanes::load(na + i));
            }
            if (i < len) finish(x[i], a[i], x[i] * exp_reduced(a[i] * dt), nx[i], na[i],
                                x_gain, a_gain);
          } else {
            for (std::size_t i = 0; i < len; ++i)
              finish(x[i], a[i], x[i] * exp_small(a[i] * dt), nx[i], na[i], x_gain, a_gain);
          }
          break;
        case GrowthForm::kLinear:
          for (std::size_t i = 0; i < len; ++i)
            finish(x[i], a[i], x[i] + a[i] * dt, nx[i], na[i], x_gain, a_gain);
          break;
        case GrowthForm::kPowerLaw:
          for (std::size_t i = 0; i < len; ++i)
            finish(x[i], a[i], power_law_step(x[i], a[i], dt), nx[i], na[i], x_gain, a_gain);
          break;
        case GrowthForm::kShape:  // refused by configure()
        case GrowthForm::kClogging:
          break;
      }
    }
    rng = local;
  }

  // log p(y | x) up to a constant (the constant cancels in the weight normalisation).
  // With r1 = 0 the -log r term is the same for every particle and is left out.
  double log_likelihood(const State& s, double measurement) const noexcept {
    if (config_.measurement_sd_relative == 0.0) {
      const double e = (measurement - s[kX]) * inv_measurement_sd_;
      return -0.5 * e * e;
    }
    const double sd = measurement_sd_at(s[kX]);
    const double e = (measurement - s[kX]) / sd;
    return -0.5 * e * e - std::log(sd);
  }
  double predicted_measurement(const State& s) const noexcept { return s[kX]; }
  // r(y)^2 at a predicted measurement y (the innovation normalisation of the adaptation).
  double measurement_variance(double predicted) const noexcept {
    const double sd = measurement_sd_at(predicted);
    return sd * sd;
  }
  double measurement_sd_at(double x) const noexcept {
    return indicator_measurement_sd(config_.measurement_sd, config_.measurement_sd_relative, x);
  }
  // The value compared with the hazard zone.
  double indicator(const State& s) const noexcept { return s[kX]; }

  // Adaptation hook (ParticleFilter's innovation loop): multiplies the growth parameter's
  // random-walk sd. Must be finite and > 0, otherwise ignored and kInvalidArgument.
  core::Status set_noise_scale(double scale) noexcept {
    return set_checked_noise_scale(scale, noise_scale_);
  }
  double noise_scale() const noexcept { return noise_scale_; }

 private:
  static double clamp_indicator(double x) noexcept {
    if (x > kXLimit) return kXLimit;
    if (x < -kXLimit) return -kXLimit;
    return x;
  }
  // clamp_indicator lane by lane (NaN passes through, as there).
  static lanes::V2d clamp_lanes(lanes::V2d x) noexcept {
    const lanes::V2d hi = lanes::broadcast(kXLimit);
    const lanes::V2d lo = lanes::broadcast(-kXLimit);
    return lanes::select(x > kXLimit, hi, lanes::select(x < -kXLimit, lo, x));
  }
  // One particle's noise after its deterministic growth g (transition()'s arithmetic).
  static void finish(double& x, double& a, double g, double nx, double na, double x_gain,
                     double a_gain) noexcept {
    x = clamp_indicator(g + x_gain * nx);
    a = a + a_gain * na;
  }

  double power_law_step(double x, double a, double dt) const noexcept {
    // Growth is defined for x > 0 only; x <= 0 does not grow (x^p undefined for real p).
    if (!(x > 0.0)) return x;
    const double one_minus_p = 1.0 - config_.power_exponent;
    const double base = std::pow(x, one_minus_p) + one_minus_p * a * dt;
    // p > 1: base <= 0 is the finite-time blow-up of dx/dt = a x^p; p < 1: base <= 0 is the
    // decay reaching zero.
    if (!(base > 0.0)) return one_minus_p < 0.0 ? kXLimit : 0.0;
    return std::pow(base, 1.0 / one_minus_p);
  }

  GrowthModelConfig config_{};
  double x_noise_ = 0.0;
  double a_noise_ = 0.0;
  double inv_measurement_sd_ = 0.0;
  double noise_scale_ = 1.0;
  bool configured_ = false;
};

}  // namespace ehsa::prognosis
