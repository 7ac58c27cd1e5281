// ehsa::sim benchmarks (host side; none of this runs on target).
// BM_LoadReferenceParams: parse and validate the built-in config/ehsa_reference.yaml (every
//   visit_params key, ranges, the plant's cross-field rules) - the start-up cost of every app.
// BM_CsvRow: format one CSV row (29 columns, %.9g) - the output cost per sample of ehsa-sim.
// BM_CommandProfileChirp: one log-chirp command sample.
// BM_RunScenarioStep1mm: 1 s of the step_1mm scenario through run_scenario() with the output
//   discarded; rt_factor = simulated seconds per second, i.e. what ehsa-sim prints minus I/O.
#include <benchmark/benchmark.h>

#include "ehsa/core/ehsa_channels.hpp"

#include "ehsa/sim/params_config.hpp"
#include "ehsa/sim/run.hpp"
#include "ehsa/sim/scenario.hpp"
#include "ehsa/sim/scenario_config.hpp"

namespace {

void BM_LoadReferenceParams(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ehsa::sim::load_builtin_params());
}
BENCHMARK(BM_LoadReferenceParams);

void BM_CsvRow(benchmark::State& state) {
  ehsa::core::EhsaSample sample;
  sample.time_us = 123456;
  sample.pos_m = 1.234567891e-3;
  sample.dp_pa = -3.3345678e6;
  const ehsa::core::SensorFrame frame = ehsa::core::pack(sample);
  ehsa::plant::PlantTruth truth;
  truth.p1_pa = 10.5e6;
  truth.leak_m3_s = 1.3e-8;
  ehsa::sim::CommandSample cmd;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ehsa::sim::csv_row(ehsa::sim::SampleRecord{frame, truth, cmd}));
  }
}
BENCHMARK(BM_CsvRow);

void BM_CommandProfileChirp(benchmark::State& state) {
  ehsa::sim::ScenarioSpec s;
  s.type = ehsa::sim::ScenarioType::kChirp;
  s.amplitude_m = 5e-4;
  s.f0_hz = 0.1;
  s.f1_hz = 50.0;
  s.sweep_s = 30.0;
  s.sweep = ehsa::sim::SweepKind::kLog;
  const ehsa::sim::CommandProfile profile(s);
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(profile.at(t));
    t += 1e-3;
  }
}
BENCHMARK(BM_CommandProfileChirp);

void BM_RunScenarioStep1mm(benchmark::State& state) {
  const auto params = ehsa::sim::load_builtin_params();
  const auto scenarios = ehsa::sim::load_builtin_scenarios();
  const auto& scenario = scenarios.find("step_1mm");
  ehsa::sim::RunOptions options;
  options.duration_s = 1.0;
  options.seed = 42;
  double simulated_s = 0.0;
  for (auto _ : state) {
    const auto summary = ehsa::sim::run_scenario(params, scenario, options,
                                                 [](const ehsa::sim::SampleRecord&) {});
    simulated_s += summary.sim_time_s;
  }
  state.counters["rt_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RunScenarioStep1mm)->Unit(benchmark::kMillisecond);

}  // namespace
