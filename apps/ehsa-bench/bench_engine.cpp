// PhmEngine benchmarks. BM_EngineStep: one 1 kHz sensor frame during a BIT run (conditioning +
// feature accumulation; the per-sample cost). BM_EngineFeatureStep: one feature arriving after
// detection: detector update, particle-filter update (N = 1000), restart of the prediction and
// its first slice at the default budget (EngineConfig{}.prediction_budget particle-steps); the
// worst single call of the engine in normal operation. Every timed call is such a call: the
// engine is brought to prognosis (alarm latched, filter initialised) with the timer paused,
// the timed calls are the later features of the synthetic history up to its end of life, and
// then the engine and the report are re-initialised (timer paused) and brought back to
// prognosis. Counters: particles, budget, and features_per_cycle (the timed calls per pass).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/eval/synthetic_history.hpp"

namespace {

void BM_EngineStep(benchmark::State& state) {
  auto engine = std::make_unique<ehsa::engine::PhmEngine>();
  if (engine->init(ehsa::eval::synthetic_engine_config(1)) != ehsa::core::Status::kOk) {
    state.SkipWithError("engine init failed");
    return;
  }
  ehsa::core::EhsaSample sample;
  sample.phase = ehsa::core::Phase::kBit;
  sample.bit_id = 1;
  ehsa::core::SensorFrame f = ehsa::core::pack(sample);
  ehsa::engine::HealthReport r;
  std::uint64_t i = 0;
  for (auto _ : state) {
    ++i;
    f.time_us = i * 1000;
    f.value[ehsa::core::kChSpool] = 40e-6 * std::sin(1e-3 * static_cast<double>(i & 4095));
    f.value[ehsa::core::kChDp] = 2e11 * f.value[ehsa::core::kChSpool];
    benchmark::DoNotOptimize(engine->step(f, r));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EngineStep);

void BM_EngineFeatureStep(benchmark::State& state) {
  ehsa::eval::SyntheticHistoryConfig hc;
  const auto history = ehsa::eval::make_synthetic_history(hc);
  auto engine = std::make_unique<ehsa::engine::PhmEngine>();
  auto config = ehsa::eval::synthetic_engine_config(1);
  config.prediction_budget = ehsa::engine::EngineConfig{}.prediction_budget;
  ehsa::engine::HealthReport r;
  // Bring the engine to prognosis (alarm latched), then time further features. The report is
  // reset too: it still says prognosis_active from the previous pass, which would otherwise
  // end the loop at once and time the healthy baseline's features.
  auto reach_prognosis = [&]() -> std::size_t {
    r = ehsa::engine::HealthReport{};
    if (engine->init(config) != ehsa::core::Status::kOk) return history.size();
    std::size_t k = 0;
    for (; k < history.size() && !r.chains[0].prognosis_active; ++k) {
      (void)engine->step_feature(history[k].usage_h, history[k].feature, r);
    }
    return k;
  };
  std::size_t k = reach_prognosis();
  if (k >= history.size()) {
    state.SkipWithError("the synthetic history never reached prognosis");
    return;
  }
  const std::size_t first_timed = k;
  for (auto _ : state) {
    if (k >= history.size()) {
      state.PauseTiming();
      k = reach_prognosis();
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(engine->step_feature(history[k].usage_h, history[k].feature, r));
    ++k;
  }
  state.counters["particles"] = static_cast<double>(config.chains[0].filter.particle_count);
  state.counters["budget"] = static_cast<double>(config.prediction_budget);
  state.counters["features_per_cycle"] = static_cast<double>(history.size() - first_timed);
}
BENCHMARK(BM_EngineFeatureStep)->Unit(benchmark::kMicrosecond);

}  // namespace
