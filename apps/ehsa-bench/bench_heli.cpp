// Helicopter benchmarks. BM_HeliFirstAssembly: one 1 kHz sample of the first helicopter
// assembly (HeliSimulation: 2 pumps/PCMs, 4 tandem actuators, swash plate, 112 states, four
// position loops) with the N_b/rev rotor loads and frame vibration on (/1) or off (/0), under a
// 1 Hz cyclic and
// collective sine, at the reference integrator settings (BDF2, 1e-3). It is not yet the issue's
// BM_PlantHelicopter: no mission profile, and the model forms the Jacobian by difference quotients
// on the dense 112 x 112 matrix (the sparse component Jacobian and KLU are the next step);
// the sensors (with noise) are read every sample and, since the loops moved onto the rod LVDT
// readings (controller.loop_feedback), close the loops; the figures below predate that.
// Counters: rt_factor (simulated s per CPU s), CVODE steps, RHS evaluations (incl. the
// difference quotients), Jacobians and LU setups per sample.
//
// Measured 2026-12-18 on the shared 2-core machine, CPU time per sample (loads on / off):
//   currents and plate load stepped per sample, frame extrapolated: 2.38 / 1.29 ms, 58 / 39
//     steps, 13.0 / 7.8 LU per sample (0.42x / 0.78x real time)
//   first-order hold of currents and plate load, continuous frame motion (now):
//     1.47 / 1.20 ms, 34 / 28 steps, 8.0 / 6.8 LU per sample (0.68x / 0.84x)
//   force equalisation K_eq 1e-9 -> 3e-10 A/Pa (1e-9 made the TRA's equalisation loop a 20 MPa
//     limit cycle at tight tolerances, which BDF2 at 1e-3 damped into 28 steps per sample):
//     1.31 ms / 0.21 ms, 25 / 3.9 steps, 7.1 / 1.3 LU per sample (0.77x / 4.7x)
//   on HeliPlant (SampledPlant<HeliSampledModel> through the HeliSimulation wrapper), loops on
//     the rod LVDT readings, A/B against main's binary in the same minutes at load 7 on 2
//     cores: 1.38-1.43 / 0.23-0.26 ms, 25.1 / 3.7 steps, 7.3 / 1.5 LU per sample (main:
//     1.48-1.52 / 0.27-0.29 ms, 24.6 / 4.4 steps, 7.2 / 1.5 LU)
// With loads on, the N_b/rev load and the frame vibration drive the lightly damped joint and
// rod-end modes (zeta ~0.04 at 400-800 Hz on 6-14 kg); with joint and rod-end damping x30 the
// stepped-input case had fallen from 40 to 2.3 steps per sample. The 100x target needs fewer
// steps there and the sparse Jacobian with KLU (the dense 112 x 112 LU and the 112-RHS
// difference quotients are most of the cost per setup).
#include <benchmark/benchmark.h>

#include "bench_counters.hpp"

#include <cmath>

#include "ehsa/plant/heli/heli_simulation.hpp"

namespace {

void BM_HeliFirstAssembly(benchmark::State& state) {
  const ehsa::plant::HeliParams p;
  ehsa::plant::HeliSimulation sim(p, ehsa::plant::HeliCondition{}, 42, state.range(0) != 0);
  const double dt = p.controller.sample_period_s;
  long k = 0;
  auto command = [&] {
    const double w = 2.0 * 3.141592653589793 * static_cast<double>(k) * dt;
    return ehsa::plant::HeliCommand{0.005 * std::sin(w), 0.02 * std::sin(w), 0.01 * std::cos(w), 0.003 * std::sin(w)};
  };
  for (int i = 0; i < 300; ++i, ++k) sim.step(command());  // start-up transient out
  const auto s0 = sim.stats();
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.step(command()));
    ++k;
  }
  set_plant_counters(state, s0, sim.stats(), dt);
}
BENCHMARK(BM_HeliFirstAssembly)->Arg(1)->Arg(0)->MinTime(2.0)->Unit(benchmark::kMicrosecond);

}  // namespace
