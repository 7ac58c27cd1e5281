#include "ehsa/campaign/settings.hpp"

#include <map>

#include "ehsa/detect/capacity.hpp"
#include "ehsa/engine/capacity.hpp"
#include "ehsa/sim/bit_config.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/embedded.hpp"
#include "ehsa/sim/engine_config.hpp"
#include "ehsa/sim/scenario_config.hpp"

namespace ehsa::campaign {

namespace {

constexpr const char* kLifeFile = "life.yaml";
constexpr const char* kCampaignFile = "campaign.yaml";

using Locations = std::map<std::string, sim::SourceLocation>;

// The cross-field rules of the two files, at the key's line when `at` knows it.
void check_life_rules(const LifeConfig& l, const Locations& at, const std::string& file) {
  const auto ordered = [&](double lo, double hi, const char* lo_key, const char* hi_key) {
    sim::require_rule(hi >= lo, at, file, hi_key, std::string("must be >= ") + lo_key);
  };
  ordered(l.hours_per_flight_min, l.hours_per_flight_max, "histories.hours_per_flight_min",
          "histories.hours_per_flight_max");
  ordered(l.life_after_onset_min_h, l.life_after_onset_max_h, "histories.life_after_onset_min_h",
          "histories.life_after_onset_max_h");
  ordered(l.power_exponent_min, l.power_exponent_max, "histories.power_exponent_min",
          "histories.power_exponent_max");
  ordered(l.environment.oil_temp_min_k, l.environment.oil_temp_max_k,
          "environment.oil_temp_min_k", "environment.oil_temp_max_k");
  ordered(l.temp_class_min_k[1], l.temp_class_max_k[1], "environment.temp_class_cold_min_k",
          "environment.temp_class_cold_max_k");
  ordered(l.temp_class_min_k[2], l.temp_class_max_k[2], "environment.temp_class_temperate_min_k",
          "environment.temp_class_temperate_max_k");
  ordered(l.temp_class_min_k[3], l.temp_class_max_k[3], "environment.temp_class_hot_min_k",
          "environment.temp_class_hot_max_k");
  double shapes = 0.0, classes = 0.0;
  for (double w : l.shape_weight) shapes += w;
  for (double w : l.temp_class_weight) classes += w;
  sim::require_rule(shapes > 0.0, at, file, "histories.shape_weight_saturating",
                    "the shape weights must not all be 0");
  sim::require_rule(classes > 0.0, at, file, "environment.temp_class_hot_weight",
                    "the temperature-class weights must not all be 0");
}

void check_campaign_rules(const CampaignConfig& c, const Locations& at, const std::string& file) {
  sim::require_rule(c.persistence_k <= c.persistence_n, at, file, "persistence_k",
                    "must be <= persistence_n");
  sim::require_rule(c.degraded_histories + c.healthy_histories > 0, at, file, "healthy_histories",
                    "the campaign needs at least one history (degraded_histories + healthy_histories > 0)");
}

std::string text_of(const std::string& path, const char* builtin, std::string& file) {
  if (path.empty()) {
    file = std::string(sim::kBuiltinPrefix) + builtin;
    return std::string(sim::embedded_file(builtin));
  }
  file = path;
  return sim::read_text_file(path);
}

}  // namespace

sim::FieldTable life_field_table(LifeConfig& l, FailureDefinition& f) {
  sim::FieldTable t;
  t.add_real("failure.leak_flow_limit_m3_s", f.leak_flow_limit_m3_s, 1e-9, 1e-3, "m^3/s");
  t.add_real("failure.rated_dp_pa", f.rated_dp_pa, 1e5, 50e6, "Pa");

  const double detector_max = static_cast<double>(detect::kMaxBaseline);
  t.add_integer("histories.baseline_flights", l.baseline_flights, 2, detector_max);
  t.add_integer("histories.onset_window_flights", l.onset_window_flights, 0, 100000);
  t.add_real("histories.hours_per_flight_min", l.hours_per_flight_min, 1e-3, 100.0, "h");
  t.add_real("histories.hours_per_flight_max", l.hours_per_flight_max, 1e-3, 100.0, "h");
  t.add_real("histories.life_after_onset_min_h", l.life_after_onset_min_h, 1.0, 1e6, "h");
  t.add_real("histories.life_after_onset_max_h", l.life_after_onset_max_h, 1.0, 1e6, "h");
  t.add_real("histories.power_exponent_min", l.power_exponent_min, 0.1, 10.0, "");
  t.add_real("histories.power_exponent_max", l.power_exponent_max, 0.1, 10.0, "");
  static const char* const kShapeKeys[kGrowthShapeCount] = {
      "histories.shape_weight_exponential", "histories.shape_weight_power_law",
      "histories.shape_weight_linear", "histories.shape_weight_saturating"};
  for (int i = 0; i < kGrowthShapeCount; ++i)
    t.add_real(kShapeKeys[i], l.shape_weight[i], 0.0, 1e6, "");
  t.add_real("histories.saturating_steepness", l.saturating_steepness, 1.0, 50.0, "");
  t.add_integer("histories.healthy_history_flights", l.healthy_history_flights, 1, 1e6);
  t.add_integer("histories.max_flights", l.max_flights, 1, 1e6);

  EnvironmentRange& e = l.environment;
  t.add_real("environment.oil_temp_min_k", e.oil_temp_min_k, 200.0, 450.0, "K");
  t.add_real("environment.oil_temp_max_k", e.oil_temp_max_k, 200.0, 450.0, "K");
  t.add_real("environment.supply_nominal_pa", e.supply_nominal_pa, 1e5, 50e6, "Pa");
  t.add_real("environment.supply_rel_sd", e.supply_rel_sd, 0.0, 0.5, "");
  static const char* const kClassNames[kTempClassCount] = {"full", "cold", "temperate", "hot"};
  for (int i = 0; i < kTempClassCount; ++i) {
    const std::string base = std::string("environment.temp_class_") + kClassNames[i];
    t.add_real(base + "_weight", l.temp_class_weight[i], 0.0, 1e6, "");
    if (i == 0) continue;  // full: oil_temp_min_k..oil_temp_max_k
    t.add_real(base + "_min_k", l.temp_class_min_k[i], 200.0, 450.0, "K");
    t.add_real(base + "_max_k", l.temp_class_max_k[i], 200.0, 450.0, "K");
  }
  t.add_real("sensor_faults.dp_fault_probability", l.dp_fault_probability, 0.0, 1.0, "");
  t.add_real("sensor_faults.dp_offset_max_pa", l.dp_offset_max_pa, 0.0, 1e7, "Pa");
  t.add_real("sensor_faults.dp_drift_max_pa_per_h", l.dp_drift_max_pa_per_h, 0.0, 1e6, "Pa/h");
  return t;
}

sim::FieldTable campaign_field_table(CampaignConfig& c, SelectionConfig& s) {
  sim::FieldTable t;
  t.add_integer("degraded_histories", c.degraded_histories, 0, 1000);
  t.add_integer("healthy_histories", c.healthy_histories, 0, 1000);
  t.add_count("seed", c.seed, 0, 4294967295.0);
  t.add_integer("threshold_samples", c.threshold_samples, 3, 100000);
  t.add_real("detector_confidence", c.detector_confidence, 0.5, 0.999999, "");
  const double persistence_max = static_cast<double>(detect::kMaxPersistence);
  t.add_count("persistence_k", c.persistence_k, 1, persistence_max);
  t.add_count("persistence_n", c.persistence_n, 1, persistence_max);
  t.add_count("particles", c.particles, 10, static_cast<double>(engine::kMaxParticles));
  t.add_real("indicator_noise_rel_sd_per_sqrt_h", c.indicator_noise_rel_sd_per_sqrt_h, 0.0, 1.0,
             "1/sqrt(h)");
  t.add_real("growth_noise_sd_per_sqrt_h", c.growth_noise_sd_per_sqrt_h, 0.0, 1.0,
             "1/(h sqrt(h))");
  t.add_bool("adapt_process_noise", c.adapt_process_noise);
  t.add_bool("supply_compensation", c.supply_compensation);
  MetricsConfig& m = c.metrics;
  t.add_real("metrics.alpha_lambda_alpha", m.alpha_lambda_alpha, 1e-3, 1.0, "");
  t.add_real("metrics.lambda", m.lambda, 0.0, 1.0, "");
  t.add_real("metrics.beta", m.beta, 0.0, 1.0, "");
  t.add_real("metrics.horizon_alpha", m.horizon_alpha, 1e-3, 1.0, "");
  t.add_integer("select_features.levels", s.levels, 3, 50);
  t.add_integer("select_features.repeats", s.repeats, 2, 100);
  t.add_count("select_features.seed", s.seed, 0, 4294967295.0);
  return t;
}

void load_life_text(std::string_view text, const std::string& file, LifeConfig& life,
                    FailureDefinition& failure) {
  LifeConfig l;
  FailureDefinition f;
  Locations at;
  sim::load_yaml_text(text, file, life_field_table(l, f), &at);
  check_life_rules(l, at, file);
  life = l;
  failure = f;
}

void load_campaign_text(std::string_view text, const std::string& file, CampaignConfig& c,
                        SelectionConfig& selection) {
  CampaignConfig trial = c;
  SelectionConfig s = selection;
  Locations at;
  sim::load_yaml_text(text, file, campaign_field_table(trial, s), &at);
  check_campaign_rules(trial, at, file);
  c = trial;
  selection = s;
}

void apply_life_setting(LifeConfig& life, FailureDefinition& failure, std::string_view assignment,
                        std::string_view source) {
  LifeConfig l = life;
  FailureDefinition f = failure;
  sim::apply_override(life_field_table(l, f), assignment, source);
  life = l;
  failure = f;
}

void apply_campaign_setting(CampaignConfig& c, SelectionConfig& selection,
                            std::string_view assignment, std::string_view source) {
  CampaignConfig trial = c;
  SelectionConfig s = selection;
  sim::apply_override(campaign_field_table(trial, s), assignment, source);
  c = trial;
  selection = s;
}

void check_life_settings(const LifeConfig& life, const FailureDefinition& failure,
                         std::string_view source) {
  LifeConfig l = life;
  FailureDefinition f = failure;
  sim::check_values(life_field_table(l, f), source);
  check_life_rules(life, {}, std::string(source));
}

void check_settings(const CampaignConfig& c, const SelectionConfig& selection,
                    std::string_view source) {
  CampaignConfig copy = c;
  SelectionConfig sel_copy = selection;
  sim::check_values(campaign_field_table(copy, sel_copy), source);
  sim::check_values(life_field_table(copy.life, copy.failure), source);
  sim::check_values(sim::engine_field_table(copy.engine), source);
  sim::check_bit_config(c.bit, source);
  const std::string src(source);
  check_campaign_rules(c, {}, src);
  check_life_rules(c.life, {}, src);
}

void apply_setting(CampaignConfig& c, SelectionConfig& selection, std::string_view text) {
  constexpr std::string_view kSource = "--setting";
  const auto [file, assignment] = sim::split_setting(text, kSource);
  if (file == "campaign") {
    apply_campaign_setting(c, selection, assignment, kSource);
  } else if (file == "life") {
    apply_life_setting(c.life, c.failure, assignment, kSource);
  } else if (file == "bit") {
    sim::apply_bit_setting(c.bit, assignment, kSource);
  } else if (file == "engine") {
    sim::apply_engine_setting(c.engine, assignment, kSource);
  } else {
    throw sim::ConfigError(std::string(kSource), 0, 0, "",
                           "unknown settings file '" + file +
                               "' (one of: campaign, life, bit, engine)");
  }
}

void load_life_file(const std::string& path, LifeConfig& life, FailureDefinition& failure) {
  std::string file;
  const std::string text = text_of(path, kLifeFile, file);
  load_life_text(text, file, life, failure);
}

CampaignConfig load_campaign_config(const CampaignFiles& files, SelectionConfig* selection) {
  CampaignConfig c;
  SelectionConfig s;
  std::string file;
  std::string text = text_of(files.campaign, kCampaignFile, file);
  load_campaign_text(text, file, c, s);
  load_life_file(files.life, c.life, c.failure);
  c.bit = files.bit.empty() ? sim::load_builtin_bit_config() : sim::load_bit_config_file(files.bit);
  c.engine = files.engine.empty() ? sim::load_builtin_engine_settings()
                                  : sim::load_engine_settings_file(files.engine);
  if (selection != nullptr) *selection = s;
  return c;
}

}  // namespace ehsa::campaign
