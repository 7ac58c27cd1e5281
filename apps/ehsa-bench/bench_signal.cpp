// Per-sample signal conditioning cost (ARCHITECTURE.md: "per-sample work must be tiny"): the
// chain the engine runs on each 1 kHz frame for one channel, i.e. a 2nd-order Butterworth at
// the seed's 0.5 Hz, the filtered derivative of an LVDT position, and running statistics.
// Reported per sample through SetItemsProcessed (items_per_second; ns/sample = 1e9 / that).
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "ehsa/core/rng.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/detect/detector.hpp"
#include "ehsa/signal/derivative.hpp"
#include "ehsa/signal/low_pass.hpp"
#include "ehsa/signal/running_stats.hpp"

namespace {

std::vector<double> lvdt_like_samples(std::size_t n) {
  ehsa::core::Rng rng(2024);
  std::vector<double> x(n);
  double pos_m = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    pos_m += 1e-5 * rng.normal();          // slow random walk of the rod (m)
    x[i] = pos_m + 2e-6 * rng.normal();    // LVDT noise (m)
  }
  return x;
}

void BM_SignalChain(benchmark::State& state) {
  // One fixed block of 1000 samples (1 s at 1 kHz) per iteration, so the name is just
  // BM_SignalChain and its figure compares over time; items/s gives the per-sample cost.
  constexpr std::size_t block = 1000;
  const std::vector<double> x = lvdt_like_samples(block);
  ehsa::signal::LowPass2 lp;
  ehsa::signal::Derivative speed;
  ehsa::signal::RunningStats stats;
  if (lp.configure(0.5, 1000.0) != ehsa::core::Status::kOk ||
      speed.configure(20.0, 1000.0) != ehsa::core::Status::kOk) {
    state.SkipWithError("configure failed");
    return;
  }
  lp.reset(x[0]);
  speed.reset(x[0]);
  for (auto _ : state) {
    unsigned refused = 0;
    for (std::size_t i = 0; i < block; ++i) {
      refused += lp.update(x[i]) == ehsa::core::Status::kOk ? 0u : 1u;
      refused += speed.update(x[i]) == ehsa::core::Status::kOk ? 0u : 1u;
      refused += stats.update(lp.value()) == ehsa::core::Status::kOk ? 0u : 1u;
    }
    benchmark::DoNotOptimize(refused);
    benchmark::DoNotOptimize(lp.value());
    benchmark::DoNotOptimize(speed.value());
    benchmark::DoNotOptimize(stats.variance());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(block));
}
BENCHMARK(BM_SignalChain);

// One detector update per feature value (features arrive once per BIT/flight, so this is not a
// per-sample cost; measured to show it is O(1) with a full window).
void BM_DetectorUpdate(benchmark::State& state) {
  ehsa::detect::Detector d;
  if (d.configure(ehsa::detect::DetectorConfig{}) != ehsa::core::Status::kOk) {
    state.SkipWithError("configure failed");
    return;
  }
  ehsa::core::Rng rng(7);
  std::vector<double> v(4096);
  for (double& e : v) e = rng.normal();
  for (std::size_t i = 0; i < 100; ++i) benchmark::DoNotOptimize(d.update(v[i]));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(d.update(v[i]));
    i = (i + 1) & 4095u;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_DetectorUpdate);

}  // namespace
