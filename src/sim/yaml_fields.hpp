#pragma once
// Internal: the YAML side of the FieldTable mechanism (yaml-cpp stays out of public headers).
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "ehsa/sim/field_table.hpp"

namespace ehsa::sim::detail {

// 1-based location of a node (yaml-cpp marks are 0-based); {file, 0, 0} for a null mark.
SourceLocation location_of(const YAML::Node& node, const std::string& file);

// Parse a document whose root must be a mapping. Empty text, non-text bytes, yaml-cpp parse
// errors and a non-mapping root all become ConfigError with the line where known.
YAML::Node parse_mapping_document(std::string_view text, const std::string& file);

// Load `map` through `table`: unknown keys (with a did-you-mean), duplicate keys, wrong node
// kinds, bad values and missing required keys are ConfigError. Keys listed in `skip` (table-
// relative paths) are left for the caller. Errors print `display_prefix` + path as the key.
// If `value_at` is given it receives the location of every assigned value, by table path.
void load_mapping(const YAML::Node& map, const FieldTable& table, const std::string& file,
                  const std::string& display_prefix = "",
                  const std::vector<std::string>& skip = {},
                  std::map<std::string, SourceLocation>* value_at = nullptr);

// "a sequence", "a mapping", "a scalar", "null": for messages.
const char* node_kind_name(const YAML::Node& node);

// The text of a scalar that must be a non-empty plain string, else ConfigError.
std::string require_scalar(const YAML::Node& node, const std::string& file,
                           const std::string& key_path);

}  // namespace ehsa::sim::detail
