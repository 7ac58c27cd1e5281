#include "ehsa/campaign/engine_setup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace ehsa::campaign {

engine::EngineConfig bit_engine_config(const BitConfig& bit) {
  engine::EngineConfig c = engine::default_engine_config();
  const auto [lo, hi] = std::minmax_element(bit.dp_levels_pa.begin(), bit.dp_levels_pa.end());
  // Half a level step of margin around the extreme levels: their settled samples are inside,
  // the start-up from 0 Pa and the release at the end are outside.
  const double margin = 0.375 * (*lo);
  c.feature.dp_min_pa = *lo - margin;
  c.feature.dp_max_pa = *hi + margin;
  c.feature.max_dp_rate_pa_s = 1.0e6;
  c.feature.spool_band_m = 1.0e-3;      // the pressure levels set the spool; no window on it
  c.feature.max_rod_speed_m_s = 2.0e-3; // rod on the stop
  c.feature.min_samples = 200;
  c.feature.regression = features::GainRegression::kSpoolOnPressure;
  c.feature.min_dp_spread_pa = 0.25 * (*hi - *lo);
  c.bit_settle_s = bit.approach_s + bit.dwell_s;  // nothing before pressure control counts
  c.detector.direction = detect::Direction::kRising;  // spool per pressure rises with leakage
  // Rod LVDT stuck-at check (off in the engine's defaults, whose synthetic frames hold the rod
  // exactly still): the plant's noisy LVDT repeats a value at most 5 samples in a row over
  // healthy BITs (tests/engine/test_engine_plant_bit.cpp), so 50 leaves a wide margin.
  c.checks.pos.stuck_frames = 50;
  return c;
}

void close_bit(engine::PhmEngine& engine, core::SensorFrame last, double sample_period_s,
               engine::HealthReport& report) {
  // Half a sample period after the last BIT frame: the plant's next sample (the next flight's
  // first BIT frame) comes a whole period later, and must not look like time going backwards.
  const auto half_us = static_cast<std::uint64_t>(std::llround(sample_period_s * 0.5e6));
  last.time_us += half_us > 0 ? half_us : 1;
  last.phase = core::Phase::kIdle;
  (void)engine.step(last, report);
  // Bounded: every call advances the prediction by the configured budget.
  while (report.status & engine::kHealthPredictionPending) (void)engine.continue_prediction(report);
}

BitRun run_bit_on_fresh_plant(const plant::EhsaParams& base, double k1_m3_s_pa,
                              double oil_temp_k, double supply_pa, const BitConfig& bit,
                              std::uint64_t seed) {
  plant::EhsaParams params = base;
  params.leakage.k1_m3_s_pa = k1_m3_s_pa;
  plant::EhsaPlant plant(params, seed);
  auto engine = std::make_unique<engine::PhmEngine>();
  engine::EngineConfig ec = bit_engine_config(bit);
  // Only the feature is read here, but init() requires a threshold.
  ec.failure.units = engine::ThresholdUnits::kIndicator;
  ec.failure.mean = ec.failure.lower = ec.failure.upper = 0.5;
  if (engine->init(ec) != core::Status::kOk)
    throw std::logic_error("bit_engine_config does not initialise the engine");
  sim::Environment env;
  env.oil_temp_k = oil_temp_k;
  env.supply_pa = supply_pa;
  engine::HealthReport report;
  core::SensorFrame last;
  BitRun out;
  out.bit = run_bit(plant, env, bit, 1, 1.0,
                    [&](const core::SensorFrame& f, const plant::PlantTruth&) {
                      (void)engine->step(f, report);
                      last = f;
                    });
  close_bit(*engine, last, plant.sample_period_s(), report);
  out.engine_feature =
      report.feature_new ? report.feature : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace ehsa::campaign
