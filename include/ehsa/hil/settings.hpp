#pragma once
// The HIL life's settings from YAML: config/hil.yaml (embedded as <builtin>/hil.yaml) with the
// plant file's rules (every key known and present, typed, finite, inside [min, max];
// ConfigError naming file:line:column: key), together with config/bit.yaml and
// config/engine.yaml (ehsa/sim/bit_config.hpp, ehsa/sim/engine_config.hpp). An empty path
// means the built-in copy.
#include <string>
#include <string_view>

#include "ehsa/hil/life.hpp"
#include "ehsa/sim/field_table.hpp"

namespace ehsa::hil {

// The table of hil.yaml, bound to `c` (which must outlive it): the life's schedule and BIT
// conditions; not the BIT and engine settings (their own files) nor the healthy and failure
// leakage (the plant's and the failure definition's).
sim::FieldTable life_field_table(LifeConfig& c);

// hil.yaml's keys into `c` (the other fields unchanged); healthy_flights >= flights is
// reported at healthy_flights' line.
void load_life_text(std::string_view text, const std::string& file, LifeConfig& c);

// One "key=value" of hil.yaml (the --param syntax) through its table (the cross-field rule:
// check_settings, once all keys are set); ConfigError ("<source>: key: message") on failure,
// `c` unchanged then.
void apply_life_setting(LifeConfig& c, std::string_view assignment, std::string_view source);

// Every rule of hil.yaml, bit.yaml and engine.yaml on `c` as it is (e.g. after --setting and
// the command-line options); ConfigError naming `source` and the key.
void check_settings(const LifeConfig& c, std::string_view source);

// "file:key=value" with file hil, bit or engine (the --setting option of ehsa-hil; its
// "life:" keys are the campaign's life.yaml, applied by the app). ConfigError
// ("--setting: key: message") on failure.
void apply_setting(LifeConfig& c, std::string_view text);

struct HilFiles {
  std::string life;    ///< hil.yaml ("" = built in)
  std::string bit;     ///< bit.yaml
  std::string engine;  ///< engine.yaml
};

// The three files into one LifeConfig; k1_healthy_m3_s_pa and k1_failure_m3_s_pa stay 0 for
// the caller to set.
LifeConfig load_life_config(const HilFiles& files);

}  // namespace ehsa::hil
