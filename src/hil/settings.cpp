#include "ehsa/hil/settings.hpp"

#include <map>

#include "ehsa/sim/bit_config.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/embedded.hpp"
#include "ehsa/sim/engine_config.hpp"
#include "ehsa/sim/scenario_config.hpp"

namespace ehsa::hil {

namespace {
constexpr const char* kLifeFile = "hil.yaml";

// healthy_flights < flights, at healthy_flights' line when `at` knows it.
void check_rules(const LifeConfig& c, const std::map<std::string, sim::SourceLocation>& at,
                 const std::string& file) {
  sim::require_rule(c.healthy_flights < c.flights, at, file, "healthy_flights",
                    "must be below flights (" + std::to_string(c.flights) + ")");
}
}  // namespace

sim::FieldTable life_field_table(LifeConfig& c) {
  sim::FieldTable t;
  t.add_count("flights", c.flights, 2, 100000);
  t.add_count("healthy_flights", c.healthy_flights, 0, 100000);
  t.add_real("flight_h", c.flight_h, 1e-3, 1000.0, "h");
  t.add_real("k1_end_m3_s_pa", c.k1_end_m3_s_pa, 1e-18, 1e-10, "m^3/(s Pa)");
  t.add_real("idle_s", c.idle_s, 1e-3, 600.0, "s");
  t.add_real("oil_temp_k", c.oil_temp_k, 200.0, 450.0, "K");
  t.add_real("supply_pa", c.supply_pa, 1e5, 50e6, "Pa");
  t.add_count("seed", c.seed, 0, 4294967295.0);
  t.add_integer("threshold_samples", c.threshold_samples, 3, 100000);
  return t;
}

void load_life_text(std::string_view text, const std::string& file, LifeConfig& c) {
  LifeConfig trial = c;
  std::map<std::string, sim::SourceLocation> at;
  sim::load_yaml_text(text, file, life_field_table(trial), &at);
  check_rules(trial, at, file);
  c = trial;
}

void apply_life_setting(LifeConfig& c, std::string_view assignment, std::string_view source) {
  LifeConfig trial = c;
  sim::apply_override(life_field_table(trial), assignment, source);
  c = trial;
}

void check_settings(const LifeConfig& c, std::string_view source) {
  LifeConfig copy = c;
  sim::check_values(life_field_table(copy), source);
  sim::check_values(sim::engine_field_table(copy.engine), source);
  sim::check_bit_config(c.bit, source);
  check_rules(c, {}, std::string(source));
}

void apply_setting(LifeConfig& c, std::string_view text) {
  constexpr std::string_view kSource = "--setting";
  const auto [file, assignment] = sim::split_setting(text, kSource);
  if (file == "hil") {
    apply_life_setting(c, assignment, kSource);
  } else if (file == "bit") {
    sim::apply_bit_setting(c.bit, assignment, kSource);
  } else if (file == "engine") {
    sim::apply_engine_setting(c.engine, assignment, kSource);
  } else {
    throw sim::ConfigError(std::string(kSource), 0, 0, "",
                           "unknown settings file '" + file + "' (one of: hil, bit, engine, life)");
  }
}

LifeConfig load_life_config(const HilFiles& files) {
  LifeConfig c;
  if (files.life.empty()) {
    load_life_text(sim::embedded_file(kLifeFile), std::string(sim::kBuiltinPrefix) + kLifeFile, c);
  } else {
    load_life_text(sim::read_text_file(files.life), files.life, c);
  }
  c.bit = files.bit.empty() ? sim::load_builtin_bit_config() : sim::load_bit_config_file(files.bit);
  c.engine = files.engine.empty() ? sim::load_builtin_engine_settings()
                                  : sim::load_engine_settings_file(files.engine);
  return c;
}

}  // namespace ehsa::hil
