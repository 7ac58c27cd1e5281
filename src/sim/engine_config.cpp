// The mapping of config/engine.yaml onto engine::EngineConfig: the table (keys, units, limits)
// and the apply functions are the only code that knows both sides.
#include "ehsa/sim/engine_config.hpp"

#include <algorithm>
#include <map>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/engine/capacity.hpp"
#include "ehsa/prognosis/rul_summary.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/embedded.hpp"
#include "ehsa/sim/scenario_config.hpp"
#include "settings_yaml.hpp"

namespace ehsa::sim {

namespace {

constexpr const char* kEngineFile = "engine.yaml";

template <class E>
void add_enum(FieldTable& t, const std::string& path, E& ref, std::vector<std::string> names) {
  t.add_choice(
      path, std::move(names), [&ref] { return static_cast<std::size_t>(ref); },
      [&ref](std::size_t i) { ref = static_cast<E>(i); });
}

const double kHorizonStepsLimit = static_cast<double>(engine::kMaxHorizonSteps);
const double kRulBinsLimit = static_cast<double>(prognosis::RulSummary::kMaxHistogramBins);

}  // namespace

FieldTable engine_field_table(EngineSettings& s) {
  FieldTable t;
  EngineFrontSettings& f = s.front;
  // Names in the order of features::GainRegression, detect::Direction, prognosis::GrowthForm.
  add_enum(t, "feature.regression", f.feature_regression,
           {"spool_on_pressure", "pressure_on_spool", "spool_on_pressure_and_speed"});
  t.add_real("feature.spool_band_m", f.feature_spool_band_m, 1e-7, 1e-2, "m");
  t.add_real("feature.max_rod_speed_m_s", f.feature_max_rod_speed_m_s, 1e-6, 1.0, "m/s");
  t.add_integer("feature.min_samples", f.feature_min_samples, 3, 1e6);
  t.add_real("feature.max_dp_rate_pa_s", f.feature_max_dp_rate_pa_s, 1.0, 1e12, "Pa/s");
  t.add_real("feature.dp_margin_of_lowest_level", f.feature_dp_margin_of_lowest_level, 0.0, 0.99,
             "");
  t.add_real("feature.min_dp_spread_of_level_span", f.feature_min_dp_spread_of_level_span, 1e-3,
             1.0, "");
  t.add_integer("checks.pos.stuck_frames", f.checks_pos_stuck_frames, 0, 1e6);
  add_enum(t, "detector.direction", f.detector_direction, {"rising", "falling", "two_sided"});
  t.add_bool("detector.cusum.enabled", f.detector_cusum_enabled);
  t.add_real("detector.cusum.drift", f.detector_cusum_drift, 0.0, 10.0, "");
  t.add_real("detector.cusum.threshold", f.detector_cusum_threshold, 1e-3,
             detect::kMaxCusumThreshold, "");
  t.add_bool("sensor_check.enabled", f.sensor_check_enabled);
  t.add_integer("sensor_check.baseline_bits", f.sensor_check_baseline_bits, 1, 1000);
  t.add_real("sensor_check.limit_pa", f.sensor_check_limit_pa, 1.0, 1e9, "Pa");

  CampaignEngineSettings& c = s.campaign;
  // In GrowthForm's order: "clogging" (a filter's clogging ratio, PhmClogEngine) parses, and
  // the campaign and the Python module refuse it (they run the EHSA's leakage chain).
  add_enum(t, "campaign.growth_form", c.growth_form,
           {"exponential", "power_law", "linear", "shape", "clogging"});
  t.add_real("campaign.growth_rate_prior_mean_per_h", c.growth_rate_prior_mean_per_h, -1.0, 1.0,
             "1/h");
  t.add_real("campaign.growth_rate_prior_sd_per_h", c.growth_rate_prior_sd_per_h, 0.0, 1.0,
             "1/h");
  t.add_real("campaign.prediction_dt_h", c.prediction_dt_h, 1e-3, 1e4, "h");
  t.add_integer("campaign.horizon_steps", c.horizon_steps, 1, kHorizonStepsLimit);
  t.add_real("campaign.prediction_grid.span_factor", c.prediction_span_factor, 0.0, 100.0, "");
  t.add_real("campaign.prediction_grid.dt_min_h", c.prediction_dt_min_h, 1e-3, 1e4, "h");
  t.add_real("campaign.prediction_grid.dt_max_h", c.prediction_dt_max_h, 1e-3, 1e4, "h");
  t.add_real("campaign.shape.prior_mean", c.shape_prior_mean, -1.0, 1.3, "");
  t.add_real("campaign.shape.prior_sd", c.shape_prior_sd, 0.0, 2.0, "");
  t.add_real("campaign.shape.noise_sd_per_sqrt_h", c.shape_noise_sd_per_sqrt_h, 0.0, 1.0,
             "1/sqrt(h)");
  t.add_real("campaign.shape.rate_prior_rel_per_h", c.shape_rate_prior_rel_per_h, 1e-6, 10.0,
             "1/h");
  t.add_real("campaign.shape.rate_prior_log_sd", c.shape_rate_prior_log_sd, 0.0, 10.0, "");
  t.add_real("campaign.shape.log_rate_noise_sd_per_sqrt_h", c.shape_log_rate_noise_sd_per_sqrt_h,
             0.0, 1.0, "1/sqrt(h)");
  t.add_real("campaign.shape.indicator_noise_rel_sd_per_sqrt_h",
             c.shape_indicator_noise_rel_sd_per_sqrt_h, 0.0, 1.0, "1/sqrt(h)");
  t.add_integer("campaign.prediction_budget", c.prediction_budget, 1, 1e9);
  t.add_real("campaign.rul_summary.histogram_bin_width_h", c.rul_histogram_bin_width_h, 1e-3, 1e5,
             "h");
  t.add_integer("campaign.rul_summary.histogram_bins", c.rul_histogram_bins, 1, kRulBinsLimit);

  HilEngineSettings& h = s.hil;
  t.add_integer("hil.detector.window", h.detector_window, 1,
                static_cast<double>(detect::kMaxWindow));
  t.add_real("hil.growth_rate_prior_mean_per_h", h.growth_rate_prior_mean_per_h, -1.0, 1.0,
             "1/h");
  t.add_real("hil.growth_rate_prior_sd_per_h", h.growth_rate_prior_sd_per_h, 0.0, 1.0, "1/h");
  t.add_real("hil.indicator_noise_sd_per_sqrt_h", h.indicator_noise_sd_per_sqrt_h, 0.0, 1.0,
             "1/sqrt(h)");
  t.add_real("hil.growth_noise_sd_per_sqrt_h", h.growth_noise_sd_per_sqrt_h, 0.0, 1.0,
             "1/(h sqrt(h))");
  t.add_integer("hil.horizon_steps", h.horizon_steps, 1, kHorizonStepsLimit);
  t.add_integer("hil.prediction_budget", h.prediction_budget, 1, 1e9);
  t.add_real("hil.rul_summary.histogram_bin_width_flights", h.rul_histogram_bin_width_flights,
             1e-3, 1e4, "");
  t.add_integer("hil.rul_summary.histogram_bins", h.rul_histogram_bins, 1, kRulBinsLimit);
  return t;
}

namespace {
// Cross-field rules of engine.yaml, at the key's line when `at` knows it (the engine's own
// validation, FaultChain::validate, would only say "invalid argument").
void check_engine_rules(const EngineSettings& s,
                        const std::map<std::string, SourceLocation>& at, const std::string& file) {
  const auto require = [&](bool ok, const std::string& key, const std::string& rule) {
    require_rule(ok, at, file, key, rule);
  };
  const CampaignEngineSettings& c = s.campaign;
  if (c.prediction_span_factor == 0.0) return;
  require(c.prediction_span_factor >= 1.5, "campaign.prediction_grid.span_factor",
          "must be 0 (a fixed step) or >= 1.5");
  require(c.prediction_dt_min_h <= c.prediction_dt_h, "campaign.prediction_grid.dt_min_h",
          "must be <= campaign.prediction_dt_h");
  require(c.prediction_dt_max_h >= c.prediction_dt_h, "campaign.prediction_grid.dt_max_h",
          "must be >= campaign.prediction_dt_h");
}
}  // namespace

void apply_engine_setting(EngineSettings& s, std::string_view assignment,
                          std::string_view source) {
  EngineSettings trial = s;
  apply_override(engine_field_table(trial), assignment, source);
  check_engine_rules(trial, {}, std::string(source));
  s = trial;
}


EngineSettings load_engine_settings_text(std::string_view text, const std::string& file) {
  EngineSettings s;
  std::map<std::string, SourceLocation> at;
  load_yaml_text(text, file, engine_field_table(s), &at);
  check_engine_rules(s, at, file);
  return s;
}

EngineSettings load_engine_settings_file(const std::string& path) {
  return load_engine_settings_text(read_text_file(path), path);
}

EngineSettings load_builtin_engine_settings() {
  return load_engine_settings_text(embedded_file(kEngineFile),
                                   std::string(kBuiltinPrefix) + kEngineFile);
}

engine::EngineConfig bit_engine_config(const EngineFrontSettings& f, const BitConfig& bit) {
  engine::EngineConfig c = engine::default_engine_config();
  engine::ChainConfig& ch = c.chains[0];  // the leakage chain: the engine's only one here
  features::PressureGainConfig& g = ch.pressure_gain.gain;
  if (!bit.dp_levels_pa.empty()) {
    const auto [lo, hi] = std::minmax_element(bit.dp_levels_pa.begin(), bit.dp_levels_pa.end());
    // A margin around the extreme levels: their settled samples are inside, the start-up from
    // 0 Pa and the release at the end are outside.
    const double margin = f.feature_dp_margin_of_lowest_level * (*lo);
    g.dp_min_pa = *lo - margin;
    g.dp_max_pa = *hi + margin;
    g.min_dp_spread_pa = f.feature_min_dp_spread_of_level_span * (*hi - *lo);
  }
  g.max_dp_rate_pa_s = f.feature_max_dp_rate_pa_s;
  g.spool_band_m = f.feature_spool_band_m;
  g.max_rod_speed_m_s = f.feature_max_rod_speed_m_s;
  g.min_samples = static_cast<std::uint32_t>(f.feature_min_samples);
  g.regression = f.feature_regression;
  ch.pressure_gain.settle_s = bit.approach_s + bit.dwell_s;  // nothing before pressure control counts
  ch.detector.direction = f.detector_direction;
  ch.detector.cusum_enabled = f.detector_cusum_enabled;
  ch.detector.cusum_drift = f.detector_cusum_drift;
  ch.detector.cusum_threshold = f.detector_cusum_threshold;
  ch.sensor_check.enabled = f.sensor_check_enabled;
  ch.sensor_check.baseline_bits = static_cast<std::uint32_t>(f.sensor_check_baseline_bits);
  ch.sensor_check.limit_pa = f.sensor_check_limit_pa;
  if (engine::ScreenedChannel* pos = engine::find_channel(c.checks, core::kChPos))
    pos->limits.stuck_frames = static_cast<std::uint32_t>(f.checks_pos_stuck_frames);
  return c;
}

void apply_campaign_settings(const CampaignEngineSettings& s, engine::EngineConfig& e) {
  engine::ChainConfig& ch = e.chains[0];
  ch.growth_form = s.growth_form;
  ch.growth_rate_prior_mean = s.growth_rate_prior_mean_per_h;
  ch.growth_rate_prior_sd = s.growth_rate_prior_sd_per_h;
  ch.prediction_dt_h = s.prediction_dt_h;
  ch.horizon_steps = static_cast<std::uint32_t>(s.horizon_steps);
  ch.prediction_span_factor = s.prediction_span_factor;
  ch.shape_prior_mean = s.shape_prior_mean;
  ch.shape_prior_sd = s.shape_prior_sd;
  ch.shape_noise_sd_per_sqrt_h = s.shape_noise_sd_per_sqrt_h;
  ch.shape_rate_prior_rel_per_h = s.shape_rate_prior_rel_per_h;
  ch.shape_rate_prior_log_sd = s.shape_rate_prior_log_sd;
  ch.shape_log_rate_noise_sd_per_sqrt_h = s.shape_log_rate_noise_sd_per_sqrt_h;
  ch.prediction_dt_min_h = s.prediction_dt_min_h;
  ch.prediction_dt_max_h = s.prediction_dt_max_h;
  e.prediction_budget = static_cast<std::uint32_t>(s.prediction_budget);
  // The summary's time unit is the prediction step's: hours.
  ch.rul_summary.histogram_bin_width = s.rul_histogram_bin_width_h;
  ch.rul_summary.histogram_bins = static_cast<std::size_t>(s.rul_histogram_bins);
}

void apply_hil_settings(const HilEngineSettings& s, double flight_h, engine::EngineConfig& e) {
  engine::ChainConfig& ch = e.chains[0];
  ch.detector.window = static_cast<std::size_t>(s.detector_window);
  ch.growth_rate_prior_mean = s.growth_rate_prior_mean_per_h;
  ch.growth_rate_prior_sd = s.growth_rate_prior_sd_per_h;
  ch.indicator_noise_sd_per_sqrt_h = s.indicator_noise_sd_per_sqrt_h;
  ch.growth_noise_sd_per_sqrt_h = s.growth_noise_sd_per_sqrt_h;
  ch.prediction_dt_h = flight_h;
  ch.horizon_steps = static_cast<std::uint32_t>(s.horizon_steps);
  e.prediction_budget = static_cast<std::uint32_t>(s.prediction_budget);
  ch.rul_summary.histogram_bin_width = s.rul_histogram_bin_width_flights * flight_h;
  ch.rul_summary.histogram_bins = static_cast<std::size_t>(s.rul_histogram_bins);
}

}  // namespace ehsa::sim
