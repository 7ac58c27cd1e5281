#include "ehsa/campaign/engine_setup.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace ehsa::campaign {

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
                              double oil_temp_k, double supply_pa, const sim::BitConfig& bit,
                              const sim::EngineFrontSettings& engine_settings,
                              std::uint64_t seed) {
  plant::EhsaParams params = base;
  params.leakage.k1_m3_s_pa = k1_m3_s_pa;
  plant::EhsaPlant plant(params, seed);
  auto engine = std::make_unique<engine::PhmEngine>();
  engine::EngineConfig ec = sim::bit_engine_config(engine_settings, bit);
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
  out.bit = sim::run_bit(plant, env, bit, 1, 1.0,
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
