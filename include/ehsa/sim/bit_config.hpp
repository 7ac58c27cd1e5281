#pragma once
// The leakage BIT stimulus's settings (sim::BitConfig) from YAML: config/bit.yaml, embedded in
// the binaries as <builtin>/bit.yaml. The plant file's rules: every key known and present,
// typed, finite, inside its [min, max]; errors are ConfigError naming file:line:column: key.
// dp_levels_pa is a sequence of at least two levels, each checked like a key of its own
// ("dp_levels_pa[1]").
#include <string>
#include <string_view>

#include "ehsa/sim/bit.hpp"
#include "ehsa/sim/field_table.hpp"

namespace ehsa::sim {

// The table of the scalar keys, bound to `c` (which must outlive it); dp_levels_pa is not in
// it (a sequence: bit_level_field() checks one element).
FieldTable bit_field_table(BitConfig& c);
// The rules of one dp_levels_pa element, bound to `level`.
FieldTable bit_level_field(double& level);

// The rules of the file applied to `c` as it is (e.g. after command-line options), errors
// naming `source` and the key.
void check_bit_config(const BitConfig& c, std::string_view source);

// One "key=value" (the --param syntax) through the file's rules; dp_levels_pa takes a
// comma-separated list ("dp_levels_pa=12e6,8e6,4e6"). ConfigError ("<source>: key: message")
// on failure, `c` unchanged then.
void apply_bit_setting(BitConfig& c, std::string_view assignment, std::string_view source);

BitConfig load_bit_config_text(std::string_view text, const std::string& file);
BitConfig load_bit_config_file(const std::string& path);
BitConfig load_builtin_bit_config();

}  // namespace ehsa::sim
