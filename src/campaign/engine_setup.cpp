#include "ehsa/campaign/engine_setup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace ehsa::campaign {

engine::EngineConfig bit_engine_config(const BitConfig& bit) {
  engine::EngineConfig c = engine::default_engine_config();
  engine::ChainConfig& ch = c.chains[0];
  features::PressureGainConfig& g = ch.pressure_gain.gain;
  const auto [lo, hi] = std::minmax_element(bit.dp_levels_pa.begin(), bit.dp_levels_pa.end());
  // Half a level step of margin around the extreme levels: their settled samples are inside,
  // the start-up from 0 Pa and the release at the end are outside.
  const double margin = 0.375 * (*lo);
  g.dp_min_pa = *lo - margin;
  g.dp_max_pa = *hi + margin;
  g.max_dp_rate_pa_s = 1.0e6;
  g.spool_band_m = 1.0e-3;      // the pressure levels set the spool; no window on it
  g.max_rod_speed_m_s = 2.0e-3; // rod on the stop
  g.min_samples = 200;
  g.regression = features::GainRegression::kSpoolOnPressure;
  g.min_dp_spread_pa = 0.25 * (*hi - *lo);
  ch.pressure_gain.settle_s = bit.approach_s + bit.dwell_s;  // nothing before pressure control counts
  ch.detector.direction = detect::Direction::kRising;  // spool per pressure rises with leakage
  // Rod LVDT stuck-at check (off in the engine's defaults, whose synthetic frames hold the rod
  // exactly still): the plant's noisy LVDT repeats a value at most 5 samples in a row over
  // healthy BITs (tests/engine/test_engine_plant_bit.cpp), so 50 leaves a wide margin.
  if (engine::ScreenedChannel* pos = engine::find_channel(c.checks, core::kChPos))
    pos->limits.stuck_frames = 50;
  return c;
}

void close_bit(engine::PhmEngine& engine, engine::HealthReport& report) {
  (void)engine.end_window(report);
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
  engine::FailureThreshold& t = ec.chains[0].failure;
  t.units = engine::ThresholdUnits::kIndicator;
  t.mean = t.lower = t.upper = 0.5;
  if (engine->init(ec) != core::Status::kOk)
    throw std::logic_error("bit_engine_config does not initialise the engine");
  sim::Environment env;
  env.oil_temp_k = oil_temp_k;
  env.supply_pa = supply_pa;
  engine::HealthReport report;
  BitRun out;
  out.bit = run_bit(plant, env, bit, 1, 1.0,
                    [&](const core::SensorFrame& f, const plant::PlantTruth&) {
                      (void)engine->step(f, report);
                    });
  close_bit(*engine, report);
  const engine::ChainReport& leak = report.chains[0];
  out.engine_feature = leak.feature_new ? leak.feature : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace ehsa::campaign
