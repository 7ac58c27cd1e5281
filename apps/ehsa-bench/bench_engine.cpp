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
#include <vector>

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
  config.call_cycle_budget = 0;  // the default engine's budget per call, as before the cycle budget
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

// BM_EngineFrameLoop/<n>: n frames of repeated BIT windows (2000 frames each: a spool triangle,
// dP = gain x spool, an idle frame closing the window) stepped in a plain C++ loop through a
// MultiChainEngine with eval::synthetic_engine_config(7), from a freshly initialised engine
// (init outside the timer). The C++ side of the Python module's batched step:
// tools/bench/python_step_batch.py builds the same frames and times Engine.step_batch on them.
std::vector<ehsa::core::SensorFrame> bit_window_frames(std::size_t n) {
  std::vector<ehsa::core::SensorFrame> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    ehsa::core::SensorFrame f = ehsa::core::pack(ehsa::core::EhsaSample{});
    const std::size_t bit = k / 2001 + 1, i = k % 2001;
    f.time_us = (k + 1) * 1000;
    f.usage_h = 2.0 * static_cast<double>(bit);
    f.value[ehsa::core::kChPos] = 0.01;
    if (i < 2000) {
      const double p = static_cast<double>(i) / 2000.0;
      const double tri = p < 0.5 ? 4.0 * p - 1.0 : 3.0 - 4.0 * p;
      f.phase = ehsa::core::Phase::kBit;
      f.window_id = static_cast<std::uint16_t>(bit);
      f.value[ehsa::core::kChSpool] = 40e-6 * tri;
      f.value[ehsa::core::kChDp] = 2.0e11 * f.value[ehsa::core::kChSpool];
    }
    out[k] = f;
  }
  return out;
}

void BM_EngineFrameLoop(benchmark::State& state) {
  const auto frames = bit_window_frames(static_cast<std::size_t>(state.range(0)));
  auto engine = std::make_unique<ehsa::engine::MultiChainEngine>();
  ehsa::engine::HealthReport r;
  for (auto _ : state) {
    state.PauseTiming();
    if (engine->init(ehsa::eval::synthetic_engine_config(7)) != ehsa::core::Status::kOk) {
      state.SkipWithError("engine init failed");
      return;
    }
    state.ResumeTiming();
    for (const auto& f : frames) benchmark::DoNotOptimize(engine->step(f, r));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_EngineFrameLoop)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
