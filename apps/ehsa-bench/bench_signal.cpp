// Per-sample signal conditioning cost (ARCHITECTURE.md: "per-sample work must be tiny"): the
// chain the engine runs on each 1 kHz frame for one channel, i.e. a 2nd-order Butterworth at
// the seed's 0.5 Hz, the filtered derivative of an LVDT position, and running statistics; and
// seed 001's F_fo2 extractor per sample.
// Reported per sample through SetItemsProcessed (items_per_second; ns/sample = 1e9 / that).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ehsa/core/rng.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/detect/detector.hpp"
#include "ehsa/features/filter_resistance.hpp"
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

// One sample of seed 001's F_fo2 extractor as the helicopter campaign configures it (four rod
// LVDT derivatives, the valves' tare following the oil by its exponent, the turbulent
// correction, the 83282 Walther law and density), on frames whose oil temperature moves every
// sample (noise): FilterResistanceExtractor::add(), timed per sample.
static void BM_FilterResistanceSampleFfo2(benchmark::State& state) {
  ehsa::features::FilterResistanceConfig c;
  c.dp_channel = 0;
  c.temp_channel = 1;
  c.flow_source = ehsa::features::FlowSource::kRodSpeeds;
  c.rod_count = 4;
  for (std::uint32_t i = 0; i < 4; ++i) {
    c.rod_channel[i] = static_cast<std::uint8_t>(2 + i);
    c.rod_area_m2[i] = i < 3 ? 20e-4 : 10e-4;
  }
  c.tare_flow_m3_s = 3.97 / 6.0e4;
  c.tare_viscosity_exponent = 0.21;
  c.turbulent_coef_pa_s2_m6 = 4.0e10;
  c.min_flow_m3_s = 0.0;
  c.settle_s = 0.0;
  c.walther_a = 8.9675;
  c.walther_b = 3.5662;
  c.thermal_expansion_1_k = 7.8e-4;
  ehsa::features::FilterResistanceExtractor x;
  if (x.configure(c, 1000.0) != ehsa::core::Status::kOk) {
    state.SkipWithError("configure");
    return;
  }
  constexpr std::size_t kFrames = 4096;
  std::vector<ehsa::core::SensorFrame> frames(kFrames);
  ehsa::core::Rng rng(5, 0);
  for (std::size_t k = 0; k < kFrames; ++k) {
    auto& f = frames[k];
    f.time_us = k * 1000u;
    f.channel_count = 8;
    f.value[0] = 2.0e4 * (1.0 + 0.01 * rng.normal());
    f.value[1] = 313.15 + 0.05 * rng.normal();
    for (std::size_t i = 0; i < 4; ++i) f.value[2 + i] = 0.01 * std::sin(0.01 * static_cast<double>(k) + static_cast<double>(i));
  }
  x.begin(frames[0]);
  std::size_t k = 0;
  for (auto _ : state) {
    x.add(frames[k]);
    k = (k + 1) % kFrames;
    if (k == 0) x.begin(frames[0]);  // a new window: time restarts with the frames
  }
  benchmark::DoNotOptimize(x.finish());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_FilterResistanceSampleFfo2);
