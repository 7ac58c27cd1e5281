#pragma once
// A degradation model that estimates the growth's shape with the state (issue 12): the fault
// indicator x grows at rate r, and the rate's elasticity to the fault, b = d ln r / d ln x, is a
// state too. One family holds the growth forms a fault can take:
//   b = 0      linear growth (constant rate)
//   b = 1 - 1/n  a power law in time, x ~ t^n (n = 1.5 .. 3: b = 0.33 .. 0.67)
//   b -> 1     exponential growth (rate proportional to the fault)
//   b < 0      a decelerating growth (a saturating fault late in life)
// State [x, l, b], l = ln r (r in indicator units per unit of time, so r > 0 always).
//
// Transition over dt, exact for the deterministic part (dx/dt = r, r = r0 (x/x0)^b):
//   x_e = max(x, x_floor)                 (the growth law needs x > 0; below the floor, linear)
//   h = r dt / x_e,  u = ln(1 + (1 - b) h) / (1 - b)   (u = h for b = 1; u = +inf when
//                                                       1 + (1 - b) h <= 0, the blow-up of b > 1)
//   x' = x + x_e (e^u - 1),  l' = l + b u   (r' = r (x'/x)^b above the floor)
//   then x' += q_x sqrt(dt) n1, l' += s q_l sqrt(dt) n2, b' = clamp(b + q_b sqrt(dt) n3)
// u is capped at kMaxLogGrowth (x' then far beyond any failure threshold, and finite).
// Process noise is a Wiener increment per unit of time, as in GrowthModel; s is the
// adaptation scale (ParticleFilter's innovation loop scales the log-rate's random walk).
// Measurement: y = x + v, sd(v) = r0 + r1 |x| (GrowthModel's measurement model).
//
// Arithmetic: exp and log from det_math.hpp (+, *, / only), so the bits are the same on every
// IEEE-754 target. Why it is not the engine's default: tools/prognosis and
// apps/ehsa-campaign/EVALUATION.md (it removes the early bias and raises alpha-lambda, but its
// late predictions of exponential lives cost relative accuracy).
#include <array>
#include <cmath>
#include <cstddef>

#include "ehsa/core/rng.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/prognosis/det_math.hpp"
#include "ehsa/prognosis/indicator_measurement.hpp"
#include "ehsa/prognosis/ziggurat.hpp"

namespace ehsa::prognosis {

struct ShapeGrowthModelConfig {
  // Prior of the initial particle set (normal; sd >= 0).
  double x0_mean = 0.0;
  double x0_sd = 0.0;
  double log_rate0_mean = 0.0;  ///< ln(r0), r0 in indicator units per unit of time
  double log_rate0_sd = 0.0;
  double shape0_mean = 0.5;     ///< b0
  double shape0_sd = 0.0;
  // Process noise, standard deviation over one unit of time (>= 0).
  double x_noise_sd_per_sqrt_time = 0.0;
  double log_rate_noise_sd_per_sqrt_time = 0.0;
  double shape_noise_sd_per_sqrt_time = 0.0;
  double shape_min = -1.0;  ///< b is kept in [shape_min, shape_max] (shape_min < shape_max)
  double shape_max = 1.3;
  double x_floor = 0.0;     ///< (> 0) below it the growth is linear at rate r
  // Measurement noise (> 0, required) and its growth with the fault (>= 0).
  double measurement_sd = 0.0;
  double measurement_sd_relative = 0.0;
};

class ShapeGrowthModel {
 public:
  using State = std::array<double, 3>;
  static constexpr std::size_t kStateDim = 3;
  static constexpr std::size_t kX = 0;        // fault indicator
  static constexpr std::size_t kLogRate = 1;  // ln of its growth rate
  static constexpr std::size_t kShape = 2;    // b = d ln r / d ln x
  static constexpr double kXLimit = 1e150;      // as GrowthModel's
  static constexpr double kMaxLogGrowth = 60.0;  // cap of u per step (e^60: past any threshold)
  static constexpr double kMaxLogRate = 300.0;   // |l| cap: exp(l) stays finite and normal

  core::Status configure(const ShapeGrowthModelConfig& c) noexcept {
    const double v[] = {c.x0_mean, c.x0_sd, c.log_rate0_mean, c.log_rate0_sd, c.shape0_mean,
                        c.shape0_sd, c.x_noise_sd_per_sqrt_time,
                        c.log_rate_noise_sd_per_sqrt_time, c.shape_noise_sd_per_sqrt_time,
                        c.shape_min, c.shape_max, c.x_floor, c.measurement_sd,
                        c.measurement_sd_relative};
    for (double x : v)
      if (!std::isfinite(x)) return core::Status::kNotFinite;
    if (c.x0_sd < 0.0 || c.log_rate0_sd < 0.0 || c.shape0_sd < 0.0 ||
        c.x_noise_sd_per_sqrt_time < 0.0 || c.log_rate_noise_sd_per_sqrt_time < 0.0 ||
        c.shape_noise_sd_per_sqrt_time < 0.0 || c.measurement_sd_relative < 0.0 ||
        !(c.x_floor > 0.0) || !(c.measurement_sd > 0.0) || !(c.shape_min < c.shape_max) ||
        std::fabs(c.log_rate0_mean) > kMaxLogRate)
      return core::Status::kInvalidArgument;
    config_ = c;
    noise_scale_ = 1.0;
    configured_ = true;
    return core::Status::kOk;
  }
  bool configured() const noexcept { return configured_; }
  const ShapeGrowthModelConfig& config() const noexcept { return config_; }

  State sample_initial(core::Rng& rng) const noexcept {
    const double x = rng.normal(config_.x0_mean, config_.x0_sd);
    const double l = rng.normal(config_.log_rate0_mean, config_.log_rate0_sd);
    const double b = rng.normal(config_.shape0_mean, config_.shape0_sd);
    return State{x, clamp(l, -kMaxLogRate, kMaxLogRate), clamp(b, config_.shape_min, config_.shape_max)};
  }

  State transition(const State& s, double dt, core::Rng& rng) const noexcept {
    const double x = s[kX];
    const double l = s[kLogRate];
    const double b = s[kShape];
    const double x_e = x > config_.x_floor ? x : config_.x_floor;
    const double h = exp_det(l) * dt / x_e;
    const double u = log_growth(h, b);
    const double sqrt_dt = std::sqrt(dt);
    // Three draws per particle, in this order.
    const double n1 = ziggurat_normal(rng);
    const double n2 = ziggurat_normal(rng);
    const double n3 = ziggurat_normal(rng);
    double x_next = x + x_e * (exp_det(u) - 1.0);
    x_next += config_.x_noise_sd_per_sqrt_time * sqrt_dt * n1;
    const double l_next =
        l + b * u + noise_scale_ * config_.log_rate_noise_sd_per_sqrt_time * sqrt_dt * n2;
    const double b_next = b + config_.shape_noise_sd_per_sqrt_time * sqrt_dt * n3;
    return State{clamp(x_next, -kXLimit, kXLimit), clamp(l_next, -kMaxLogRate, kMaxLogRate),
                 clamp(b_next, config_.shape_min, config_.shape_max)};
  }

  // log p(y | x) up to a constant; GrowthModel's measurement model.
  double log_likelihood(const State& s, double measurement) const noexcept {
    const double sd = measurement_sd_at(s[kX]);
    const double e = (measurement - s[kX]) / sd;
    if (config_.measurement_sd_relative == 0.0) return -0.5 * e * e;
    return -0.5 * e * e - log_positive(sd);
  }
  double predicted_measurement(const State& s) const noexcept { return s[kX]; }
  double measurement_variance(double predicted) const noexcept {
    const double sd = measurement_sd_at(predicted);
    return sd * sd;
  }
  double measurement_sd_at(double x) const noexcept {
    return indicator_measurement_sd(config_.measurement_sd, config_.measurement_sd_relative, x);
  }
  double indicator(const State& s) const noexcept { return s[kX]; }
  core::Status set_noise_scale(double scale) noexcept {
    return set_checked_noise_scale(scale, noise_scale_);
  }
  double noise_scale() const noexcept { return noise_scale_; }

  // u = ln(1 + (1 - b) h) / (1 - b), the log of the growth factor x'/x over one step of
  // relative increment h = r dt / x (>= 0); h for b = 1, the blow-up cap for b > 1 past it.
  static double log_growth(double h, double b) noexcept {
    if (!(h > 0.0)) return 0.0;  // no rate (or NaN): no growth
    const double c = 1.0 - b;
    if (std::fabs(c) < 1e-12) return h < kMaxLogGrowth ? h : kMaxLogGrowth;
    const double w = 1.0 + c * h;
    if (!(w > 0.0)) return kMaxLogGrowth;  // b > 1: the finite-time blow-up within the step
    if (!(w < 1e300)) return kMaxLogGrowth;
    const double u = log_positive(w) / c;
    return u < kMaxLogGrowth ? u : kMaxLogGrowth;
  }

 private:
  static double clamp(double v, double lo, double hi) noexcept {
    if (v > hi) return hi;
    if (v < lo) return lo;
    return v;  // NaN passes through, as in GrowthModel (the likelihood then rejects it)
  }

  ShapeGrowthModelConfig config_{};
  double noise_scale_ = 1.0;
  bool configured_ = false;
};

}  // namespace ehsa::prognosis
