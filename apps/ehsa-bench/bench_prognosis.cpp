// Particle-filter benchmarks on the synthetic exponential degradation (synthetic_workload.hpp:
// truth a = 0.05, x0 = 0.01, dt = 0.5, sigma = 0.005, threshold x >= 1). Names are fixed:
// BM_ParticleFilterUpdate/<N>, BM_RulPrediction/<N>.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdlib>

#include "ehsa/core/rng.hpp"
#include "ehsa/prognosis/growth_model.hpp"
#include "ehsa/prognosis/particle_filter.hpp"
#include "ehsa/prognosis/predictor.hpp"
#include "synthetic_workload.hpp"

namespace {

using ehsa::core::Status;
using namespace ehsa::prognosis;

using BenchFilter = ParticleFilter<GrowthModel, 10000>;
BenchFilter g_filter;  // static storage: the object holds every buffer inline
Predictor<GrowthModel, 10000, 512> g_predictor;

using ehsa::bench::kDt;
using ehsa::bench::kRate;
using ehsa::bench::kSigma;
using ehsa::bench::kX0;
using ehsa::bench::synthetic_model;

double truth(std::size_t k) { return kX0 * std::exp(kRate * kDt * static_cast<double>(k)); }

// Filter initialised with N particles and run to mid-life (t = 46, step 92 of 185).
void run_to_mid_life(std::size_t n, ehsa::core::Rng& noise,
                     ResamplingPolicy policy = ResamplingPolicy::kEveryStep) {
  FilterConfig fc;
  fc.particle_count = n;
  fc.policy = policy;
  fc.seed = 42;
  if (g_filter.init(synthetic_model(), fc) != Status::kOk) std::abort();
  for (std::size_t k = 1; k <= 92; ++k)
    if (g_filter.update(truth(k) + noise.normal(0.0, kSigma), kDt) != Status::kOk) std::abort();
}

void BM_ParticleFilterUpdate(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  ehsa::core::Rng noise(7);
  run_to_mid_life(n, noise);
  // Alternate measurements around mid-life so the filter keeps doing real work.
  std::size_t k = 92;
  for (auto _ : state) {
    const Status s = g_filter.update(truth(k) + noise.normal(0.0, kSigma), kDt);
    benchmark::DoNotOptimize(s);
    k = k < 100 ? k + 1 : 92;
  }
  state.counters["particles"] = static_cast<double>(n);
  state.counters["sizeof_filter_1000_B"] =
      static_cast<double>(sizeof(ParticleFilter<GrowthModel, 1000>));
}
BENCHMARK(BM_ParticleFilterUpdate)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

// The engine's policy (resample when ESS < N/2, multiply the weights otherwise).
void BM_ParticleFilterUpdateEss(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  ehsa::core::Rng noise(7);
  run_to_mid_life(n, noise, ResamplingPolicy::kWhenEssBelow);
  std::size_t k = 92;
  std::size_t resampled = 0, updates = 0;
  for (auto _ : state) {
    const Status s = g_filter.update(truth(k) + noise.normal(0.0, kSigma), kDt);
    benchmark::DoNotOptimize(s);
    resampled += g_filter.resampled_last() ? 1 : 0;
    ++updates;
    k = k < 100 ? k + 1 : 92;
  }
  state.counters["particles"] = static_cast<double>(n);
  state.counters["resampled_share"] =
      updates > 0 ? static_cast<double>(resampled) / static_cast<double>(updates) : 0.0;
}
BENCHMARK(BM_ParticleFilterUpdateEss)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_RulPrediction(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  ehsa::core::Rng noise(7);
  run_to_mid_life(n, noise);
  PredictionConfig pc;
  if (pc.hazard.set_uniform(1.0, 1.0) != Status::kOk) std::abort();
  pc.dt = kDt;
  pc.horizon_steps = 512;
  pc.summary.histogram_bin_width = 5.0;
  pc.summary.histogram_bins = 64;
  for (auto _ : state) {
    const Status s = g_predictor.predict(g_filter, pc);
    benchmark::DoNotOptimize(s);
  }
  state.counters["median_rul"] = g_predictor.rul().median;
  state.counters["beyond"] = g_predictor.rul().mass_beyond_horizon;
}
BENCHMARK(BM_RulPrediction)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
