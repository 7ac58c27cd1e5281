#pragma once
// The PHM engine's settings for the leakage chain from YAML: config/engine.yaml, embedded as
// <builtin>/engine.yaml. The file's keys follow engine::EngineConfig's field paths (feature.*,
// checks.pos.*, detector.*, rul_summary.*; a unit suffix where the field's name lacks one or
// has a wrong one: EngineConfig::growth_rate_prior_sd is in 1/h, RulSummaryConfig::
// histogram_bin_width_s in the prediction step's unit, hours here). bit_engine_config() and
// apply_*() below are the one place that maps them onto EngineConfig. Three parts:
//   top level   the BIT feature front end, the same for every use (bit_engine_config())
//   campaign    the detector and prognosis settings of the life-history campaign
//   hil         those of the HIL life (ehsa-hil)
// What is derived at run time is not in the file: the feature's pressure window and the settle
// time from the BIT (bit.yaml), the failure threshold, temperature exponent and measurement
// noise growth from the failure mapping, the detector baseline and the prediction step from
// the life, the filter seed from the run. Everything the file does not set stays at
// engine::default_engine_config().
#include <string>
#include <string_view>

#include "ehsa/detect/detector.hpp"
#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/features/pressure_gain.hpp"
#include "ehsa/prognosis/growth_model.hpp"
#include "ehsa/sim/bit.hpp"
#include "ehsa/sim/field_table.hpp"

namespace ehsa::sim {

// Top level: the BIT feature front end.
struct EngineFrontSettings {
  features::GainRegression feature_regression = features::GainRegression::kSpoolOnPressure;
  double feature_spool_band_m = 0.0;        ///< feature.spool_band_m (m)
  double feature_max_rod_speed_m_s = 0.0;   ///< feature.max_rod_speed_m_s (m/s)
  int feature_min_samples = 0;              ///< feature.min_samples
  double feature_max_dp_rate_pa_s = 0.0;    ///< feature.max_dp_rate_pa_s (Pa/s)
  // feature.dp_min_pa / dp_max_pa = lowest level - m * lowest, highest level + m * lowest
  double feature_dp_margin_of_lowest_level = 0.0;  ///< m (-)
  // feature.min_dp_spread_pa = this * (highest level - lowest level)
  double feature_min_dp_spread_of_level_span = 0.0;  ///< (-)
  int checks_pos_stuck_frames = 0;          ///< checks.pos.stuck_frames (0: off)
  detect::Direction detector_direction = detect::Direction::kRising;
  bool detector_cusum_enabled = false;      ///< detector.cusum.enabled
  double detector_cusum_drift = 0.0;        ///< detector.cusum.drift (baseline sd)
  double detector_cusum_threshold = 0.0;    ///< detector.cusum.threshold (baseline sd)
  bool sensor_check_enabled = false;        ///< sensor_check.enabled
  int sensor_check_baseline_bits = 0;       ///< sensor_check.baseline_bits
  double sensor_check_limit_pa = 0.0;       ///< sensor_check.limit_pa (Pa)
};

// campaign: (campaign_engine_config; the detector level, persistence, particle count and
// process noises are the campaign's own settings, config/campaign.yaml).
struct CampaignEngineSettings {
  prognosis::GrowthForm growth_form = prognosis::GrowthForm::kExponential;
  double growth_rate_prior_mean_per_h = 0.0;   ///< growth_rate_prior_mean (1/h)
  double growth_rate_prior_sd_per_h = 0.0;     ///< growth_rate_prior_sd (1/h)
  double prediction_dt_h = 0.0;                ///< prediction_dt_h (h)
  int horizon_steps = 0;                       ///< horizon_steps
  double prediction_span_factor = 0.0;         ///< prediction_grid.span_factor (0: fixed step)
  double prediction_dt_min_h = 0.0;            ///< prediction_grid.dt_min_h (h)
  double prediction_dt_max_h = 0.0;            ///< prediction_grid.dt_max_h (h)
  int prediction_budget = 0;                   ///< prediction_budget (particle-steps per step)
  // shape.*: the shape-estimating model's priors and noises (growth_form shape only).
  double shape_prior_mean = 0.0;               ///< shape.prior_mean (-)
  double shape_prior_sd = 0.0;                 ///< shape.prior_sd (-)
  double shape_noise_sd_per_sqrt_h = 0.0;      ///< shape.noise_sd_per_sqrt_h (1/sqrt(h))
  double shape_rate_prior_rel_per_h = 0.0;     ///< shape.rate_prior_rel_per_h (1/h)
  double shape_rate_prior_log_sd = 0.0;        ///< shape.rate_prior_log_sd (-)
  double shape_log_rate_noise_sd_per_sqrt_h = 0.0;  ///< shape.log_rate_noise_sd_per_sqrt_h
  double shape_indicator_noise_rel_sd_per_sqrt_h = 0.0;  ///< shape.indicator_noise_rel_sd_per_sqrt_h
  double rul_histogram_bin_width_h = 0.0;      ///< rul_summary.histogram_bin_width_h (h)
  int rul_histogram_bins = 0;                  ///< rul_summary.histogram_bins
};

// hil: (hil_engine_config; the prediction step is the life's flight length).
struct HilEngineSettings {
  int detector_window = 0;                     ///< detector.window
  double growth_rate_prior_mean_per_h = 0.0;   ///< (1/h)
  double growth_rate_prior_sd_per_h = 0.0;     ///< (1/h)
  double indicator_noise_sd_per_sqrt_h = 0.0;  ///< (1/sqrt(h))
  double growth_noise_sd_per_sqrt_h = 0.0;     ///< (1/h per sqrt(h))
  int horizon_steps = 0;
  int prediction_budget = 0;
  double rul_histogram_bin_width_flights = 0.0;  ///< bin width in flights (x flight_h)
  int rul_histogram_bins = 0;
};

struct EngineSettings {
  EngineFrontSettings front;
  CampaignEngineSettings campaign;
  HilEngineSettings hil;
};

// The table of every key of engine.yaml, bound to `s` (which must outlive it).
FieldTable engine_field_table(EngineSettings& s);

// One "key=value" (the --param syntax) through the file's table; ConfigError
// ("<source>: key: message") on failure, `s` unchanged then.
void apply_engine_setting(EngineSettings& s, std::string_view assignment, std::string_view source);

EngineSettings load_engine_settings_text(std::string_view text, const std::string& file);
EngineSettings load_engine_settings_file(const std::string& path);
EngineSettings load_builtin_engine_settings();

// default_engine_config() with the front end matched to `bit`'s pressure levels: the engine
// configuration of any run of the leakage BIT (the failure threshold still has to be set).
engine::EngineConfig bit_engine_config(const EngineFrontSettings& front, const BitConfig& bit);

// The profile's settings written into `e` (built by bit_engine_config()).
void apply_campaign_settings(const CampaignEngineSettings& s, engine::EngineConfig& e);
void apply_hil_settings(const HilEngineSettings& s, double flight_h, engine::EngineConfig& e);

}  // namespace ehsa::sim
