#include "ehsa/sim/bit_config.hpp"

#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/embedded.hpp"
#include "ehsa/sim/scenario_config.hpp"
#include "settings_yaml.hpp"

namespace ehsa::sim {

namespace {
constexpr const char* kBitFile = "bit.yaml";
constexpr double kMaxPhaseS = 60.0;  // any BIT phase: a minute is already a very long BIT
}  // namespace

FieldTable bit_field_table(BitConfig& c) {
  FieldTable t;
  t.add_real("approach_s", c.approach_s, 1e-3, kMaxPhaseS, "s");
  // Within the reference stroke (+/- 25 mm) with room for a longer actuator.
  t.add_real("hold_position_m", c.hold_position_m, -0.1, 0.1, "m");
  t.add_real("dwell_s", c.dwell_s, 0.0, kMaxPhaseS, "s");
  t.add_real("level_s", c.level_s, 1e-3, kMaxPhaseS, "s");
  t.add_real("settle_fraction", c.settle_fraction, 0.0, 0.99, "");
  t.add_real("pi_ki_a_per_pa_s", c.pi_ki_a_per_pa_s, 1e-15, 1e-6, "A/(Pa s)");
  t.add_real("pi_kp_a_per_pa", c.pi_kp_a_per_pa, 0.0, 1e-8, "A/Pa");
  t.add_real("return_s", c.return_s, 1e-3, kMaxPhaseS, "s");
  t.add_real("min_oil_temp_k", c.min_oil_temp_k, 200.0, 450.0, "K");
  return t;
}

FieldTable bit_level_field(double& level) {
  FieldTable t;
  // Up to twice the 20.7 MPa reference supply: a level of 12 written in MPa fails.
  t.add_real("dp_levels_pa", level, 1e5, 50e6, "Pa");
  return t;
}

void check_bit_config(const BitConfig& c, std::string_view source) {
  BitConfig copy = c;
  check_values(bit_field_table(copy), source);
  const std::string src(source);
  if (c.dp_levels_pa.size() < 2) {
    throw ConfigError(src, 0, 0, "dp_levels_pa",
                      "expected at least 2 values, got " + std::to_string(c.dp_levels_pa.size()));
  }
  for (std::size_t i = 0; i < c.dp_levels_pa.size(); ++i) {
    double level = c.dp_levels_pa[i];
    const FieldTable t = bit_level_field(level);
    assign_field(t.fields().front(), field_value_text(t.fields().front()), false,
                 SourceLocation{src, 0, 0}, "dp_levels_pa[" + std::to_string(i) + "]");
  }
}

void apply_bit_setting(BitConfig& c, std::string_view assignment, std::string_view source) {
  BitConfig trial = c;
  const auto eq = assignment.find('=');
  std::string key(assignment.substr(0, eq));
  key.erase(0, key.find_first_not_of(" \t"));
  key.erase(key.find_last_not_of(" \t") + 1);
  if (key == "dp_levels_pa" && eq != std::string_view::npos) {
    trial.dp_levels_pa.clear();
    const std::string_view list = assignment.substr(eq + 1);
    for (std::size_t b = 0; b <= list.size();) {
      auto e = list.find(',', b);
      if (e == std::string_view::npos) e = list.size();
      double level = 0.0;
      const FieldTable t = bit_level_field(level);
      assign_field(t.fields().front(), list.substr(b, e - b), false,
                   SourceLocation{std::string(source), 0, 0},
                   "dp_levels_pa[" + std::to_string(trial.dp_levels_pa.size()) + "]");
      trial.dp_levels_pa.push_back(level);
      b = e + 1;
    }
  } else {
    apply_override(bit_field_table(trial), assignment, source);
  }
  check_bit_config(trial, source);
  c = trial;
}

BitConfig load_bit_config_text(std::string_view text, const std::string& file) {
  BitConfig c;
  const YAML::Node root = detail::load_settings(text, file, bit_field_table(c), {"dp_levels_pa"});
  double level = 0.0;
  detail::load_real_sequence(root, "dp_levels_pa", file, 2, level, bit_level_field(level),
                             c.dp_levels_pa);
  return c;
}

BitConfig load_bit_config_file(const std::string& path) {
  return load_bit_config_text(read_text_file(path), path);
}

BitConfig load_builtin_bit_config() {
  return load_bit_config_text(embedded_file(kBitFile), std::string(kBuiltinPrefix) + kBitFile);
}

}  // namespace ehsa::sim
