#pragma once
// Internal: loading one settings document (config/bit.yaml, engine.yaml, ...) through its
// field table, with the sequences a table cannot hold left to the caller.
#include <string>
#include <string_view>
#include <vector>

#include "ehsa/sim/field_table.hpp"
#include "yaml_fields.hpp"

namespace ehsa::sim::detail {

// The document's root, after every key of `table` (and no other, but `sequences`) was loaded.
YAML::Node load_settings(std::string_view text, const std::string& file, const FieldTable& table,
                         const std::vector<std::string>& sequences = {});

// Elements of the sequence `key` of `root` through `element` (a one-field table bound to
// `value`), each appended to `out` after it passed; at least `min_count` of them.
void load_real_sequence(const YAML::Node& root, const std::string& key, const std::string& file,
                        std::size_t min_count, double& value, const FieldTable& element,
                        std::vector<double>& out);

}  // namespace ehsa::sim::detail
