// Helicopter benchmarks (seed 001's system: HeliSimulation, now a thin wrapper over HeliPlant =
// SampledPlant<HeliSampledModel>; 2 pumps/PCMs, 4 tandem actuators, swash plate, 112 CVODE
// states, four position loops closed on the rod LVDT readings, sensors with noise read every
// sample).
//
// BM_PlantHelicopter (the benchmark) times one 1 kHz sample of HeliSimulation::step()
// in the "forward-flight" scenario of plant/heli/mission.hpp (cruise trim with 0.5 Hz control
// activity on all four axes), N_b/rev rotor loads and frame vibration on, sensor noise on (the
// HeliSensorFrame with noise and ADC is built every sample): the four loops, the load draws,
// the CVODE advance over the sample and the sensor sample, after 300 samples of start-up, at
// the settings of heli_cvode_options (BDF2, rel_tol 1e-3, KLU on the 682-entry structural
// pattern with the 29-colour difference-quotient Jacobian). Counters per sample: rt_factor
// (simulated s per CPU s), CVODE steps, RHS evaluations (all of the model's: CVODE's and the
// difference quotients'), Jacobians, linear-solver setups.
// BM_HeliFirstAssembly (kept for its history): the same simulation under a 1 Hz sine on all
// axes, loads on (/1) or off (/0); its rhs_per_sample is CVODE's count only (without the
// model's difference quotients).
//
// Measured 2026-12-18 on the shared 2-core machine, CPU time per sample, BM_HeliFirstAssembly
// (loads on / off):
//   currents and plate load stepped per sample, frame extrapolated: 2.38 / 1.29 ms, 58 / 39
//     steps, 13.0 / 7.8 LU per sample (0.42x / 0.78x real time)
//   first-order hold of currents and plate load, continuous frame motion:
//     1.47 / 1.20 ms, 34 / 28 steps, 8.0 / 6.8 LU per sample (0.68x / 0.84x)
//   force equalisation K_eq 1e-9 -> 3e-10 A/Pa (1e-9 made the TRA's equalisation loop a 20 MPa
//     limit cycle at tight tolerances, which BDF2 at 1e-3 damped into 28 steps per sample):
//     1.31 ms / 0.21 ms, 25 / 3.9 steps, 7.1 / 1.3 LU per sample (0.77x / 4.7x)
//   again at the start of the speed work (same moments as the rows below): 1.39-1.46 / 0.19-0.27
//     ms, 21-25 / 3.5-4.4 steps, 6.6-7.2 / 1.1-1.5 LU, 2.1-2.4 / 0.26-0.38 dense DQ Jacobians of
//     112 RHS each per sample
//   frame broadband as a quadratic B-spline (C1, rotor_loads.hpp) and the pump control
//     chamber's bulk-modulus floor (hydraulic_system.hpp): 1.15-1.39 ms, 19.4-20.9 steps (loads on)
//   coloured DQ Jacobian (29 RHS) on the structural pattern, KLU: 0.26 / 0.054 ms, 20.1 / 4.0
//     steps, 6.1 / 1.3 LU per sample (3.8x / 18x real time)
// With loads on, CVODE's weighted local errors are largest on the sleeve and rod speeds (TRA rod
// and sleeve, MRA rods: ~90 % of the error norm) and Newton fails to converge ~2 times per
// sample: the lightly damped joint and rod-end modes (zeta ~0.04 at 400-900 Hz on 3-12 kg) rung
// by the broadband frame motion (without it: 4.2 steps per sample, as with loads off), with the
// seal friction's smooth sign (1 mm/s wide) crossed by the vibration's relative speed.
// Loosening only the speed tolerances (x30, x100) lost both supplies (to 2 MPa, rods on their
// stops) in forward flight: not a usable lever.
// BM_PlantHelicopter, first figure: 339 us per sample (2.9x real time), 23.8 steps, 117 RHS (79
// of them difference quotients), 2.6 Jacobians, 7.1 KLU setups per sample; with the compiled
// sparse-matrix kernels (integrator.cpp; perf: 14 % -> 4 %) 288-318 us (3.1-3.5x), the same
// counts. BM_PlantHelicopterWideFriction at that point: 57 us, 8.8 steps (17x). Variants measured
// the same minutes (forward flight, 0.5 s each; not kept as benchmarks): BDF order 5 / 3 with
// stability-limit detection 40 / 33 steps; LU-setup gamma threshold 0.6 / 1.0: 24.8 / 26.0
// steps; seal friction smooth-sign width 10 mm/s instead of 1 mm/s: 8.8 steps, 0.03 Newton
// failures (from 2.6), 76 us per sample (13x), at 3-5 bar rms in chamber dP against the 1 mm/s
// model (plant README: a physics decision, not adopted; BM_PlantHelicopterWideFriction).
#include <benchmark/benchmark.h>

#include "bench_counters.hpp"

#include <cmath>

#include "ehsa/plant/heli/heli_simulation.hpp"
#include "ehsa/plant/heli/mission.hpp"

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

void plant_helicopter(benchmark::State& state, const ehsa::plant::HeliParams& p) {
  const ehsa::plant::HeliScenario sc = ehsa::plant::heli_scenario("forward-flight");
  ehsa::plant::HeliSimulation sim(p, sc.condition, 42, true);
  const double dt = p.controller.sample_period_s;
  for (int i = 0; i < 300; ++i) sim.step(sc.mission.command(sim.time_s()));  // start-up transient out
  const auto s0 = sim.stats();
  const long rhs0 = sim.model().rhs_evaluations();
  for (auto _ : state) benchmark::DoNotOptimize(sim.step(sc.mission.command(sim.time_s())));
  set_plant_counters(state, s0, sim.stats(), dt);
  state.counters["rhs_per_sample"] =
      static_cast<double>(sim.model().rhs_evaluations() - rhs0) / static_cast<double>(state.iterations());
}
void BM_PlantHelicopter(benchmark::State& state) { plant_helicopter(state, ehsa::plant::HeliParams{}); }
BENCHMARK(BM_PlantHelicopter)->MinTime(2.0)->Unit(benchmark::kMicrosecond);

// The same with the seal friction's smooth-sign width at 10 mm/s instead of the reference 1 mm/s
// (the measured lever of the plant README, not the reference model).
void BM_PlantHelicopterWideFriction(benchmark::State& state) {
  ehsa::plant::HeliParams p;
  p.friction.seal_velocity_m_s = 1.0e-2;
  plant_helicopter(state, p);
}
BENCHMARK(BM_PlantHelicopterWideFriction)->MinTime(2.0)->Unit(benchmark::kMicrosecond);

}  // namespace
