#include "settings_yaml.hpp"

#include "ehsa/sim/config_error.hpp"

namespace ehsa::sim::detail {

YAML::Node load_settings(std::string_view text, const std::string& file, const FieldTable& table,
                         const std::vector<std::string>& sequences) {
  YAML::Node root = parse_mapping_document(text, file);
  load_mapping(root, table, file, "", sequences);
  return root;
}

void load_real_sequence(const YAML::Node& root, const std::string& key, const std::string& file,
                        std::size_t min_count, double& value, const FieldTable& element,
                        std::vector<double>& out) {
  const YAML::Node list = root[key];
  if (!list.IsDefined()) {
    const SourceLocation at = location_of(root, file);
    throw ConfigError(file, at.line, at.column, key,
                      "missing key (required in the top-level mapping at line " +
                          std::to_string(at.line) + ")");
  }
  const SourceLocation list_at = location_of(list, file);
  if (!list.IsSequence()) {
    throw ConfigError(file, list_at.line, list_at.column, key,
                      std::string("expected a sequence, got ") + node_kind_name(list));
  }
  if (list.size() < min_count) {
    throw ConfigError(file, list_at.line, list_at.column, key,
                      "expected at least " + std::to_string(min_count) + " values, got " +
                          std::to_string(list.size()));
  }
  out.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string path = key + "[" + std::to_string(i) + "]";
    const SourceLocation at = location_of(n, file);
    if (!n.IsScalar()) {
      throw ConfigError(file, at.line, at.column, path,
                        std::string("expected a single value, got ") + node_kind_name(n));
    }
    assign_field(element.fields().front(), n.Scalar(), n.Tag() == "!", at, path);
    out.push_back(value);
  }
}

}  // namespace ehsa::sim::detail
