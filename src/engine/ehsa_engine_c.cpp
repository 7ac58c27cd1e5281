// extern "C" adapter over the engine with kMaxChains chains (MultiChainEngine). The engine is
// constructed by placement new in storage the caller owns: no heap (placement new allocates
// nothing).
#include "ehsa/engine/ehsa_engine.h"

#include <cstdint>
#include <new>  // placement new only: the engine is built in caller-owned storage, no heap

#include "ehsa/engine/phm_engine.hpp"

using ehsa::core::Status;
using ehsa::engine::MultiChainEngine;

struct ehsa_engine {
  MultiChainEngine engine;
};

// The C codes are the Status values: keep them in step.
static_assert(EHSA_OK == static_cast<int>(Status::kOk), "C status codes");
static_assert(EHSA_INVALID_ARGUMENT == static_cast<int>(Status::kInvalidArgument), "");
static_assert(EHSA_NOT_FINITE == static_cast<int>(Status::kNotFinite), "");
static_assert(EHSA_OUT_OF_RANGE == static_cast<int>(Status::kOutOfRange), "");
static_assert(EHSA_CAPACITY_EXCEEDED == static_cast<int>(Status::kCapacityExceeded), "");
static_assert(EHSA_NOT_INITIALIZED == static_cast<int>(Status::kNotInitialized), "");
static_assert(EHSA_NOT_READY == static_cast<int>(Status::kNotReady), "");
static_assert(EHSA_DEGENERATE == static_cast<int>(Status::kDegenerate), "");
static_assert(EHSA_BUDGET_EXHAUSTED == static_cast<int>(Status::kBudgetExhausted), "");
static_assert(EHSA_EMPTY == static_cast<int>(Status::kEmpty), "");
static_assert(EHSA_PHASE_BIT == static_cast<int>(ehsa::core::Phase::kBit), "");
static_assert(EHSA_DIRECTION_FALLING == static_cast<int>(ehsa::detect::Direction::kFalling), "");
namespace eng = ehsa::engine;
// The C bits are plain int enumerators, the C++ ones uint32 enums: compare the values.
constexpr bool same_bit(unsigned c_bit, std::uint32_t cpp_bit) { return c_bit == cpp_bit; }
static_assert(same_bit(EHSA_HEALTH_FRAME_NON_FINITE, eng::kHealthFrameNonFinite), "C bits");
static_assert(same_bit(EHSA_HEALTH_FRAME_INVALID, eng::kHealthFrameInvalid), "");
static_assert(same_bit(EHSA_HEALTH_FRAME_TIME_BACKWARDS, eng::kHealthFrameTimeBackwards), "");
static_assert(same_bit(EHSA_HEALTH_FRAME_TIME_GAP, eng::kHealthFrameTimeGap), "");
static_assert(same_bit(EHSA_HEALTH_FEATURE_REJECTED, eng::kHealthFeatureRejected), "");
static_assert(same_bit(EHSA_HEALTH_FEATURE_TIME_INVALID, eng::kHealthFeatureTimeInvalid), "");
static_assert(same_bit(EHSA_HEALTH_FILTER_DEGENERATE, eng::kHealthFilterDegenerate), "");
static_assert(same_bit(EHSA_HEALTH_PREDICTION_PENDING, eng::kHealthPredictionPending), "");
static_assert(same_bit(EHSA_HEALTH_BIT_INCOMPLETE, eng::kHealthBitIncomplete), "");
static_assert(same_bit(EHSA_HEALTH_FILTER_REJECTED, eng::kHealthFilterRejected), "");
static_assert(same_bit(EHSA_HEALTH_FRAME_OUT_OF_RANGE, eng::kHealthFrameOutOfRange), "");
static_assert(same_bit(EHSA_HEALTH_FRAME_JUMP, eng::kHealthFrameJump), "");
static_assert(same_bit(EHSA_HEALTH_FRAME_STUCK, eng::kHealthFrameStuck), "");
static_assert(same_bit(EHSA_HEALTH_FRAME_USAGE_INVALID, eng::kHealthFrameUsageInvalid), "");
static_assert(same_bit(EHSA_HEALTH_FRAME_REANCHORED, eng::kHealthFrameReanchored), "");
static_assert(same_bit(EHSA_HEALTH_OIL_TEMP_REJECTED, eng::kHealthOilTempRejected), "");
static_assert(same_bit(EHSA_HEALTH_BIT_TAINTED, eng::kHealthBitTainted), "");
static_assert(same_bit(EHSA_HEALTH_SENSOR_FAULT, eng::kHealthSensorFault), "");
static_assert(same_bit(EHSA_TAINT_REANCHORED, eng::kTaintReanchored), "C taint bits");
static_assert(same_bit(EHSA_TAINT_STUCK, eng::kTaintStuck), "");
static_assert(same_bit(EHSA_TAINT_TIME_GAP, eng::kTaintTimeGap), "");
static_assert(same_bit(EHSA_TAINT_BAD_SHARE, eng::kTaintBadShare), "");
static_assert(same_bit(EHSA_TAINT_NO_TEMPERATURE, eng::kTaintNoTemperature), "");
static_assert(same_bit(EHSA_TAINT_NO_SUPPLY, eng::kTaintNoSupply), "");
static_assert(EHSA_MAX_CHANNELS == ehsa::core::kMaxChannels, "capacities");
static_assert(EHSA_MAX_CHAINS == eng::kMaxChains, "");
static_assert(EHSA_MAX_SCREENED_CHANNELS == eng::kMaxScreenedChannels, "");
static_assert(same_bit(EHSA_FRAME_WINDOW_END, ehsa::core::kFrameWindowEnd), "");
static_assert(EHSA_NO_CHANNEL == eng::kNoChannel, "");
static_assert(same_bit(EHSA_CH_OIL_TEMP, ehsa::core::kChOilTemp) &&
                  same_bit(EHSA_CH_SUPPLY, ehsa::core::kChSupply) &&
                  same_bit(EHSA_EHSA_CHANNEL_COUNT, ehsa::core::kEhsaChannelCount),
              "EHSA channel ids");
static_assert(EHSA_FEATURE_CHANNEL_MEAN ==
                  static_cast<int>(ehsa::features::FeatureKind::kChannelMean), "");
static_assert(EHSA_ROLE_AUXILIARY == static_cast<int>(eng::ChannelRole::kAuxiliary), "");

namespace {

int code(Status s) noexcept { return static_cast<int>(s); }

eng::ChannelLimits to_cpp(const ehsa_channel_limits& c) noexcept {
  return eng::ChannelLimits{c.min, c.max, c.max_step, c.max_rate_per_s, c.stuck_frames};
}
ehsa_channel_limits to_c(const eng::ChannelLimits& c) noexcept {
  return ehsa_channel_limits{c.min, c.max, c.max_step, c.max_rate_per_s, c.stuck_frames};
}

bool to_cpp(const ehsa_chain_config& c, eng::ChainConfig& o) noexcept {
  if (c.direction < EHSA_DIRECTION_RISING || c.direction > EHSA_DIRECTION_TWO_SIDED) return false;
  if (c.feature_kind != EHSA_FEATURE_PRESSURE_GAIN && c.feature_kind != EHSA_FEATURE_CHANNEL_MEAN)
    return false;
  if (c.window_phase != EHSA_PHASE_BIT && c.window_phase != EHSA_PHASE_FLIGHT) return false;
  o.feature_kind = static_cast<ehsa::features::FeatureKind>(c.feature_kind);
  o.window_phase = static_cast<ehsa::core::Phase>(c.window_phase);
  o.pressure_gain.pos_channel = c.pos_channel;
  o.pressure_gain.spool_channel = c.spool_channel;
  o.pressure_gain.dp_channel = c.dp_channel;
  o.pressure_gain.cutoff_hz = c.conditioning_cutoff_hz;
  o.pressure_gain.speed_bandwidth_hz = c.speed_bandwidth_hz;
  o.pressure_gain.settle_s = c.settle_s;
  o.channel_mean.channel = c.mean_channel;
  o.channel_mean.settle_s = c.settle_s;
  o.channel_mean.min_samples = c.mean_min_samples;
  o.temperature_exponent = c.temperature_exponent;
  o.detector.baseline_count = c.baseline_count;
  o.detector.threshold_quantile = c.threshold_quantile;
  o.detector.window = c.window;
  o.detector.confidence_level = c.confidence_level;
  o.detector.direction = static_cast<ehsa::detect::Direction>(c.direction);
  o.failure.units = c.failure_in_feature_units ? eng::ThresholdUnits::kFeature
                                               : eng::ThresholdUnits::kIndicator;
  o.failure.mean = c.failure_mean;
  o.failure.sd = c.failure_sd;
  o.failure.lower = c.failure_lower;
  o.failure.upper = c.failure_upper;
  o.growth_rate_prior_mean = c.growth_rate_prior_mean;
  o.growth_rate_prior_sd = c.growth_rate_prior_sd;
  o.indicator_noise_sd_per_sqrt_h = c.indicator_noise_sd_per_sqrt_h;
  o.growth_noise_sd_per_sqrt_h = c.growth_noise_sd_per_sqrt_h;
  o.filter.particle_count = c.particle_count;
  o.filter.seed = c.seed;
  o.prediction_dt_h = c.prediction_dt_h;
  o.horizon_steps = c.horizon_steps;
  return true;
}

ehsa_chain_config to_c(const eng::ChainConfig& d) noexcept {
  ehsa_chain_config c{};
  c.feature_kind = static_cast<int>(d.feature_kind);
  c.window_phase = static_cast<std::uint8_t>(d.window_phase);
  c.pos_channel = d.pressure_gain.pos_channel;
  c.spool_channel = d.pressure_gain.spool_channel;
  c.dp_channel = d.pressure_gain.dp_channel;
  c.conditioning_cutoff_hz = d.pressure_gain.cutoff_hz;
  c.speed_bandwidth_hz = d.pressure_gain.speed_bandwidth_hz;
  c.settle_s = d.pressure_gain.settle_s;
  c.mean_channel = d.channel_mean.channel;
  c.mean_min_samples = d.channel_mean.min_samples;
  c.temperature_exponent = d.temperature_exponent;
  c.baseline_count = static_cast<std::uint32_t>(d.detector.baseline_count);
  c.threshold_quantile = d.detector.threshold_quantile;
  c.window = static_cast<std::uint32_t>(d.detector.window);
  c.confidence_level = d.detector.confidence_level;
  c.direction = static_cast<int>(d.detector.direction);
  c.failure_in_feature_units = d.failure.units == eng::ThresholdUnits::kFeature;
  c.failure_mean = d.failure.mean;
  c.failure_sd = d.failure.sd;
  c.failure_lower = d.failure.lower;
  c.failure_upper = d.failure.upper;
  c.growth_rate_prior_mean = d.growth_rate_prior_mean;
  c.growth_rate_prior_sd = d.growth_rate_prior_sd;
  c.indicator_noise_sd_per_sqrt_h = d.indicator_noise_sd_per_sqrt_h;
  c.growth_noise_sd_per_sqrt_h = d.growth_noise_sd_per_sqrt_h;
  c.particle_count = static_cast<std::uint32_t>(d.filter.particle_count);
  c.seed = d.filter.seed;
  c.prediction_dt_h = d.prediction_dt_h;
  c.horizon_steps = d.horizon_steps;
  return c;
}

bool to_cpp(const ehsa_engine_config& c, eng::EngineConfig& out) noexcept {
  if (c.chain_count > EHSA_MAX_CHAINS || c.screened_count > EHSA_MAX_SCREENED_CHANNELS)
    return false;
  out = eng::default_engine_config();
  out.sample_hz = c.sample_hz;
  out.max_time_gap_factor = c.max_time_gap_factor;
  out.prediction_budget = c.prediction_budget;
  out.call_cycle_budget = c.call_cycle_budget;
  out.call_cost.fixed_cycles = c.cost_fixed_cycles;
  out.call_cost.update_cycles_per_particle = c.cost_update_cycles_per_particle;
  out.call_cost.prediction_cycles_per_step = c.cost_prediction_cycles_per_step;
  out.checks.channel_count = c.screened_count;
  for (std::uint32_t i = 0; i < c.screened_count; ++i) {
    if (c.screened[i].role != EHSA_ROLE_REQUIRED && c.screened[i].role != EHSA_ROLE_AUXILIARY)
      return false;
    out.checks.channels[i].channel = c.screened[i].channel;
    out.checks.channels[i].role = static_cast<eng::ChannelRole>(c.screened[i].role);
    out.checks.channels[i].limits = to_cpp(c.screened[i].limits);
  }
  out.checks.usage_min_h = c.usage_min_h;
  out.checks.reanchor_after = c.reanchor_after;
  out.checks.bit_max_gap_s = c.bit_max_gap_s;
  out.checks.bit_max_bad_share = c.bit_max_bad_share;
  out.temperature_channel = c.temperature_channel;
  out.chain_count = c.chain_count;
  const eng::ChainConfig defaults = out.chains[0];
  for (std::uint32_t k = 0; k < c.chain_count; ++k) {
    out.chains[k] = defaults;
    if (!to_cpp(c.chains[k], out.chains[k])) return false;
  }
  return true;
}

void to_c(const eng::ChainReport& r, ehsa_chain_report& o) noexcept {
  o.status = r.status;
  o.window_id = r.window_id;
  o.feature_new = r.feature_new ? 1 : 0;
  o.feature = r.feature;
  o.indicator = r.indicator;
  o.feature_count = r.feature_count;
  o.detector_state = static_cast<int>(r.detector_state);
  o.confidence = r.confidence;
  o.alarm = r.alarm ? 1 : 0;
  o.alarm_usage_h = r.alarm_usage_h;
  o.prognosis_active = r.prognosis_active ? 1 : 0;
  o.fault_mean = r.fault_mean;
  o.fault_lower = r.fault_lower;
  o.fault_upper = r.fault_upper;
  o.growth_rate_mean = r.growth_rate_mean;
  o.rul_valid = r.rul_valid ? 1 : 0;
  o.rul_mean_h = r.rul_mean_h;
  o.rul_median_h = r.rul_median_h;
  o.rul_lower_h = r.rul_lower_h;
  o.rul_upper_h = r.rul_upper_h;
  o.rul_beyond_horizon = r.rul_beyond_horizon;
  o.rul_reference_usage_h = r.rul_reference_usage_h;
  o.sensor_faults = r.sensor_faults;
  o.dp_zero_shift_pa = r.dp_zero_shift_pa;
}

void to_c(const eng::HealthReport& r, ehsa_health_report& o) noexcept {
  o.time_us = r.time_us;
  o.usage_h = r.usage_h;
  o.status = r.status;
  o.frames_rejected = r.frames_rejected;
  o.rejected_invalid = r.rejected_invalid;
  o.rejected_non_finite = r.rejected_non_finite;
  o.rejected_time = r.rejected_time;
  o.rejected_usage = r.rejected_usage;
  o.rejected_range = r.rejected_range;
  o.rejected_jump = r.rejected_jump;
  o.rejected_stuck = r.rejected_stuck;
  o.channels = r.channels;
  o.bit_taint = r.bit_taint;
  o.bits_tainted = r.bits_tainted;
  o.prediction_steps = r.prediction_steps;
  o.chain_count = r.chain_count;
  for (std::uint32_t k = 0; k < r.chain_count && k < EHSA_MAX_CHAINS; ++k)
    to_c(r.chains[k], o.chains[k]);
}

// Bad fields of a C frame (a phase or channel count out of its domain) become a frame whose
// validity bits are all clear: the engine drops and counts it as invalid.
void to_cpp(const ehsa_sensor_frame& f, ehsa::core::SensorFrame& o) noexcept {
  o.time_us = f.time_us;
  o.usage_h = f.usage_h;
  o.flags = f.flags;
  o.window_id = f.window_id;
  const bool ok = f.phase <= EHSA_PHASE_FLIGHT && f.channel_count <= EHSA_MAX_CHANNELS;
  o.phase = f.phase <= EHSA_PHASE_FLIGHT ? static_cast<ehsa::core::Phase>(f.phase)
                                         : ehsa::core::Phase::kIdle;
  o.channel_count = ok ? f.channel_count : 0;
  o.valid = ok ? f.valid : 0;
  for (std::size_t c = 0; c < o.channel_count; ++c) o.value[c] = f.value[c];
}

}  // namespace

extern "C" {

size_t ehsa_engine_storage_size(void) { return sizeof(ehsa_engine); }
size_t ehsa_engine_storage_align(void) { return alignof(ehsa_engine); }

int ehsa_engine_default_config(ehsa_engine_config* config) {
  if (config == nullptr) return EHSA_INVALID_ARGUMENT;
  const eng::EngineConfig d = eng::default_engine_config();
  ehsa_engine_config c{};
  c.sample_hz = d.sample_hz;
  c.max_time_gap_factor = d.max_time_gap_factor;
  c.prediction_budget = d.prediction_budget;
  c.call_cycle_budget = d.call_cycle_budget;
  c.cost_fixed_cycles = d.call_cost.fixed_cycles;
  c.cost_update_cycles_per_particle = d.call_cost.update_cycles_per_particle;
  c.cost_prediction_cycles_per_step = d.call_cost.prediction_cycles_per_step;
  c.screened_count = d.checks.channel_count;
  for (std::uint32_t i = 0; i < d.checks.channel_count; ++i) {
    c.screened[i].channel = d.checks.channels[i].channel;
    c.screened[i].role = static_cast<std::uint8_t>(d.checks.channels[i].role);
    c.screened[i].limits = to_c(d.checks.channels[i].limits);
  }
  c.usage_min_h = d.checks.usage_min_h;
  c.reanchor_after = d.checks.reanchor_after;
  c.bit_max_gap_s = d.checks.bit_max_gap_s;
  c.bit_max_bad_share = d.checks.bit_max_bad_share;
  c.temperature_channel = d.temperature_channel;
  c.chain_count = d.chain_count;
  for (std::uint32_t k = 0; k < EHSA_MAX_CHAINS; ++k) c.chains[k] = to_c(d.chains[0]);
  *config = c;
  return EHSA_OK;
}

int ehsa_engine_create(void* storage, size_t storage_size, const ehsa_engine_config* config,
                       ehsa_engine** out) {
  if (storage == nullptr || config == nullptr || out == nullptr) return EHSA_INVALID_ARGUMENT;
  if (storage_size < sizeof(ehsa_engine)) return EHSA_CAPACITY_EXCEEDED;
  if (reinterpret_cast<std::uintptr_t>(storage) % alignof(ehsa_engine) != 0)
    return EHSA_INVALID_ARGUMENT;
  ehsa::engine::EngineConfig cpp;
  if (!to_cpp(*config, cpp)) return EHSA_INVALID_ARGUMENT;
  auto* e = ::new (storage) ehsa_engine{};  // placement: constructs in the caller's storage
  const Status s = e->engine.init(cpp);
  if (s != Status::kOk) {
    e->~ehsa_engine();
    return code(s);
  }
  *out = e;
  return EHSA_OK;
}

int ehsa_engine_step(ehsa_engine* engine, const ehsa_sensor_frame* frame,
                     ehsa_health_report* report) {
  if (engine == nullptr || frame == nullptr || report == nullptr) return EHSA_INVALID_ARGUMENT;
  ehsa::core::SensorFrame f;
  to_cpp(*frame, f);
  ehsa::engine::HealthReport r;
  const Status s = engine->engine.step(f, r);
  to_c(r, *report);
  return code(s);
}

int ehsa_engine_end_window(ehsa_engine* engine, ehsa_health_report* report) {
  if (engine == nullptr || report == nullptr) return EHSA_INVALID_ARGUMENT;
  ehsa::engine::HealthReport r;
  const Status s = engine->engine.end_window(r);
  to_c(r, *report);
  return code(s);
}

int ehsa_engine_step_feature(ehsa_engine* engine, uint32_t chain, double usage_h, double feature,
                             ehsa_health_report* report) {
  if (engine == nullptr || report == nullptr) return EHSA_INVALID_ARGUMENT;
  ehsa::engine::HealthReport r;
  const Status s = engine->engine.feed_feature(chain, usage_h, feature, r);
  to_c(r, *report);
  return code(s);
}

int ehsa_engine_continue_prediction(ehsa_engine* engine, ehsa_health_report* report) {
  if (engine == nullptr || report == nullptr) return EHSA_INVALID_ARGUMENT;
  ehsa::engine::HealthReport r;
  const Status s = engine->engine.continue_prediction(r);
  to_c(r, *report);
  return code(s);
}

void ehsa_engine_destroy(ehsa_engine* engine) {
  if (engine != nullptr) engine->~ehsa_engine();
}

const char* ehsa_status_string(int status) {
  if (status < 0 || status > EHSA_EMPTY) return "unknown status";
  return ehsa::core::to_string(static_cast<Status>(status));
}

}  // extern "C"
