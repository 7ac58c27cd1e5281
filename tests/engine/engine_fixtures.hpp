#pragma once
// Shared set-up for the engine tests: a configuration for the synthetic pressure-gain history
// of ehsa/eval/synthetic_history.hpp, and helpers to drive the engine.
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/eval/synthetic_history.hpp"

namespace ehsa::test {

// A frame of the reference EHSA's nine channels, all valid, at the EhsaSample defaults (oil at
// 40 C, supply 20.7 MPa, everything else 0).
inline core::SensorFrame ehsa_frame() { return core::pack(core::EhsaSample{}); }

// The limits of a channel the test knows is screened (aborts otherwise: a broken test set-up).
inline engine::ChannelLimits& limits(engine::FrameChecks& k, std::uint8_t channel) {
  engine::ScreenedChannel* c = engine::find_channel(k, channel);
  if (c == nullptr) std::abort();
  return c->limits;
}
inline const engine::ChannelLimits& limits(const engine::FrameChecks& k, std::uint8_t channel) {
  const engine::ScreenedChannel* c = engine::find_channel(k, channel);
  if (c == nullptr) std::abort();
  return c->limits;
}

// Seed 001's filter chain (features::FeatureKind::kFilterResistance, F_fo1) on flight windows of
// the helicopter's channels: filter dP, tank temperature, flow. The failure at twice the clean
// resistance; prediction step 5 h, 200 steps.
constexpr std::uint8_t kFilterDpChannel = 20, kTankTempChannel = 21, kFilterFlowChannel = 22;
constexpr double kCleanFilterResistance = 1.2e9;  ///< clean filter at 40 C (Pa s/m^3)

inline engine::EngineConfig filter_engine_config() {
  engine::EngineConfig e = engine::default_engine_config();
  const double inf = std::numeric_limits<double>::infinity();
  // The helicopter's channels only (the EHSA's would be flagged stuck at their constant
  // defaults); no engine-level temperature channel: the feature refers itself to 40 C.
  e.checks.channel_count = 0;
  e.temperature_channel = engine::kNoChannel;
  for (std::uint8_t ch : {kFilterDpChannel, kTankTempChannel, kFilterFlowChannel}) {
    engine::ScreenedChannel& s = e.checks.channels[e.checks.channel_count++];
    s.channel = ch;
    s.role = engine::ChannelRole::kRequired;
    s.limits = engine::ChannelLimits{ch == kTankTempChannel ? 200.0 : -1e7,
                                     ch == kTankTempChannel ? 450.0 : 1e7, inf, 0.0, 0};
  }
  engine::ChainConfig& c = e.chains[0];
  c.window_phase = core::Phase::kFlight;
  c.feature_kind = features::FeatureKind::kFilterResistance;
  c.filter_resistance.dp_channel = kFilterDpChannel;
  c.filter_resistance.temp_channel = kTankTempChannel;
  c.filter_resistance.flow_channel = kFilterFlowChannel;
  c.filter_resistance.settle_s = 1.0;
  c.detector.direction = detect::Direction::kRising;
  c.detector.baseline_count = 30;
  c.detector.window = 5;
  c.failure.units = engine::ThresholdUnits::kFeature;
  c.failure.mean = c.failure.lower = c.failure.upper = 2.0 * kCleanFilterResistance;
  c.prediction_dt_h = 5.0;
  c.horizon_steps = 200;
  e.prediction_budget = 20000;
  return e;
}

// A flight frame of filter_engine_config()'s channels: flow q (m^3/s) through resistance res
// (Pa s/m^3), oil at 40 C.
inline core::SensorFrame filter_frame(std::uint64_t time_us, double usage_h, std::uint16_t window,
                                      double res, double q) {
  core::SensorFrame f = ehsa_frame();
  f.channel_count = kFilterFlowChannel + 1;
  f.valid |= core::channel_bit(kFilterDpChannel) | core::channel_bit(kTankTempChannel) |
             core::channel_bit(kFilterFlowChannel);
  f.time_us = time_us;
  f.usage_h = usage_h;
  f.phase = core::Phase::kFlight;
  f.window_id = window;
  f.value[kFilterFlowChannel] = q;
  f.value[kFilterDpChannel] = res * q;
  f.value[kTankTempChannel] = 313.15;
  return f;
}

inline engine::EngineConfig synthetic_engine_config(std::uint64_t seed = 7) {
  return eval::synthetic_engine_config(seed);
}

// Runs a pending prediction to completion (bounded: the budget guarantees progress).
template <typename Engine>
void finish_prediction(Engine& e, engine::HealthReport& r) {
  for (int i = 0; i < 10000 && (r.status & engine::kHealthPredictionPending); ++i) {
    (void)e.continue_prediction(r);
  }
}

// Field-by-field bit comparison of two reports (memcmp of the struct would read padding).
inline bool bit_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
// The results of a chain (detector, filter, RUL), without the per-call fields (status bits,
// window, feature_new) that depend on which call delivered them.
inline bool chain_results_bit_identical(const engine::ChainReport& a,
                                        const engine::ChainReport& b) {
  return bit_equal(a.indicator, b.indicator) && a.detector_state == b.detector_state &&
         bit_equal(a.confidence, b.confidence) && a.alarm == b.alarm &&
         bit_equal(a.alarm_usage_h, b.alarm_usage_h) &&
         a.prognosis_active == b.prognosis_active && bit_equal(a.fault_mean, b.fault_mean) &&
         bit_equal(a.fault_lower, b.fault_lower) && bit_equal(a.fault_upper, b.fault_upper) &&
         bit_equal(a.growth_rate_mean, b.growth_rate_mean) && a.rul_valid == b.rul_valid &&
         bit_equal(a.rul_mean_h, b.rul_mean_h) && bit_equal(a.rul_median_h, b.rul_median_h) &&
         bit_equal(a.rul_lower_h, b.rul_lower_h) && bit_equal(a.rul_upper_h, b.rul_upper_h) &&
         bit_equal(a.rul_beyond_horizon, b.rul_beyond_horizon) &&
         bit_equal(a.rul_reference_usage_h, b.rul_reference_usage_h);
}
inline bool chain_reports_bit_identical(const engine::ChainReport& a,
                                       const engine::ChainReport& b) {
  return a.status == b.status && a.window_id == b.window_id && a.feature_new == b.feature_new &&
         bit_equal(a.feature, b.feature) && a.feature_count == b.feature_count &&
         chain_results_bit_identical(a, b);
}
inline bool reports_bit_identical(const engine::HealthReport& a, const engine::HealthReport& b) {
  if (!(a.time_us == b.time_us && bit_equal(a.usage_h, b.usage_h) && a.status == b.status &&
        a.frames_rejected == b.frames_rejected && a.rejected_invalid == b.rejected_invalid &&
        a.rejected_non_finite == b.rejected_non_finite && a.rejected_time == b.rejected_time &&
        a.rejected_usage == b.rejected_usage && a.rejected_range == b.rejected_range &&
        a.rejected_jump == b.rejected_jump && a.rejected_stuck == b.rejected_stuck &&
        a.channels == b.channels && a.bit_taint == b.bit_taint &&
        a.bits_tainted == b.bits_tainted && a.prediction_steps == b.prediction_steps &&
        a.chain_count == b.chain_count))
    return false;
  for (std::uint32_t k = 0; k < a.chain_count && k < engine::kMaxChains; ++k)
    if (!chain_reports_bit_identical(a.chains[k], b.chains[k])) return false;
  return true;
}

}  // namespace ehsa::test
