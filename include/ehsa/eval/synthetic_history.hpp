#pragma once
// Synthetic feature histories for evaluating the PHM chain without the plant: a healthy phase
// (the detector's baseline), then an exponentially growing fault indicator
//   d(t) = d0 exp(a (t - t_on)),  feature = healthy (1 - d) (1 + noise)   (falling feature)
// until d crosses the failure indicator (the true end of life). Host-only (ehsa::eval).
#include <cmath>
#include <cstdint>
#include <vector>

#include "ehsa/core/rng.hpp"
#include "ehsa/engine/phm_engine.hpp"

namespace ehsa::eval {

struct SyntheticHistoryConfig {
  double healthy_feature = 2.0e11;   ///< healthy pressure gain (Pa/m), for example
  double noise_relative_sd = 0.01;   ///< multiplicative measurement noise (1)
  double hours_per_flight = 2.0;     ///< usage between features (h)
  int healthy_flights = 120;         ///< flights before the fault starts (>= baseline)
  double initial_indicator = 0.005;  ///< d0 at fault onset (1)
  double growth_per_h = 0.01;        ///< a (1/h)
  double failure_indicator = 0.5;    ///< d at end of life (1)
  std::uint64_t seed = 1;
};

struct SyntheticPoint {
  double usage_h = 0.0;
  double feature = 0.0;
  double true_indicator = 0.0;
};

// Usage time at which the true indicator reaches the failure level (h).
inline double synthetic_eol_h(const SyntheticHistoryConfig& c) {
  const double onset_h = c.healthy_flights * c.hours_per_flight;
  return onset_h + std::log(c.failure_indicator / c.initial_indicator) / c.growth_per_h;
}

// One feature per flight, from the first flight up to (excluding) the end of life.
inline std::vector<SyntheticPoint> make_synthetic_history(const SyntheticHistoryConfig& c) {
  std::vector<SyntheticPoint> out;
  core::Rng rng(c.seed, 0x5e11);
  const double onset_h = c.healthy_flights * c.hours_per_flight;
  const double eol_h = synthetic_eol_h(c);
  for (int k = 1;; ++k) {
    const double t = k * c.hours_per_flight;
    if (t >= eol_h) break;
    const double d = t <= onset_h ? 0.0 : c.initial_indicator * std::exp(c.growth_per_h * (t - onset_h));
    const double f = c.healthy_feature * (1.0 - d) * (1.0 + c.noise_relative_sd * rng.normal());
    out.push_back(SyntheticPoint{t, f, d});
  }
  return out;
}

// Engine configuration matched to the default synthetic history: failure at 50 % loss of the
// healthy feature (a falling feature), exponential growth model with a broad prior on the rate
// (mean 0, sd 0.02 1/h: the true 0.01 1/h is not told), 1000 particles. The process noises were
// chosen by sweeping them on seeds 1-3 with ehsa-demo (x: 5e-4 / sqrt(h), rate: 1e-4 1/h per
// sqrt(h)); larger values let the indicator follow the measurement noise and spoil the rate.
inline engine::EngineConfig synthetic_engine_config(std::uint64_t seed = 7,
                                                    double healthy_feature = 2.0e11) {
  engine::EngineConfig c = engine::default_engine_config();
  engine::ChainConfig& ch = c.chains[0];
  ch.detector.direction = detect::Direction::kFalling;  // the synthetic feature falls
  ch.failure.units = engine::ThresholdUnits::kFeature;
  ch.failure.mean = ch.failure.lower = ch.failure.upper = 0.5 * healthy_feature;
  ch.failure.sd = 0.0;
  ch.growth_rate_prior_mean = 0.0;
  ch.growth_rate_prior_sd = 0.02;
  ch.indicator_noise_sd_per_sqrt_h = 5e-4;
  ch.growth_noise_sd_per_sqrt_h = 1e-4;
  ch.filter.particle_count = 1000;
  ch.filter.seed = seed;
  ch.prediction_dt_h = 5.0;
  ch.horizon_steps = 400;
  c.prediction_budget = 20000;
  // The reference image's cycle budget: a 1 kHz frame of a 600 MHz Cortex-M7, with that target's
  // cost model (engine/call_budget.hpp); the slice is then 1515 particle-steps.
  c.call_cycle_budget = engine::kReferenceCallCycles;
  ch.rul_summary.histogram_bin_width = 50.0;
  ch.rul_summary.histogram_bins = 40;
  return c;
}

}  // namespace ehsa::eval
