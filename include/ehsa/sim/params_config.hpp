#pragma once
// EhsaParams from YAML and --param overrides, through the plant's one field table
// (ehsa::plant::visit_params): every key must be a known path, every path must be present,
// values typed, finite and inside the table's [min, max]; then the plant's cross-field
// validate() runs and its ParameterError comes back as a ConfigError at the key's line.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ehsa/plant/ehsa/params.hpp"
#include "ehsa/sim/field_table.hpp"

namespace ehsa::sim {

// A FieldTable bound to the fields of `p` (p must outlive the table). Units "-" of the plant
// table are shown as dimensionless.
FieldTable param_table(plant::EhsaParams& p);

plant::EhsaParams load_params_text(std::string_view text, const std::string& file);
plant::EhsaParams load_params_file(const std::string& path);
// The copy of config/ehsa_reference.yaml compiled into the binary
// ("<builtin>/ehsa_reference.yaml" in messages).
plant::EhsaParams load_builtin_params();

// One "key=value" (the --param syntax), then the plant's cross-field validation.
// ConfigError ("--param: key: message") on any failure; `p` is unchanged then.
void apply_param_override(plant::EhsaParams& p, std::string_view assignment);
void apply_param_overrides(plant::EhsaParams& p, const std::vector<std::string>& assignments);

// Every (path, value text) of `p` in table order; reals in their shortest exact round-trip
// text, so two parameter sets are equal exactly when these lists are.
std::vector<std::pair<std::string, std::string>> param_values(const plant::EhsaParams& p);

// `p` as a complete parameter YAML in the layout of config/ehsa_reference.yaml: nested
// sections in table order, each value in the shortest text that reads back to the same double,
// and a comment per key. Comments (and the leading comment block) are taken from
// `previous_text` where it has the key, so hand-written sources survive; the "valid [min, max]"
// part is always regenerated from the table, and a key new to the table gets "[tag] (unit)".
// load_params_text(params_to_yaml(p)) == p exactly.
// Used by `ehsa-sim --write-params` (regen-reference-config keeps config/ in step with the plant).
std::string params_to_yaml(const plant::EhsaParams& p, std::string_view previous_text = {});

}  // namespace ehsa::sim
