/* C interface to the PHM engine, for C flight software and tools (extern "C" over PhmEngine).
 * No heap: the caller provides storage of ehsa_engine_storage_size() bytes aligned to
 * ehsa_engine_storage_align() (static storage on a target) and the engine is built in it.
 * Every function returns an ehsa status code: 0 is success, others as ehsa_status_string(). */
#ifndef EHSA_ENGINE_H
#define EHSA_ENGINE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ehsa_engine ehsa_engine;

enum {
  EHSA_OK = 0,
  EHSA_INVALID_ARGUMENT = 1,
  EHSA_NOT_FINITE = 2,
  EHSA_OUT_OF_RANGE = 3,
  EHSA_CAPACITY_EXCEEDED = 4,
  EHSA_NOT_INITIALIZED = 5,
  EHSA_NOT_READY = 6,
  EHSA_DEGENERATE = 7,
  EHSA_BUDGET_EXHAUSTED = 8,
  EHSA_EMPTY = 9
};

enum { EHSA_PHASE_IDLE = 0, EHSA_PHASE_BIT = 1, EHSA_PHASE_FLIGHT = 2 };

/* ehsa_health_report.status bits: ehsa::engine::HealthBits (health_report.hpp documents each). */
enum {
  EHSA_HEALTH_FRAME_NON_FINITE = 1u << 0,
  EHSA_HEALTH_FRAME_INVALID = 1u << 1,
  EHSA_HEALTH_FRAME_TIME_BACKWARDS = 1u << 2,
  EHSA_HEALTH_FRAME_TIME_GAP = 1u << 3,
  EHSA_HEALTH_FEATURE_REJECTED = 1u << 4,
  EHSA_HEALTH_FEATURE_TIME_INVALID = 1u << 5,
  EHSA_HEALTH_FILTER_DEGENERATE = 1u << 6,
  EHSA_HEALTH_PREDICTION_PENDING = 1u << 7,
  EHSA_HEALTH_BIT_INCOMPLETE = 1u << 8,
  EHSA_HEALTH_FILTER_REJECTED = 1u << 9,
  EHSA_HEALTH_FRAME_OUT_OF_RANGE = 1u << 10,
  EHSA_HEALTH_FRAME_JUMP = 1u << 11,
  EHSA_HEALTH_FRAME_STUCK = 1u << 12,
  EHSA_HEALTH_FRAME_USAGE_INVALID = 1u << 13,
  EHSA_HEALTH_FRAME_REANCHORED = 1u << 14,
  EHSA_HEALTH_OIL_TEMP_REJECTED = 1u << 15,
  EHSA_HEALTH_BIT_TAINTED = 1u << 16,
  EHSA_HEALTH_SENSOR_FAULT = 1u << 17
};
/* ehsa_health_report.bit_taint bits: ehsa::engine::BitTaint (frame_monitor.hpp). */
enum {
  EHSA_TAINT_REANCHORED = 1u << 0,
  EHSA_TAINT_STUCK = 1u << 1,
  EHSA_TAINT_TIME_GAP = 1u << 2,
  EHSA_TAINT_BAD_SHARE = 1u << 3,
  EHSA_TAINT_NO_TEMPERATURE = 1u << 4,
  EHSA_TAINT_NO_SUPPLY = 1u << 5
};
enum { EHSA_DIRECTION_RISING = 0, EHSA_DIRECTION_FALLING = 1, EHSA_DIRECTION_TWO_SIDED = 2 };

enum { EHSA_MAX_CHANNELS = 64, EHSA_MAX_CHAINS = 4, EHSA_MAX_SCREENED_CHANNELS = 16 };
enum { EHSA_FRAME_WINDOW_END = 1 };                 /* ehsa_sensor_frame.flags */
enum { EHSA_ROLE_REQUIRED = 0, EHSA_ROLE_AUXILIARY = 1 };
enum { EHSA_FEATURE_PRESSURE_GAIN = 0, EHSA_FEATURE_CHANNEL_MEAN = 1 };
enum { EHSA_NO_CHANNEL = 0xFF };
/* The reference EHSA's channel ids (ehsa::core::EhsaChannel). */
enum {
  EHSA_CH_POS_CMD = 0, EHSA_CH_POS, EHSA_CH_SPOOL, EHSA_CH_CURRENT, EHSA_CH_DP, EHSA_CH_P1,
  EHSA_CH_P2, EHSA_CH_OIL_TEMP, EHSA_CH_SUPPLY, EHSA_EHSA_CHANNEL_COUNT
};

/* Mirrors ehsa::core::SensorFrame: a table of channels (SI units, each channel's own). */
typedef struct ehsa_sensor_frame {
  uint64_t time_us;        /* sample time (us) */
  double usage_h;          /* usage clock (flight hours) */
  uint8_t phase;           /* EHSA_PHASE_* */
  uint8_t flags;           /* EHSA_FRAME_WINDOW_END */
  uint16_t window_id;      /* window (BIT run) counter */
  uint16_t channel_count;  /* channels 0 .. channel_count - 1 carry data */
  uint64_t valid;          /* validity bit per channel */
  double value[EHSA_MAX_CHANNELS];
} ehsa_sensor_frame;

/* Mirrors ehsa::engine::ChainReport. */
typedef struct ehsa_chain_report {
  uint32_t status;    /* this chain's EHSA_HEALTH_* bits of this step */
  uint16_t window_id; /* window the last feature came from */
  int feature_new;
  double feature;
  double indicator;
  uint32_t feature_count;
  int detector_state; /* 0 unconfigured, 1 baseline, 2 monitoring, 3 alarm */
  double confidence;
  int alarm;
  double alarm_usage_h;
  int prognosis_active;
  double fault_mean, fault_lower, fault_upper, growth_rate_mean;
  int rul_valid;
  double rul_mean_h, rul_median_h, rul_lower_h, rul_upper_h, rul_beyond_horizon;
  double rul_reference_usage_h;
  uint32_t sensor_faults;  /* windows flagged EHSA_HEALTH_SENSOR_FAULT since init */
  double dp_zero_shift_pa; /* last window's dP zero estimate - reference (Pa) */
} ehsa_chain_report;

/* Mirrors ehsa::engine::HealthReport. */
typedef struct ehsa_health_report {
  uint64_t time_us;
  double usage_h;
  uint32_t status; /* EHSA_HEALTH_* bits: the frame's and every chain's */
  uint32_t frames_rejected;
  uint32_t rejected_invalid, rejected_non_finite, rejected_time, rejected_usage;
  uint32_t rejected_range, rejected_jump, rejected_stuck; /* frames_rejected by cause */
  uint64_t channels;     /* channel bits behind this step's range/jump/stuck bits */
  uint32_t bit_taint;    /* EHSA_TAINT_* of the current or last window */
  uint32_t bits_tainted; /* tainted windows since init */
  uint32_t prediction_steps; /* particle-steps predicted in this call (<= prediction_budget) */
  uint32_t chain_count;
  ehsa_chain_report chains[EHSA_MAX_CHAINS];
} ehsa_health_report;

/* Mirrors ehsa::engine::ChannelLimits (channel unit: m, Pa, K). */
typedef struct ehsa_channel_limits {
  double min, max;        /* valid range */
  double max_step;        /* jump: noise allowance per sample (INFINITY: off) */
  double max_rate_per_s;  /* jump: slew rate allowance (unit/s) */
  uint32_t stuck_frames;  /* stuck after more identical window samples than this (0: off) */
} ehsa_channel_limits;

/* Mirrors ehsa::engine::ScreenedChannel. */
typedef struct ehsa_screened_channel {
  uint8_t channel; /* channel id */
  uint8_t role;    /* EHSA_ROLE_* */
  ehsa_channel_limits limits;
} ehsa_screened_channel;

/* The knobs of one fault chain a C integrator sets (ehsa::engine::ChainConfig); the rest keep
 * the defaults of default_engine_config()'s chain. */
typedef struct ehsa_chain_config {
  int feature_kind;      /* EHSA_FEATURE_* */
  uint8_t window_phase;  /* EHSA_PHASE_BIT or EHSA_PHASE_FLIGHT */
  /* EHSA_FEATURE_PRESSURE_GAIN: channels and conditioning */
  uint8_t pos_channel, spool_channel, dp_channel;
  double conditioning_cutoff_hz;
  double speed_bandwidth_hz;
  double settle_s;       /* also for EHSA_FEATURE_CHANNEL_MEAN */
  /* EHSA_FEATURE_CHANNEL_MEAN */
  uint8_t mean_channel;
  uint32_t mean_min_samples;
  double temperature_exponent;
  uint32_t baseline_count;
  double threshold_quantile;
  uint32_t window;
  double confidence_level;
  int direction;                 /* EHSA_DIRECTION_* */
  int failure_in_feature_units;  /* 1: feature units, 0: indicator units */
  double failure_mean, failure_sd, failure_lower, failure_upper;
  double growth_rate_prior_mean, growth_rate_prior_sd;
  double indicator_noise_sd_per_sqrt_h, growth_noise_sd_per_sqrt_h;
  uint32_t particle_count;
  uint64_t seed;
  double prediction_dt_h;
  uint32_t horizon_steps;
} ehsa_chain_config;

/* Mirrors ehsa::engine::EngineConfig. */
typedef struct ehsa_engine_config {
  double sample_hz;
  double max_time_gap_factor;
  uint32_t prediction_budget;   /* particle-steps per call, all chains */
  /* Cycle budget per call and the target's cost model (ehsa/engine/call_budget.hpp); a zero
   * call_cycle_budget keeps prediction_budget as it is. */
  uint32_t call_cycle_budget;
  uint32_t cost_fixed_cycles, cost_update_cycles_per_particle, cost_prediction_cycles_per_step;
  /* Input checks (ehsa::engine::FrameChecks). */
  uint32_t screened_count;
  ehsa_screened_channel screened[EHSA_MAX_SCREENED_CHANNELS];
  double usage_min_h;
  uint32_t reanchor_after;
  double bit_max_gap_s;
  double bit_max_bad_share;
  uint8_t temperature_channel;  /* an auxiliary screened channel, or EHSA_NO_CHANNEL */
  uint32_t chain_count;
  ehsa_chain_config chains[EHSA_MAX_CHAINS];
} ehsa_engine_config;

size_t ehsa_engine_storage_size(void);
size_t ehsa_engine_storage_align(void);
/* Fills *config with the defaults: the reference EHSA's screen and one pressure-gain chain;
 * chains 1..3 are copies of chain 0 (failure threshold unset: it must be given). */
int ehsa_engine_default_config(ehsa_engine_config* config);
/* Builds an engine in storage and initialises it; *out is set only on success. */
int ehsa_engine_create(void* storage, size_t storage_size, const ehsa_engine_config* config,
                       ehsa_engine** out);
int ehsa_engine_step(ehsa_engine* engine, const ehsa_sensor_frame* frame,
                     ehsa_health_report* report);
/* Ends the window in progress (as EHSA_FRAME_WINDOW_END on its last frame would). */
int ehsa_engine_end_window(ehsa_engine* engine, ehsa_health_report* report);
/* A feature computed elsewhere, for chain `chain`. */
int ehsa_engine_step_feature(ehsa_engine* engine, uint32_t chain, double usage_h, double feature,
                             ehsa_health_report* report);
int ehsa_engine_continue_prediction(ehsa_engine* engine, ehsa_health_report* report);
/* Ends the engine's lifetime; the storage can be reused. */
void ehsa_engine_destroy(ehsa_engine* engine);
const char* ehsa_status_string(int status);

#ifdef __cplusplus
}
#endif

#endif /* EHSA_ENGINE_H */
