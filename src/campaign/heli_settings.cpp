#include "ehsa/campaign/heli_settings.hpp"

#include <map>

#include "ehsa/engine/capacity.hpp"
#include "ehsa/sim/embedded.hpp"
#include "ehsa/sim/scenario_config.hpp"

namespace ehsa::campaign {

namespace {

constexpr const char* kHeliCampaignFile = "heli_campaign.yaml";

using Locations = std::map<std::string, sim::SourceLocation>;

void check_rules(const HeliCampaignConfig& c, const Locations& at, const std::string& file) {
  const auto require = [&](bool ok, const std::string& key, const std::string& rule) {
    sim::require_rule(ok, at, file, key, rule);
  };
  require(c.hazard_c_lower <= c.c_eol, "failure.hazard_c_lower", "must be <= failure.c_eol");
  require(c.hazard_c_upper >= c.c_eol, "failure.hazard_c_upper", "must be >= failure.c_eol");
  require(c.settle_s < c.window_s, "windows.settle_s", "must be < windows.window_s");
  require(c.growth_form != prognosis::GrowthForm::kShape, "prognosis.growth_form",
          "shape is the EHSA's leakage model; the filter chains run clogging, exponential, power_law or linear");
  require(c.degraded_histories + c.healthy_histories > 0, "histories.healthy",
          "the campaign needs at least one history (degraded + healthy > 0)");
}

}  // namespace

sim::FieldTable heli_campaign_field_table(HeliCampaignConfig& c) {
  sim::FieldTable t;
  t.add_integer("histories.degraded", c.degraded_histories, 0, 1000);
  t.add_integer("histories.healthy", c.healthy_histories, 0, 1000);
  t.add_count("histories.seed", c.seed, 0, 4294967295.0);
  t.add_integer("histories.accelerated_every", c.accelerated_every, 0, 1000);
  t.add_real("histories.acceleration", c.acceleration, 1.0, 1000.0, "", "E");
  t.add_real("histories.max_fh", c.max_fh, 1e-3, 1e5, "FH");
  t.add_real("histories.healthy_fh", c.healthy_fh, 1e-3, 1e5, "FH");
  t.add_real("histories.pump_wear_log_sd", c.pump_wear_log_sd, 0.0, 2.0, "", "E");
  t.add_real("histories.capacity_spread", c.capacity_spread, 0.0, 0.89, "", "E");
  t.add_real("histories.seal_wear_rel_sd", c.seal_wear_rel_sd, 0.0, 2.0, "", "E");
  t.add_real("failure.c_eol", c.c_eol, 0.01, 0.99, "", "E");
  t.add_real("failure.hazard_c_lower", c.hazard_c_lower, 0.01, 0.99, "", "D");
  t.add_real("failure.hazard_c_upper", c.hazard_c_upper, 0.01, 0.99, "", "D");
  t.add_real("windows.window_s", c.window_s, 0.5, 600.0, "s", "E");
  t.add_real("windows.settle_s", c.settle_s, 0.0, 600.0, "s", "E");
  t.add_integer("windows.baseline_windows", c.baseline_windows, 2, 1000, "", "S");
  t.add_integer("windows.segment", c.window_segment, -1, 2);
  t.add_real("windows.broadband_scale", c.broadband_scale, 0.0, 10.0, "");
  t.add_real("features.min_flow_m3_s", c.min_flow_m3_s, 0.0, 1e-2, "m^3/s", "E");
  t.add_bool("features.turbulent_correction", c.turbulent_correction);
  t.add_bool("features.fluid_laws", c.fluid_laws);
  t.add_bool("features.tare_temperature", c.tare_temperature);
  t.add_real("detector.min_relative_sd_01", c.detector_min_relative_sd[0], 0.0, 1.0, "");
  t.add_real("detector.min_relative_sd_02", c.detector_min_relative_sd[1], 0.0, 1.0, "");
  // In GrowthForm's order (the engine file's names).
  t.add_choice(
      "prognosis.growth_form", {"exponential", "power_law", "linear", "shape", "clogging"},
      [&c] { return static_cast<std::size_t>(c.growth_form); },
      [&c](std::size_t i) { c.growth_form = static_cast<prognosis::GrowthForm>(i); });
  t.add_count("prognosis.particles", c.particles, 10, static_cast<double>(engine::kMaxParticles));
  t.add_real("prognosis.growth_rate_prior_sd", c.growth_rate_prior_sd, 1e-9, 10.0, "1/h", "E");
  t.add_real("prognosis.growth_noise_sd_per_sqrt_h", c.growth_noise_sd_per_sqrt_h, 0.0, 10.0, "1/h per sqrt(h)", "E");
  t.add_real("prognosis.measurement_sd_relative", c.measurement_sd_relative, 0.0, 10.0, "", "E");
  t.add_real("prognosis.prediction_dt_h", c.prediction_dt_h, 1e-3, 1e4, "h");
  t.add_count("prognosis.horizon_steps", c.horizon_steps, 1, static_cast<double>(engine::kMaxHorizonSteps));
  t.add_real("metrics.alpha_lambda_alpha", c.metrics.alpha_lambda_alpha, 1e-3, 1.0, "");
  t.add_real("metrics.lambda", c.metrics.lambda, 0.0, 1.0, "");
  t.add_real("metrics.beta", c.metrics.beta, 1e-3, 1.0, "");
  t.add_real("metrics.horizon_alpha", c.metrics.horizon_alpha, 1e-3, 1.0, "");
  return t;
}

void load_heli_campaign_text(std::string_view text, const std::string& file, HeliCampaignConfig& c) {
  HeliCampaignConfig trial = c;
  Locations at;
  sim::load_yaml_text(text, file, heli_campaign_field_table(trial), &at);
  check_rules(trial, at, file);
  c = trial;
}

HeliCampaignConfig load_heli_campaign_settings(const std::string& path) {
  HeliCampaignConfig c;
  if (path.empty()) {
    load_heli_campaign_text(sim::embedded_file(kHeliCampaignFile), std::string(sim::kBuiltinPrefix) + kHeliCampaignFile, c);
  } else {
    load_heli_campaign_text(sim::read_text_file(path), path, c);
  }
  return c;
}

void apply_heli_campaign_setting(HeliCampaignConfig& c, std::string_view assignment, std::string_view source) {
  HeliCampaignConfig trial = c;
  sim::apply_override(heli_campaign_field_table(trial), assignment, source);
  check_rules(trial, {}, std::string(source));
  c = trial;
}

void check_heli_campaign_settings(const HeliCampaignConfig& c, std::string_view source) {
  HeliCampaignConfig copy = c;
  sim::check_values(heli_campaign_field_table(copy), source);
  check_rules(c, {}, std::string(source));
}

}  // namespace ehsa::campaign
