#include "ehsa/sim/params_config.hpp"

#include <map>
#include <type_traits>

#include "ehsa/plant/errors.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/embedded.hpp"
#include "ehsa/sim/scenario_config.hpp"
#include "yaml_fields.hpp"

namespace ehsa::sim {

namespace {

std::string unit_of(const plant::ParamInfo& info) {
  const std::string u = info.unit != nullptr ? info.unit : "";
  return u == "-" ? std::string() : u;
}

// The plant's cross-field rules, reported where the offending key was written.
void validate_at(const plant::EhsaParams& p, const std::string& file,
                 const std::map<std::string, SourceLocation>& value_at) {
  try {
    plant::validate(p);
  } catch (const plant::ParameterError& e) {
    const auto it = value_at.find(e.path());
    const SourceLocation at = it != value_at.end() ? it->second : SourceLocation{file, 0, 0};
    throw ConfigError(file, at.line, at.column, e.path(), e.what());
  }
}

}  // namespace

FieldTable param_table(plant::EhsaParams& p) {
  FieldTable t;
  plant::visit_params(p, [&t](std::string_view path, auto& field, const plant::ParamInfo& info) {
    using F = std::decay_t<decltype(field)>;
    const std::string key(path);
    const std::string tag = info.tag != nullptr ? info.tag : "";
    if constexpr (std::is_same_v<F, double>) {
      t.add_real(key, field, info.min, info.max, unit_of(info), tag);
    } else if constexpr (std::is_same_v<F, int>) {
      t.add_integer(key, field, info.min, info.max, unit_of(info), tag);
    } else if constexpr (std::is_same_v<F, bool>) {
      t.add_bool(key, field, tag);
    } else {
      static_assert(std::is_same_v<F, plant::ParamEnum>, "visit_params field type not handled");
      std::vector<std::string> names(field.names, field.names + field.count);
      int* value = &field.value;
      t.add_choice(
          key, std::move(names), [value] { return static_cast<std::size_t>(*value); },
          [value](std::size_t i) { *value = static_cast<int>(i); }, tag);
    }
  });
  return t;
}

plant::EhsaParams load_params_text(std::string_view text, const std::string& file) {
  plant::EhsaParams p;
  const FieldTable table = param_table(p);
  std::map<std::string, SourceLocation> value_at;
  detail::load_mapping(detail::parse_mapping_document(text, file), table, file, "", {}, &value_at);
  validate_at(p, file, value_at);
  return p;
}

plant::EhsaParams load_params_file(const std::string& path) {
  return load_params_text(read_text_file(path), path);
}

plant::EhsaParams load_builtin_params() {
  return load_params_text(embedded_file("ehsa_reference.yaml"),
                          std::string(kBuiltinPrefix) + "ehsa_reference.yaml");
}

void apply_param_override(plant::EhsaParams& p, std::string_view assignment) {
  plant::EhsaParams trial = p;
  apply_override(param_table(trial), assignment, "--param");
  validate_at(trial, "--param", {});
  p = trial;
}

void apply_param_overrides(plant::EhsaParams& p, const std::vector<std::string>& assignments) {
  plant::EhsaParams trial = p;
  for (const std::string& a : assignments) apply_param_override(trial, a);
  p = trial;
}

std::vector<std::pair<std::string, std::string>> param_values(const plant::EhsaParams& p) {
  plant::EhsaParams copy = p;
  const FieldTable table = param_table(copy);
  std::vector<std::pair<std::string, std::string>> out;
  out.reserve(table.fields().size());
  for (const Field& f : table.fields()) out.emplace_back(f.path, field_value_text(f));
  return out;
}

}  // namespace ehsa::sim
