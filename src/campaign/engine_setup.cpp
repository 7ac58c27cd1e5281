#include "ehsa/campaign/engine_setup.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace ehsa::campaign {

namespace {
template <class Engine>
void close_bit_t(Engine& engine, engine::HealthReport& report) {
  (void)engine.end_window(report);
  // Bounded: every call advances the prediction by the configured budget.
  while (report.status & engine::kHealthPredictionPending) (void)engine.continue_prediction(report);
}
}  // namespace

void close_bit(engine::PhmEngine& engine, engine::HealthReport& report) {
  close_bit_t(engine, report);
}
void close_bit(engine::PhmShapeEngine& engine, engine::HealthReport& report) {
  close_bit_t(engine, report);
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
  out.bit = sim::run_bit(plant, env, bit, 1, 1.0,
                         [&](const core::SensorFrame& f, const plant::PlantTruth&) {
                           (void)engine->step(f, report);
                         });
  close_bit(*engine, report);
  const engine::ChainReport& leak = report.chains[0];
  out.engine_feature = leak.feature_new ? leak.feature : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace ehsa::campaign
