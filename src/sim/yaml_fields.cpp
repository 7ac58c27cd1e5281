#include "yaml_fields.hpp"

#include <map>
#include <set>

#include "ehsa/sim/config_error.hpp"

namespace ehsa::sim::detail {

namespace {

// Reject what is not UTF-8 text before yaml-cpp sees it, so binary garbage gets a clear
// message with a line instead of whatever the parser makes of it.
void check_text(std::string_view text, const std::string& file) {
  int line = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      ++i;
      continue;
    }
    if (c < 0x80) {
      if (c < 0x20 && c != '\t' && c != '\r') {
        throw ConfigError(file, line, 0, "",
                          "not a text file (control byte " + std::to_string(c) + ")");
      }
      ++i;
      continue;
    }
    std::size_t n = 0;
    if ((c & 0xE0u) == 0xC0u) {
      n = 1;
    } else if ((c & 0xF0u) == 0xE0u) {
      n = 2;
    } else if ((c & 0xF8u) == 0xF0u) {
      n = 3;
    } else {
      throw ConfigError(file, line, 0, "", "not a text file (invalid UTF-8)");
    }
    if (i + n >= text.size()) {
      throw ConfigError(file, line, 0, "", "not a text file (truncated UTF-8)");
    }
    for (std::size_t k = 1; k <= n; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0u) != 0x80u) {
        throw ConfigError(file, line, 0, "", "not a text file (invalid UTF-8)");
      }
    }
    i += n + 1;
  }
}

struct Walker {
  const FieldTable& table;
  const std::string& file;
  const std::string& display_prefix;
  const std::vector<std::string>& skip;
  std::map<std::string, SourceLocation> assigned;  // table path -> value location
  std::map<std::string, SourceLocation> sections;  // table-relative section path -> location

  [[noreturn]] void fail(const SourceLocation& at, const std::string& path,
                         const std::string& msg) const {
    throw ConfigError(at.file, at.line, at.column, display_prefix + path, msg);
  }

  // Known child keys directly under `prefix` ("" or "a.b."), as full relative paths.
  std::vector<std::string> children_of(const std::string& prefix) const {
    std::set<std::string> out;
    for (const Field& f : table.fields()) {
      if (f.path.compare(0, prefix.size(), prefix) != 0) continue;
      const auto dot = f.path.find('.', prefix.size());
      out.insert(f.path.substr(0, dot));
    }
    return {out.begin(), out.end()};
  }

  void walk(const YAML::Node& map, const std::string& prefix) {
    std::map<std::string, int> seen;  // key -> line, to report duplicates
    for (const auto& kv : map) {
      const SourceLocation key_at = location_of(kv.first, file);
      if (!kv.first.IsScalar()) fail(key_at, prefix, "mapping keys must be plain names");
      const std::string name = kv.first.Scalar();
      const std::string path = prefix + name;
      const auto dup = seen.find(name);
      if (dup != seen.end()) {
        fail(key_at, path, "duplicate key (first given at line " + std::to_string(dup->second) + ")");
      }
      seen.emplace(name, key_at.line);
      bool skipped = false;
      for (const std::string& s : skip) skipped = skipped || s == path;
      if (skipped) continue;

      const YAML::Node& value = kv.second;
      if (const Field* f = table.find(path)) {
        const SourceLocation at = value.IsNull() ? key_at : location_of(value, file);
        if (value.IsNull()) fail(at, path, "missing value");
        if (!value.IsScalar()) {
          fail(at, path, std::string("expected a single value, got ") + node_kind_name(value));
        }
        // A dotted key ("a.b: 1") reaches the same path as the nested form: one of each is
        // still a duplicate.
        const auto before = assigned.find(path);
        if (before != assigned.end()) {
          fail(key_at, path,
               "duplicate key (first given at line " + std::to_string(before->second.line) + ")");
        }
        assign_field(*f, value.Scalar(), value.Tag() == "!", at, display_prefix + path);
        assigned[path] = at;
      } else if (table.is_section(path)) {
        if (!value.IsMap()) {
          fail(value.IsNull() ? key_at : location_of(value, file), path,
               std::string("expected a mapping (section '") + name + "'), got " +
                   node_kind_name(value));
        }
        sections[path] = location_of(value, file);
        walk(value, path + ".");
      } else {
        std::string msg = "unknown key";
        std::string near = suggest_key(path, children_of(prefix));
        if (near.empty()) near = suggest_key(path, table.paths());
        if (!near.empty()) msg += " (did you mean '" + display_prefix + near + "'?)";
        fail(key_at, path, msg);
      }
    }
  }

  void check_missing(const SourceLocation& root_at) const {
    for (const Field& f : table.fields()) {
      if (!f.required || assigned.count(f.path) != 0) continue;
      // Report at the deepest mapping that exists on the way to the key.
      SourceLocation at = root_at;
      std::string where = "top-level mapping";
      for (auto dot = f.path.find('.'); dot != std::string::npos; dot = f.path.find('.', dot + 1)) {
        const auto it = sections.find(f.path.substr(0, dot));
        if (it == sections.end()) break;
        at = it->second;
        where = "mapping '" + display_prefix + it->first + "'";
      }
      std::string msg = "missing key (required in the " + where;
      if (at.line > 0) msg += " at line " + std::to_string(at.line);
      msg += ")";
      fail(at, f.path, msg);
    }
  }
};

}  // namespace

SourceLocation location_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark m = node.Mark();
  if (m.is_null() || m.line < 0) return SourceLocation{file, 0, 0};
  return SourceLocation{file, m.line + 1, m.column + 1};
}

const char* node_kind_name(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Undefined:
      break;
  }
  return "an undefined node";
}

YAML::Node parse_mapping_document(std::string_view text, const std::string& file) {
  check_text(text, file);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    // yaml-cpp's what() repeats the position; msg is the bare reason.
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    const int col = e.mark.is_null() ? 0 : e.mark.column + 1;
    throw ConfigError(file, line, col, "", "YAML syntax error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) {
    throw ConfigError(file, 0, 0, "", "file is empty (expected a mapping of keys)");
  }
  if (!root.IsMap()) {
    const SourceLocation at = location_of(root, file);
    throw ConfigError(file, at.line, at.column, "",
                      std::string("expected a mapping of keys at the top level, got ") +
                          node_kind_name(root));
  }
  return root;
}

void load_mapping(const YAML::Node& map, const FieldTable& table, const std::string& file,
                  const std::string& display_prefix, const std::vector<std::string>& skip,
                  std::map<std::string, SourceLocation>* value_at) {
  Walker w{table, file, display_prefix, skip, {}, {}};
  w.walk(map, "");
  w.check_missing(location_of(map, file));
  if (value_at != nullptr) *value_at = std::move(w.assigned);
}

std::string require_scalar(const YAML::Node& node, const std::string& file,
                           const std::string& key_path) {
  const SourceLocation at = location_of(node, file);
  if (!node.IsDefined() || node.IsNull()) {
    throw ConfigError(file, at.line, at.column, key_path, "missing value");
  }
  if (!node.IsScalar()) {
    throw ConfigError(file, at.line, at.column, key_path,
                      std::string("expected a name, got ") + node_kind_name(node));
  }
  return node.Scalar();
}

}  // namespace ehsa::sim::detail

namespace ehsa::sim {

void load_yaml_text(std::string_view text, const std::string& file, const FieldTable& table,
                    std::map<std::string, SourceLocation>* value_at) {
  detail::load_mapping(detail::parse_mapping_document(text, file), table, file, "", {}, value_at);
}

}  // namespace ehsa::sim
