// Plant benchmarks. BM_PlantReferenceEhsa: one 1 kHz sample of the reference EHSA (default
// parameters, noise on) under a flight-like command: 1.5 Hz, 4 mm sine airborne at 110 m/s
// with Dryden gusts. Counters: rt_factor = simulated seconds per CPU second (the brief asks
// >= 500, aim 1000), and CVODE steps, RHS and Jacobian evaluations and LU setups per sample.
// BM_PlantReferenceEhsaQuiet: the same with sensor noise off, the floor set by the model's
// own dynamics.
#include <benchmark/benchmark.h>

#include <cmath>

#include "ehsa/plant/ehsa_plant.hpp"

namespace {

void run_plant(benchmark::State& state, const ehsa::plant::EhsaParams& p) {
  ehsa::plant::EhsaPlant plant(p, 42);
  ehsa::plant::PlantInputs in;
  in.on_ground = false;
  in.airspeed_m_s = 110.0;
  in.altitude_m = 300.0;
  const double dt = plant.sample_period_s();
  long k = 0;
  for (int i = 0; i < 500; ++i, ++k) plant.step(in);  // leave the start-up transient out
  const auto s0 = plant.stats();
  for (auto _ : state) {
    in.pos_cmd_m = 0.004 * std::sin(2.0 * 3.141592653589793 * 1.5 * static_cast<double>(k) * dt);
    benchmark::DoNotOptimize(plant.step(in));
    ++k;
  }
  const auto s1 = plant.stats();
  const double n = static_cast<double>(state.iterations());
  state.counters["rt_factor"] = benchmark::Counter(n * dt, benchmark::Counter::kIsRate);
  state.counters["steps_per_sample"] = static_cast<double>(s1.steps - s0.steps) / n;
  state.counters["rhs_per_sample"] = static_cast<double>(s1.rhs_evals - s0.rhs_evals) / n;
  state.counters["jac_per_sample"] = static_cast<double>(s1.jac_evals - s0.jac_evals) / n;
  state.counters["lu_per_sample"] = static_cast<double>(s1.lin_setups - s0.lin_setups) / n;
}

void BM_PlantReferenceEhsa(benchmark::State& state) { run_plant(state, ehsa::plant::EhsaParams{}); }
BENCHMARK(BM_PlantReferenceEhsa)->MinTime(2.0);

void BM_PlantReferenceEhsaQuiet(benchmark::State& state) {
  ehsa::plant::EhsaParams p;
  p.sensors.rod_lvdt.ch.noise_sd = 0.0;
  run_plant(state, p);
}
BENCHMARK(BM_PlantReferenceEhsaQuiet)->MinTime(2.0);

}  // namespace
