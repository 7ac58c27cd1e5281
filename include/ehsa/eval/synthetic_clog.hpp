#pragma once
// A synthetic filter life as sensor frames for seed 001's clogging engine (engine::PhmClogEngine,
// F_fo1 on prognosis::ClogGrowthModel): the scenario of the clog determinism vectors, written
// once for the x86-64 test that records them (tests/engine/test_determinism_vectors.cpp,
// tests/golden/determinism_clog.txt) and the bare-metal Cortex-M7 image that must print the
// same lines (apps/ehsa-baremetal/main.cpp, compared by .ci/embedded). Header-only like
// synthetic_history.hpp, but everything here also runs on the target: no allocation, no
// exceptions, no I/O (the callers format the lines from synthetic_clog_fields()).
//
// The life, as tests/engine/test_engine_filter_feature.cpp's run_clog_engine() flies it: a clean
// baseline of 30 windows within the first 1.5 h (0.05 h apart), then one window per 3 h flight
// with the element clogging linearly in usage, c = (t - 1.5 h) / life, until c reaches the
// failure level 0.9 (exclusive). The window's resistance is R0 (1 + h(c)) (h(c) = kappa c /
// (1 - c)^n, kappa 0.96, n 1) with a 2 % window-to-window scatter, its flow 25-30 l/min, and
// here also its tank temperature 35-50 C: the frames' dP is R Q nu(T) / nu_40, so the
// extractor's viscosity reference (exp of the Vogel law) is in the vectors, with 0.5 % noise on
// every frame's dP for its low-passes. Every value comes from core::Rng in a fixed order.
//
// The engine is configured as the tests configure it (tests/engine/engine_fixtures.hpp's
// filter_engine_config(), then run_clog_engine()'s clogging chain: failure at h(0.9), 2 %
// relative measurement noise, 500 particles, 2 h prediction steps over 400 steps).
#include <cmath>
#include <cstdint>
#include <limits>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/features/filter_resistance.hpp"
#include "ehsa/prognosis/clog_growth_model.hpp"

namespace ehsa::eval {

// The helicopter's channels of tests/engine/engine_fixtures.hpp: filter dP, tank temperature,
// flow.
constexpr std::uint8_t kClogDpChannel = 20, kClogTempChannel = 21, kClogFlowChannel = 22;

struct SyntheticClogConfig {
  double clean_resistance = 1.2e9;  ///< R0, clean element at 40 C (Pa s/m^3)
  double kappa = 0.96;              ///< h's gain (-), the engine's clog_kappa
  double exponent = 1.0;            ///< h's exponent n (-), the engine's clog_exponent
  int baseline_windows = 30;        ///< clean windows (the detector's baseline)
  double baseline_step_h = 0.05;    ///< usage between baseline windows (h)
  double flight_h = 3.0;            ///< usage between flight windows after the baseline (h)
  double life_h = 300.0;            ///< c = (t - t_baseline) / life_h after the baseline
  double failure_clog = 0.9;        ///< c at the end of life (-): the engine's failure level
  double window_scatter = 0.02;     ///< relative sd of a window's resistance
  double frame_noise = 0.005;       ///< relative sd of a frame's dP
  double min_temp_k = 308.15;       ///< a window's tank temperature, uniform in [min, max] (K)
  double max_temp_k = 323.15;
  int frames_per_window = 2000;     ///< 2 s at 1 kHz (the extractor settles for 1 s)
  std::uint64_t seed = 4;           ///< the life's core::Rng
  std::uint64_t filter_seed = 103;  ///< the chain's particle filter
};

// The chain's feature: F_fo1 on the channels above, 1 s of settling, the oil's default laws.
inline features::FilterResistanceConfig synthetic_clog_feature_config() noexcept {
  features::FilterResistanceConfig f;
  f.dp_channel = kClogDpChannel;
  f.temp_channel = kClogTempChannel;
  f.flow_channel = kClogFlowChannel;
  f.settle_s = 1.0;
  return f;
}

// The engine's configuration for this life (see the header comment).
inline engine::EngineConfig synthetic_clog_engine_config(const SyntheticClogConfig& s) noexcept {
  engine::EngineConfig e = engine::default_engine_config();
  const double inf = std::numeric_limits<double>::infinity();
  e.checks.channel_count = 0;
  e.temperature_channel = engine::kNoChannel;
  for (const std::uint8_t ch : {kClogDpChannel, kClogTempChannel, kClogFlowChannel}) {
    engine::ScreenedChannel& sc = e.checks.channels[e.checks.channel_count++];
    sc.channel = ch;
    sc.role = engine::ChannelRole::kRequired;
    sc.limits = engine::ChannelLimits{ch == kClogTempChannel ? 200.0 : -1e7,
                                      ch == kClogTempChannel ? 450.0 : 1e7, inf, 0.0, 0};
  }
  engine::ChainConfig& c = e.chains[0];
  c.window_phase = core::Phase::kFlight;
  c.feature_kind = features::FeatureKind::kFilterResistance;
  c.filter_resistance = synthetic_clog_feature_config();
  c.detector.direction = detect::Direction::kRising;
  c.detector.baseline_count = static_cast<std::size_t>(s.baseline_windows);
  c.detector.window = 5;
  c.failure.units = engine::ThresholdUnits::kFeature;
  c.failure.mean = c.failure.lower = c.failure.upper =
      s.clean_resistance * (1.0 + prognosis::clog_indicator(s.failure_clog, s.kappa, s.exponent));
  c.growth_form = prognosis::GrowthForm::kClogging;
  c.clog_kappa = s.kappa;
  c.clog_exponent = s.exponent;
  c.measurement_sd_relative = 0.02;
  c.filter.seed = s.filter_seed;
  c.filter.particle_count = 500;
  c.prediction_dt_h = 2.0;
  c.horizon_steps = 400;
  e.prediction_budget = 20000;
  return e;
}

// One window of the life (inputs of its vector line).
struct SyntheticClogWindow {
  std::uint16_t id = 0;       ///< window id (1, 2, ...)
  double usage_h = 0.0;       ///< usage of the window's frames (h)
  double clog = 0.0;          ///< true clogging ratio c (-)
  double resistance = 0.0;    ///< the window's resistance at 40 C, scatter included (Pa s/m^3)
  double flow_m3_s = 0.0;     ///< the window's flow (m^3/s)
  double temp_k = 0.0;        ///< the window's tank temperature (K)
  double dp_pa = 0.0;         ///< the window's dP before the frames' noise: R Q nu(T) / nu_40 (Pa)
};

// The life's windows and their frames, in order. Allocation-free.
class SyntheticClogLife {
 public:
  explicit SyntheticClogLife(const SyntheticClogConfig& s) noexcept
      : s_(s), feature_(synthetic_clog_feature_config()), windows_(s.seed, 1), frames_(s.seed, 2) {}

  // The next window; false after the last one (c would reach failure_clog).
  bool next(SyntheticClogWindow& w) noexcept {
    const int k = ++index_;
    const double t_baseline = s_.baseline_windows * s_.baseline_step_h;
    const double t =
        k <= s_.baseline_windows ? k * s_.baseline_step_h : t_baseline + (k - s_.baseline_windows) * s_.flight_h;
    const double clog = t > t_baseline ? (t - t_baseline) / s_.life_h : 0.0;
    if (!(clog < s_.failure_clog) || k > 0xFFFF) return false;
    w.id = static_cast<std::uint16_t>(k);
    w.usage_h = t;
    w.clog = clog;
    w.resistance = s_.clean_resistance * (1.0 + prognosis::clog_indicator(clog, s_.kappa, s_.exponent)) *
                   (1.0 + s_.window_scatter * windows_.normal());
    w.flow_m3_s = (25.0 + 5.0 * windows_.uniform()) / 6.0e4;
    w.temp_k = s_.min_temp_k + (s_.max_temp_k - s_.min_temp_k) * windows_.uniform();
    w.dp_pa = w.resistance * w.flow_m3_s / features::filter_viscosity_ratio(feature_, w.temp_k);
    return true;
  }

  // The next frame of window w, 1 ms after the previous frame of the life.
  core::SensorFrame frame(const SyntheticClogWindow& w) noexcept {
    core::SensorFrame f = core::pack(core::EhsaSample{});
    f.channel_count = kClogFlowChannel + 1;
    f.valid |= core::channel_bit(kClogDpChannel) | core::channel_bit(kClogTempChannel) |
               core::channel_bit(kClogFlowChannel);
    f.time_us = (time_us_ += 1000);
    f.usage_h = w.usage_h;
    f.phase = core::Phase::kFlight;
    f.window_id = w.id;
    f.value[kClogFlowChannel] = w.flow_m3_s;
    f.value[kClogDpChannel] = w.dp_pa * (1.0 + s_.frame_noise * frames_.normal());
    f.value[kClogTempChannel] = w.temp_k;
    return f;
  }

  const SyntheticClogConfig& config() const noexcept { return s_; }

 private:
  SyntheticClogConfig s_;
  features::FilterResistanceConfig feature_;  ///< the chain's (its viscosity laws)
  core::Rng windows_;  ///< per window: scatter, flow, temperature
  core::Rng frames_;   ///< per frame: dP noise
  std::uint64_t time_us_ = 0;
  int index_ = 0;
};

// The engine calls of the run, for callers that time them.
enum class SyntheticClogCall : std::uint8_t { kStep = 0, kEndWindow = 1, kContinuePrediction = 2 };

// What one window's calls did (fields of its vector line besides the report).
struct SyntheticClogStep {
  core::Status end_status = core::Status::kOk;  ///< end_window()'s
  bool feature_new = false;          ///< end_window() delivered a feature
  std::uint32_t frames_refused = 0;  ///< step() calls that returned other than kOk
  std::uint32_t continue_calls = 0;  ///< continue_prediction() calls to finish the prediction
  std::uint64_t prediction_steps = 0;  ///< particle-steps the window's calls ran
};

// Totals of a run, for the callers' checks that the vectors cover the whole chain.
struct SyntheticClogRun {
  bool initialized = false;
  std::uint32_t windows = 0;
  std::uint32_t features = 0;        ///< windows that delivered a feature
  std::uint32_t frames_refused = 0;
  int first_alarm_window = -1;       ///< window index (0-based) of the first alarm, -1: none
  std::uint64_t filter_updates = 0;  ///< the chain's filter updates at the end
  std::uint32_t predictions = 0;     ///< windows whose own RUL prediction completed
};

// Runs the life through the engine: every window's frames through step(), end_window(), then the
// pending prediction to completion through continue_prediction() (at most 10000 calls). Each
// engine call goes through call(SyntheticClogCall, fn) (which must return fn()); after each
// window, on_window(index, window, step, engine, report) (the vector line).
template <class Engine, class Call, class OnWindow>
SyntheticClogRun run_synthetic_clog(Engine& e, const SyntheticClogConfig& s, engine::HealthReport& r,
                                    Call&& call, OnWindow&& on_window) {
  SyntheticClogRun run;
  if (e.init(synthetic_clog_engine_config(s)) != core::Status::kOk) return run;
  run.initialized = true;
  SyntheticClogLife life(s);
  SyntheticClogWindow w;
  while (life.next(w)) {
    SyntheticClogStep st;
    for (int i = 0; i < s.frames_per_window; ++i) {
      const core::SensorFrame f = life.frame(w);
      if (call(SyntheticClogCall::kStep, [&] { return e.step(f, r); }) != core::Status::kOk) ++st.frames_refused;
      st.prediction_steps += r.prediction_steps;
    }
    st.end_status = call(SyntheticClogCall::kEndWindow, [&] { return e.end_window(r); });
    st.feature_new = r.chains[0].feature_new;
    st.prediction_steps += r.prediction_steps;
    while (st.continue_calls < 10000 && (r.status & engine::kHealthPredictionPending)) {
      (void)call(SyntheticClogCall::kContinuePrediction, [&] { return e.continue_prediction(r); });
      ++st.continue_calls;
      st.prediction_steps += r.prediction_steps;
    }
    const engine::ChainReport& cr = r.chains[0];
    if (run.first_alarm_window < 0 && cr.alarm) run.first_alarm_window = static_cast<int>(run.windows);
    if (st.feature_new) ++run.features;
    if (cr.rul_valid && cr.rul_reference_usage_h == w.usage_h) ++run.predictions;
    run.frames_refused += st.frames_refused;
    on_window(run.windows, w, st, static_cast<const Engine&>(e), static_cast<const engine::HealthReport&>(r));
    ++run.windows;
  }
  run.filter_updates = e.filter().update_count();
  return run;
}

// The fields of a window's vector line, in order: the window's inputs, its calls, the report
// (feature, detector, the fault estimate and the RUL) and the filter's posterior of c and its
// rate. Integers through out.field_u(name, std::uint64_t), reals through out.field_r(name,
// double) (the callers print reals as the hex of their IEEE-754 bits).
template <class Engine, class Sink>
void synthetic_clog_fields(const SyntheticClogWindow& w, const SyntheticClogStep& st, const Engine& e,
                           const engine::HealthReport& r, Sink& out) {
  using M = prognosis::ClogGrowthModel;
  const engine::ChainReport& c = r.chains[0];
  out.field_r("usage_h", w.usage_h);
  out.field_r("true_clog", w.clog);
  out.field_r("resistance", w.resistance);
  out.field_r("flow", w.flow_m3_s);
  out.field_r("temp_k", w.temp_k);
  out.field_u("end_status", static_cast<std::uint64_t>(st.end_status));
  out.field_u("frames_refused", st.frames_refused);
  out.field_u("continue_calls", st.continue_calls);
  out.field_u("prediction_steps", st.prediction_steps);
  out.field_u("time_us", r.time_us);
  out.field_u("status", r.status);
  out.field_u("feature_new", st.feature_new ? 1 : 0);
  out.field_r("feature", c.feature);
  out.field_r("indicator", c.indicator);
  out.field_u("feature_count", c.feature_count);
  out.field_u("detector_state", static_cast<std::uint64_t>(c.detector_state));
  out.field_r("confidence", c.confidence);
  out.field_u("alarm", c.alarm ? 1 : 0);
  out.field_r("alarm_usage_h", c.alarm_usage_h);
  out.field_u("prognosis_active", c.prognosis_active ? 1 : 0);
  out.field_u("filter_updates", e.filter().update_count());
  out.field_r("clog_mean", e.filter().mean(M::kC));
  out.field_r("clog_sd", std::sqrt(e.filter().variance(M::kC)));
  out.field_r("rate_mean", e.filter().mean(M::kRate));
  out.field_r("rate_sd", std::sqrt(e.filter().variance(M::kRate)));
  out.field_r("ess", e.filter().ess());
  out.field_r("fault_mean", c.fault_mean);
  out.field_r("fault_lower", c.fault_lower);
  out.field_r("fault_upper", c.fault_upper);
  out.field_r("growth_rate_mean", c.growth_rate_mean);
  out.field_u("rul_valid", c.rul_valid ? 1 : 0);
  out.field_r("rul_mean_h", c.rul_mean_h);
  out.field_r("rul_median_h", c.rul_median_h);
  out.field_r("rul_lower_h", c.rul_lower_h);
  out.field_r("rul_upper_h", c.rul_upper_h);
  out.field_r("rul_beyond_horizon", c.rul_beyond_horizon);
  out.field_r("rul_reference_usage_h", c.rul_reference_usage_h);
}

}  // namespace ehsa::eval
