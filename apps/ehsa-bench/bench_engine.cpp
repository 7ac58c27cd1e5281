// PhmEngine benchmarks. BM_EngineStep: one 1 kHz sensor frame during a BIT run (conditioning +
// feature accumulation; the per-sample cost). BM_EngineFeatureStep: one feature arriving after
// detection: detector update, particle-filter update (N = 1000), restart of the prediction and
// its first slice at the default budget (EngineConfig{}.prediction_budget particle-steps); the
// worst single call of the engine in normal operation. Every timed call is such a call: the
// engine is brought to prognosis (alarm latched, filter initialised) with the timer paused,
// the timed calls are the later features of the synthetic history up to its end of life, and
// then the engine and the report are re-initialised (timer paused) and brought back to
// prognosis. Counters: particles, budget, and features_per_cycle (the timed calls per pass).
// BM_ClogEngineFeatureStep: the same call on seed 001's filter chain (PhmClogEngine), below.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/core/rng.hpp"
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

namespace {

// BM_ClogEngineFeatureStep: BM_EngineFeatureStep's call on seed 001's filter chain as the
// helicopter campaign runs it (PhmClogEngine: the clogging ratio and its rate seen through
// h(c) = kappa c / (1 - c), kappa 1.2; N = 1000; the campaign's grid scaled to the remaining
// life; the default prediction budget): one feature after detection, i.e. the detector update,
// the filter update with the h(c) likelihood, and the prediction's restart and first slice.
// The synthetic history is the campaign's law: c = t / 400 h, F = F0 (1 + 1.2 c / (1 - c)), 0.2 %
// noise, one feature per 1.5 FH flight after 100 baseline features; timed as in
// BM_EngineFeatureStep (reach prognosis untimed, time every later feature to c = 0.9).
void BM_ClogEngineFeatureStep(benchmark::State& state) {
  constexpr double kF0 = 7.8e7, kKappa = 1.2;
  ehsa::core::Rng rng(11, 3);
  std::vector<std::pair<double, double>> history;  // (usage h, feature)
  for (int k = 0; k < 100; ++k) history.emplace_back(1e-3 * k, kF0 * (1.0 + 0.002 * rng.normal()));
  for (double t = 1.5; t / 400.0 < 0.9; t += 1.5) {
    const double c = t / 400.0;
    history.emplace_back(t, kF0 * (1.0 + kKappa * c / (1.0 - c)) * (1.0 + 0.002 * rng.normal()));
  }
  ehsa::engine::EngineConfig config = ehsa::engine::default_engine_config();
  config.checks.channel_count = 0;
  config.temperature_channel = ehsa::engine::kNoChannel;
  for (const std::uint8_t ch : {std::uint8_t{0}, std::uint8_t{1}, std::uint8_t{2}}) {
    ehsa::engine::ScreenedChannel& s = config.checks.channels[config.checks.channel_count++];
    s.channel = ch;
    s.role = ehsa::engine::ChannelRole::kRequired;
    s.limits = ehsa::engine::ChannelLimits{-1e7, 1e7, std::numeric_limits<double>::infinity(), 0.0, 0};
  }
  ehsa::engine::ChainConfig& c = config.chains[0];
  c.window_phase = ehsa::core::Phase::kFlight;
  c.feature_kind = ehsa::features::FeatureKind::kFilterResistance;
  c.filter_resistance.dp_channel = 0;
  c.filter_resistance.temp_channel = 1;
  c.filter_resistance.flow_channel = 2;
  c.detector.min_relative_sd = 0.005;
  c.failure.units = ehsa::engine::ThresholdUnits::kFeature;
  c.failure.mean = kF0 * (1.0 + kKappa * 9.0);
  c.failure.lower = kF0 * (1.0 + kKappa * 0.883 / 0.117);
  c.failure.upper = kF0 * (1.0 + kKappa * 0.913 / 0.087);
  c.failure.sd = 0.25 * (c.failure.upper - c.failure.lower);
  c.growth_form = ehsa::prognosis::GrowthForm::kClogging;
  c.clog_kappa = kKappa;
  c.measurement_sd_relative = 0.05;
  c.filter.particle_count = 1000;
  c.prediction_dt_h = 2.0;
  c.horizon_steps = 300;
  c.prediction_span_factor = 3.0;
  c.prediction_dt_min_h = 0.05;
  c.prediction_dt_max_h = 20.0;
  auto engine = std::make_unique<ehsa::engine::PhmClogEngine>();
  ehsa::engine::HealthReport r;
  auto reach_prognosis = [&]() -> std::size_t {
    r = ehsa::engine::HealthReport{};
    if (engine->init(config) != ehsa::core::Status::kOk) return history.size();
    std::size_t k = 0;
    for (; k < history.size() && !r.chains[0].prognosis_active; ++k)
      (void)engine->step_feature(history[k].first, history[k].second, r);
    return k;
  };
  std::size_t k = reach_prognosis();
  if (k >= history.size()) {
    state.SkipWithError("the synthetic clogging history never reached prognosis");
    return;
  }
  const std::size_t first_timed = k;
  for (auto _ : state) {
    if (k >= history.size()) {
      state.PauseTiming();
      k = reach_prognosis();
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(engine->step_feature(history[k].first, history[k].second, r));
    ++k;
  }
  state.counters["particles"] = static_cast<double>(c.filter.particle_count);
  state.counters["budget"] = static_cast<double>(config.prediction_budget);
  state.counters["features_per_cycle"] = static_cast<double>(history.size() - first_timed);
  state.counters["engine_bytes"] = static_cast<double>(sizeof(ehsa::engine::PhmClogEngine));
}
BENCHMARK(BM_ClogEngineFeatureStep)->Unit(benchmark::kMicrosecond);

}  // namespace
