#pragma once
// The project-wide validated configuration mechanism. A FieldTable binds dotted key paths
// ("servovalve.rated_current_a") to typed references with an inclusive valid range, a unit and a
// source tag. YAML files, --param overrides and the scenario files all go through the same
// table, so one rule set holds everywhere: every key known, every required key present, the
// right type, finite, inside [min, max]. Errors are ehsa::sim::ConfigError naming the key.
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace ehsa::sim {

enum class FieldKind { kReal, kInteger, kBool, kChoice, kText };

struct Field {
  std::string path;                      ///< dotted key path relative to the table's root
  FieldKind kind = FieldKind::kReal;
  double min = -std::numeric_limits<double>::infinity();  ///< inclusive (kReal, kInteger)
  double max = std::numeric_limits<double>::infinity();   ///< inclusive (kReal, kInteger)
  std::string unit;                      ///< e.g. "A", "m^3/(s Pa)"; "" for dimensionless
  std::string tag;                       ///< PHYSICS.md source tag S/R/E/D, "" if not physical
  bool required = true;                  ///< a missing required key is an error
  std::vector<std::string> choices;      ///< allowed names (kChoice)
  double* real = nullptr;                ///< bound value (kReal)
  int* integer = nullptr;                ///< bound value (kInteger), or else:
  std::function<void(long long)> store_integer;  ///< kInteger bound to another integer type
  std::function<long long()> load_integer;       ///< (add_count)
  bool* boolean = nullptr;               ///< bound value (kBool)
  std::string* text = nullptr;           ///< bound value (kText)
  std::function<std::size_t()> get_choice;      ///< index into choices (kChoice)
  std::function<void(std::size_t)> set_choice;  ///< store index into choices (kChoice)
};

// Where a value came from, for error messages. line/column 1-based, 0 = unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

class FieldTable {
 public:
  Field& add_real(std::string path, double& ref, double min, double max, std::string unit,
                  std::string tag = "");
  Field& add_integer(std::string path, int& ref, double min, double max, std::string unit = "",
                     std::string tag = "");
  // An integer key bound to an integer type other than int (std::size_t, std::uint32_t,
  // std::uint64_t, ...); [min, max] must lie inside the type's range.
  template <class T>
  Field& add_count(std::string path, T& ref, double min, double max, std::string unit = "") {
    static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>, "add_count: an integer");
    Field f;
    f.path = std::move(path);
    f.kind = FieldKind::kInteger;
    f.min = min;
    f.max = max;
    f.unit = std::move(unit);
    f.store_integer = [&ref](long long v) { ref = static_cast<T>(v); };
    f.load_integer = [&ref] { return static_cast<long long>(ref); };
    return add(std::move(f));
  }
  Field& add_bool(std::string path, bool& ref, std::string tag = "");
  Field& add_text(std::string path, std::string& ref);
  Field& add_choice(std::string path, std::vector<std::string> names,
                    std::function<std::size_t()> get, std::function<void(std::size_t)> set,
                    std::string tag = "");

  const Field* find(std::string_view path) const;
  // True when some field's path starts with `prefix` followed by '.' (a YAML sub-mapping).
  bool is_section(std::string_view prefix) const;
  const std::vector<Field>& fields() const noexcept { return fields_; }
  std::vector<std::string> paths() const;

 private:
  Field& add(Field f);
  std::vector<Field> fields_;
};

// Parse `text` as the value of `field` (type, finiteness, range) and store it through the
// binding. `quoted` marks a YAML quoted scalar, which is a string and never a number or bool.
// `display_path` is the key path printed in errors (defaults to field.path).
// Throws ConfigError at `where`.
void assign_field(const Field& field, std::string_view text, bool quoted,
                  const SourceLocation& where, std::string_view display_path = {});

// Load a whole YAML document (root: a mapping) into `table`: empty or non-text input, YAML
// syntax errors, unknown / duplicate / missing keys, wrong types, non-finite or out-of-range
// values all throw ConfigError naming `file`, the line and the key path.
// If `value_at` is given it receives where each value was written, by key path (for the
// caller's cross-field checks to name the right line).
void load_yaml_text(std::string_view text, const std::string& file, const FieldTable& table,
                    std::map<std::string, SourceLocation>* value_at = nullptr);

// A cross-field rule of a settings file: when !ok, ConfigError naming `key` and `rule` at the
// line where `key` was written (`at`, from load_yaml_text's value_at; line 0 when it is not
// there, e.g. after a --setting, whose `file` is the option).
void require_rule(bool ok, const std::map<std::string, SourceLocation>& at, const std::string& file,
                  const std::string& key, const std::string& rule);

// Apply one "key=value" assignment (the --param syntax) through `table`. Unknown key, bad
// syntax, wrong type or range -> ConfigError whose file is `source` and key is the key.
void apply_override(const FieldTable& table, std::string_view assignment,
                    std::string_view source = "--param");

// Checks the values the table's bindings hold now against its rules (finite, inside
// [min, max], a known choice), as if each had been written at `source`: for settings changed
// after loading (command-line options). ConfigError (file `source`, the key) at the first bad
// value.
void check_values(const FieldTable& table, std::string_view source);

// "file:key=value" (the --setting syntax of the apps) split into {"file", "key=value"}; the
// file name without its .yaml. ConfigError (file `source`) when there is no "name:" before the
// key.
std::pair<std::string, std::string> split_setting(std::string_view text,
                                                  std::string_view source);

// The closest known key to `unknown` by edit distance, or "" if none is plausibly meant.
std::string suggest_key(std::string_view unknown, const std::vector<std::string>& known);

// Current value of a field as text: reals in the shortest %g form that reads back to the same
// double (exact round trip), ints, true/false,
// choice names, strings as they are.
std::string field_value_text(const Field& field);

// Reals as written to CSV and reports: %.9g, fixed so output is byte-reproducible.
std::string format_real(double value);

}  // namespace ehsa::sim
