// Worst-case execution budget of the PHM engine (onboard readiness issue): the longest single
// engine call in normal operation is a feature arriving while prognosis runs, which does the
// detector update, the particle-filter update (N = 1000: propagate, weight, resample), starts a
// RUL prediction and runs its first slice of `prediction_budget` particle-steps. Each iteration
// restores the same engine snapshot (untimed), so every timed call does exactly the same work
// and the figure is that call's cost, not an average over cheaper ones.
//   BM_EngineWorstStep/<budget>/<every_step>/<onset>
//     budget:     particle-steps per call (20000: eval::synthetic_engine_config; 50000: the
//                 default_engine_config budget)
//     every_step: 1 = resample on every update (the worst case; 0 = only when ESS < N/2)
//     onset:      1 = the feature that raises the alarm (prognosis start: particles drawn from
//                 the prior instead of updated), 0 = a feature 20 updates into prognosis
// Instruction counts per call (deterministic, unlike time) come from callgrind, collecting only
// inside ehsa_bench_wcet_step:
//   valgrind --tool=callgrind --toggle-collect=ehsa_bench_wcet_step
//     --callgrind-out-file=wcet.callgrind ./ehsa-bench --benchmark_filter=BM_EngineWorstStep
//   (one command line)
//   callgrind_annotate wcet.callgrind | head     (total Ir / calls = instructions per call)
// Each case runs a fixed 30 iterations, so the call count is known (30 per case).
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/eval/synthetic_history.hpp"

// Not inlined and with C linkage, so callgrind can collect exactly this call by name.
extern "C" __attribute__((noinline)) ehsa::core::Status ehsa_bench_wcet_step(
    ehsa::engine::PhmEngine& e, double usage_h, double feature, ehsa::engine::HealthReport& r) {
  return e.step_feature(usage_h, feature, r);
}

namespace {

namespace eng = ehsa::engine;
namespace ev = ehsa::eval;

void finish(eng::PhmEngine& e, eng::HealthReport& r) {
  for (int i = 0; i < 100000 && (r.status & eng::kHealthPredictionPending); ++i) {
    (void)e.continue_prediction(r);
  }
}

void BM_EngineWorstStep(benchmark::State& state) {
  eng::EngineConfig config = ev::synthetic_engine_config(7);
  config.prediction_budget = static_cast<std::uint32_t>(state.range(0));
  config.call_cycle_budget = 0;  // the slice is the budget given, taken in the updating call
  if (state.range(1) != 0) config.chains[0].filter.policy = ehsa::prognosis::ResamplingPolicy::kEveryStep;
  const bool onset = state.range(2) != 0;
  ev::SyntheticHistoryConfig hc;
  hc.seed = 3;
  const std::vector<ev::SyntheticPoint> history = ev::make_synthetic_history(hc);

  // Snapshot: the engine just before the chosen feature, with no prediction pending.
  auto snapshot = std::make_unique<eng::PhmEngine>();
  auto work = std::make_unique<eng::PhmEngine>();
  if (snapshot->init(config) != ehsa::core::Status::kOk) {
    state.SkipWithError("init failed");
    return;
  }
  eng::HealthReport r;
  std::size_t k = 0;
  std::size_t updates = 0;
  for (; k < history.size(); ++k) {
    *work = *snapshot;
    eng::HealthReport trial = r;
    (void)work->step_feature(history[k].usage_h, history[k].feature, trial);
    if (trial.chains[0].prognosis_active && (onset || ++updates > 20)) break;  // feature k is the one
    (void)snapshot->step_feature(history[k].usage_h, history[k].feature, r);
    finish(*snapshot, r);
  }
  if (k >= history.size()) {
    state.SkipWithError("history never reached the requested phase");
    return;
  }
  for (auto _ : state) {
    state.PauseTiming();
    *work = *snapshot;
    eng::HealthReport out = r;
    state.ResumeTiming();
    benchmark::DoNotOptimize(ehsa_bench_wcet_step(*work, history[k].usage_h, history[k].feature, out));
    benchmark::ClobberMemory();
  }
  state.counters["particles"] = static_cast<double>(config.chains[0].filter.particle_count);
  state.counters["budget"] = static_cast<double>(config.prediction_budget);
  state.counters["feature_index"] = static_cast<double>(k);
}
BENCHMARK(BM_EngineWorstStep)
    ->ArgsProduct({{20000, 50000}, {0, 1}, {0, 1}})
    ->Iterations(30)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
