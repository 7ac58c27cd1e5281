// extern "C" adapter over PhmEngine. The engine is constructed by placement new in storage the
// caller owns: no heap (placement new allocates nothing).
#include "ehsa/engine/ehsa_engine.h"

#include <cstdint>
#include <new>  // placement new only: the engine is built in caller-owned storage, no heap

#include "ehsa/engine/phm_engine.hpp"

using ehsa::core::Status;
using ehsa::engine::PhmEngine;

struct ehsa_engine {
  PhmEngine engine;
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
static_assert(same_bit(EHSA_TAINT_REANCHORED, eng::kTaintReanchored), "C taint bits");
static_assert(same_bit(EHSA_TAINT_STUCK, eng::kTaintStuck), "");
static_assert(same_bit(EHSA_TAINT_TIME_GAP, eng::kTaintTimeGap), "");
static_assert(same_bit(EHSA_TAINT_BAD_SHARE, eng::kTaintBadShare), "");
static_assert(same_bit(EHSA_TAINT_NO_TEMPERATURE, eng::kTaintNoTemperature), "");

namespace {

int code(Status s) noexcept { return static_cast<int>(s); }

eng::ChannelLimits to_cpp(const ehsa_channel_limits& c) noexcept {
  return eng::ChannelLimits{c.min, c.max, c.max_step, c.max_rate_per_s, c.stuck_frames};
}
ehsa_channel_limits to_c(const eng::ChannelLimits& c) noexcept {
  return ehsa_channel_limits{c.min, c.max, c.max_step, c.max_rate_per_s, c.stuck_frames};
}

bool to_cpp(const ehsa_engine_config& c, ehsa::engine::EngineConfig& out) noexcept {
  if (c.direction < EHSA_DIRECTION_RISING || c.direction > EHSA_DIRECTION_TWO_SIDED) return false;
  out = ehsa::engine::default_engine_config();
  out.sample_hz = c.sample_hz;
  out.conditioning_cutoff_hz = c.conditioning_cutoff_hz;
  out.speed_bandwidth_hz = c.speed_bandwidth_hz;
  out.detector.baseline_count = c.baseline_count;
  out.detector.threshold_quantile = c.threshold_quantile;
  out.detector.window = c.window;
  out.detector.confidence_level = c.confidence_level;
  out.detector.direction = static_cast<ehsa::detect::Direction>(c.direction);
  out.failure.units = c.failure_in_feature_units ? ehsa::engine::ThresholdUnits::kFeature
                                                 : ehsa::engine::ThresholdUnits::kIndicator;
  out.failure.mean = c.failure_mean;
  out.failure.sd = c.failure_sd;
  out.failure.lower = c.failure_lower;
  out.failure.upper = c.failure_upper;
  out.growth_rate_prior_mean = c.growth_rate_prior_mean;
  out.growth_rate_prior_sd = c.growth_rate_prior_sd;
  out.indicator_noise_sd_per_sqrt_h = c.indicator_noise_sd_per_sqrt_h;
  out.growth_noise_sd_per_sqrt_h = c.growth_noise_sd_per_sqrt_h;
  out.filter.particle_count = c.particle_count;
  out.filter.seed = c.seed;
  out.prediction_dt_h = c.prediction_dt_h;
  out.horizon_steps = c.horizon_steps;
  out.prediction_budget = c.prediction_budget;
  out.max_time_gap_factor = c.max_time_gap_factor;
  out.checks.pos = to_cpp(c.pos);
  out.checks.spool = to_cpp(c.spool);
  out.checks.dp = to_cpp(c.dp);
  out.checks.oil_temp = to_cpp(c.oil_temp);
  out.checks.usage_min_h = c.usage_min_h;
  out.checks.reanchor_after = c.reanchor_after;
  out.checks.bit_max_gap_s = c.bit_max_gap_s;
  out.checks.bit_max_bad_share = c.bit_max_bad_share;
  return true;
}

void to_c(const ehsa::engine::HealthReport& r, ehsa_health_report& o) noexcept {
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
}

ehsa::core::SensorFrame to_cpp(const ehsa_sensor_frame& f) noexcept {
  ehsa::core::SensorFrame o;
  o.time_us = f.time_us;
  o.pos_cmd_m = f.pos_cmd_m;
  o.pos_m = f.pos_m;
  o.spool_m = f.spool_m;
  o.current_a = f.current_a;
  o.dp_pa = f.dp_pa;
  o.p1_pa = f.p1_pa;
  o.p2_pa = f.p2_pa;
  o.oil_temp_k = f.oil_temp_k;
  o.supply_pa = f.supply_pa;
  o.usage_h = f.usage_h;
  o.valid = f.valid;
  o.phase = f.phase <= EHSA_PHASE_FLIGHT ? static_cast<ehsa::core::Phase>(f.phase)
                                         : ehsa::core::Phase::kIdle;
  o.bit_id = f.bit_id;
  return o;
}

}  // namespace

extern "C" {

size_t ehsa_engine_storage_size(void) { return sizeof(ehsa_engine); }
size_t ehsa_engine_storage_align(void) { return alignof(ehsa_engine); }

int ehsa_engine_default_config(ehsa_engine_config* config) {
  if (config == nullptr) return EHSA_INVALID_ARGUMENT;
  const ehsa::engine::EngineConfig d = ehsa::engine::default_engine_config();
  ehsa_engine_config c{};
  c.sample_hz = d.sample_hz;
  c.conditioning_cutoff_hz = d.conditioning_cutoff_hz;
  c.speed_bandwidth_hz = d.speed_bandwidth_hz;
  c.baseline_count = static_cast<std::uint32_t>(d.detector.baseline_count);
  c.threshold_quantile = d.detector.threshold_quantile;
  c.window = static_cast<std::uint32_t>(d.detector.window);
  c.confidence_level = d.detector.confidence_level;
  c.direction = static_cast<int>(d.detector.direction);
  c.failure_in_feature_units = d.failure.units == ehsa::engine::ThresholdUnits::kFeature;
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
  c.prediction_budget = d.prediction_budget;
  c.max_time_gap_factor = d.max_time_gap_factor;
  c.pos = to_c(d.checks.pos);
  c.spool = to_c(d.checks.spool);
  c.dp = to_c(d.checks.dp);
  c.oil_temp = to_c(d.checks.oil_temp);
  c.usage_min_h = d.checks.usage_min_h;
  c.reanchor_after = d.checks.reanchor_after;
  c.bit_max_gap_s = d.checks.bit_max_gap_s;
  c.bit_max_bad_share = d.checks.bit_max_bad_share;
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
  ehsa::engine::HealthReport r;
  const Status s = engine->engine.step(to_cpp(*frame), r);
  to_c(r, *report);
  return code(s);
}

int ehsa_engine_step_feature(ehsa_engine* engine, double usage_h, double feature,
                             ehsa_health_report* report) {
  if (engine == nullptr || report == nullptr) return EHSA_INVALID_ARGUMENT;
  ehsa::engine::HealthReport r;
  const Status s = engine->engine.step_feature(usage_h, feature, r);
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
