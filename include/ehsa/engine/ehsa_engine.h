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
enum { EHSA_DIRECTION_RISING = 0, EHSA_DIRECTION_FALLING = 1, EHSA_DIRECTION_TWO_SIDED = 2 };

/* Mirrors ehsa::core::SensorFrame (SI units). */
typedef struct ehsa_sensor_frame {
  uint64_t time_us;   /* sample time (us) */
  double pos_cmd_m;   /* position command (m) */
  double pos_m;       /* rod LVDT (m) */
  double spool_m;     /* spool LVDT (m) */
  double current_a;   /* servo-valve current (A) */
  double dp_pa;       /* differential pressure (Pa) */
  double p1_pa;       /* chamber 1 pressure (Pa) */
  double p2_pa;       /* chamber 2 pressure (Pa) */
  double oil_temp_k;  /* oil temperature (K) */
  double supply_pa;   /* supply pressure (Pa) */
  double usage_h;     /* usage clock (flight hours) */
  uint32_t valid;     /* validity bit per channel, as ehsa::core::SensorChannel */
  uint8_t phase;      /* EHSA_PHASE_* */
  uint16_t bit_id;    /* BIT run counter */
} ehsa_sensor_frame;

/* Mirrors ehsa::engine::HealthReport. */
typedef struct ehsa_health_report {
  uint64_t time_us;
  double usage_h;
  uint32_t status; /* ehsa::engine::HealthBits */
  uint32_t frames_rejected;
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
} ehsa_health_report;

/* The knobs a C integrator sets; everything else keeps default_engine_config(). */
typedef struct ehsa_engine_config {
  double sample_hz;
  double conditioning_cutoff_hz;
  double speed_bandwidth_hz;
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
  uint32_t prediction_budget;
} ehsa_engine_config;

size_t ehsa_engine_storage_size(void);
size_t ehsa_engine_storage_align(void);
/* Fills *config with the defaults (failure threshold unset: it must be given). */
int ehsa_engine_default_config(ehsa_engine_config* config);
/* Builds an engine in storage and initialises it; *out is set only on success. */
int ehsa_engine_create(void* storage, size_t storage_size, const ehsa_engine_config* config,
                       ehsa_engine** out);
int ehsa_engine_step(ehsa_engine* engine, const ehsa_sensor_frame* frame,
                     ehsa_health_report* report);
int ehsa_engine_step_feature(ehsa_engine* engine, double usage_h, double feature,
                             ehsa_health_report* report);
int ehsa_engine_continue_prediction(ehsa_engine* engine, ehsa_health_report* report);
/* Ends the engine's lifetime; the storage can be reused. */
void ehsa_engine_destroy(ehsa_engine* engine);
const char* ehsa_status_string(int status);

#ifdef __cplusplus
}
#endif

#endif /* EHSA_ENGINE_H */
