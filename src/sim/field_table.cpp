#include "ehsa/sim/field_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <utility>

#include "ehsa/sim/config_error.hpp"

namespace ehsa::sim {

namespace {

std::string compose_what(const std::string& file, int line, int column, const std::string& key,
                         const std::string& message) {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s += ':' + std::to_string(line);
    if (column > 0) s += ':' + std::to_string(column);
  }
  s += ": ";
  if (!key.empty()) s += key + ": ";
  s += message;
  return s;
}

std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

// YAML 1.2 core-schema spellings of the non-finite floats, plus the C spellings that
// std::from_chars would accept: all of them are rejected with a "not finite" message.
bool is_non_finite_spelling(std::string_view t) {
  std::string s = lower(t);
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  return s == ".nan" || s == "nan" || s == ".inf" || s == "inf" || s == "infinity";
}

std::string with_unit(const Field& f, double v) {
  std::string s = format_real(v);
  if (!f.unit.empty()) s += " (" + f.unit + ")";
  return s;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += sep;
    s += v[i];
  }
  return s;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string_view leaf_of(std::string_view path) {
  const auto dot = path.rfind('.');
  return dot == std::string_view::npos ? path : path.substr(dot + 1);
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, int column, std::string key_path,
                         std::string message)
    : std::runtime_error(compose_what(file, line, column, key_path, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

std::string format_real(double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", value);
  return buf;
}

Field& FieldTable::add(Field f) {
  fields_.push_back(std::move(f));
  return fields_.back();
}

Field& FieldTable::add_real(std::string path, double& ref, double min, double max,
                            std::string unit, std::string tag) {
  Field f;
  f.path = std::move(path);
  f.kind = FieldKind::kReal;
  f.min = min;
  f.max = max;
  f.unit = std::move(unit);
  f.tag = std::move(tag);
  f.real = &ref;
  return add(std::move(f));
}

Field& FieldTable::add_integer(std::string path, int& ref, double min, double max,
                               std::string unit, std::string tag) {
  Field f;
  f.path = std::move(path);
  f.kind = FieldKind::kInteger;
  f.min = min;
  f.max = max;
  f.unit = std::move(unit);
  f.tag = std::move(tag);
  f.integer = &ref;
  return add(std::move(f));
}

Field& FieldTable::add_bool(std::string path, bool& ref, std::string tag) {
  Field f;
  f.path = std::move(path);
  f.kind = FieldKind::kBool;
  f.tag = std::move(tag);
  f.boolean = &ref;
  return add(std::move(f));
}

Field& FieldTable::add_text(std::string path, std::string& ref) {
  Field f;
  f.path = std::move(path);
  f.kind = FieldKind::kText;
  f.text = &ref;
  return add(std::move(f));
}

Field& FieldTable::add_choice(std::string path, std::vector<std::string> names,
                              std::function<std::size_t()> get,
                              std::function<void(std::size_t)> set, std::string tag) {
  Field f;
  f.path = std::move(path);
  f.kind = FieldKind::kChoice;
  f.choices = std::move(names);
  f.get_choice = std::move(get);
  f.set_choice = std::move(set);
  f.tag = std::move(tag);
  return add(std::move(f));
}

const Field* FieldTable::find(std::string_view path) const {
  for (const Field& f : fields_) {
    if (f.path == path) return &f;
  }
  return nullptr;
}

bool FieldTable::is_section(std::string_view prefix) const {
  for (const Field& f : fields_) {
    if (f.path.size() > prefix.size() && f.path.compare(0, prefix.size(), prefix) == 0 &&
        f.path[prefix.size()] == '.') {
      return true;
    }
  }
  return false;
}

std::vector<std::string> FieldTable::paths() const {
  std::vector<std::string> out;
  out.reserve(fields_.size());
  for (const Field& f : fields_) out.push_back(f.path);
  return out;
}

void assign_field(const Field& field, std::string_view raw, bool quoted,
                  const SourceLocation& where, std::string_view display_path) {
  const std::string key(display_path.empty() ? std::string_view(field.path) : display_path);
  const auto fail = [&](const std::string& msg) {
    throw ConfigError(where.file, where.line, where.column, key, msg);
  };
  const std::string_view text = quoted ? raw : trim(raw);
  const std::string shown = "'" + std::string(text) + "'";

  switch (field.kind) {
    case FieldKind::kReal:
    case FieldKind::kInteger: {
      const bool is_int = field.kind == FieldKind::kInteger;
      const char* expected = is_int ? "an integer" : "a number";
      if (quoted) fail(std::string("expected ") + expected + ", got the quoted string " + shown);
      if (text.empty()) fail(std::string("missing value (expected ") + expected + ")");
      if (is_non_finite_spelling(text)) fail("value " + std::string(text) + " is not finite");
      std::string_view t = text;
      // std::from_chars takes no leading '+'; YAML and users do write it.
      if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
      double v = 0.0;
      if (is_int) {
        long long n = 0;
        const auto r = std::from_chars(t.data(), t.data() + t.size(), n);
        if (r.ec == std::errc::result_out_of_range) fail("value " + shown + " is out of range");
        if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
          fail(std::string("expected ") + expected + ", got " + shown);
        }
        v = static_cast<double>(n);
      } else {
        const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
        if (r.ec == std::errc::result_out_of_range) {
          fail("value " + shown + " is out of the range of a double");
        }
        if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
          fail(std::string("expected ") + expected + ", got " + shown);
        }
        if (!std::isfinite(v)) fail("value " + std::string(text) + " is not finite");
      }
      if (v < field.min) {
        fail("value " + std::string(text) + " below minimum " + with_unit(field, field.min));
      }
      if (v > field.max) {
        fail("value " + std::string(text) + " above maximum " + with_unit(field, field.max));
      }
      if (is_int && field.integer == nullptr) {
        field.store_integer(static_cast<long long>(v));
      } else if (is_int) {
        *field.integer = static_cast<int>(v);
      } else {
        *field.real = v;
      }
      return;
    }
    case FieldKind::kBool: {
      if (!quoted && (text == "true" || text == "True" || text == "TRUE")) {
        *field.boolean = true;
        return;
      }
      if (!quoted && (text == "false" || text == "False" || text == "FALSE")) {
        *field.boolean = false;
        return;
      }
      fail("expected true or false, got " + shown);
      return;
    }
    case FieldKind::kChoice: {
      for (std::size_t i = 0; i < field.choices.size(); ++i) {
        if (field.choices[i] == text) {
          field.set_choice(i);
          return;
        }
      }
      std::string msg = "value " + shown + " is not one of: " + join(field.choices, ", ");
      const std::string near = suggest_key(text, field.choices);
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      fail(msg);
      return;
    }
    case FieldKind::kText:
      *field.text = std::string(text);
      return;
  }
}

void require_rule(bool ok, const std::map<std::string, SourceLocation>& at, const std::string& file,
                  const std::string& key, const std::string& rule) {
  if (ok) return;
  const auto it = at.find(key);
  const SourceLocation where = it != at.end() ? it->second : SourceLocation{file, 0, 0};
  throw ConfigError(file, where.line, where.column, key, rule);
}

void apply_override(const FieldTable& table, std::string_view assignment,
                    std::string_view source) {
  const std::string src(source);
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos) {
    throw ConfigError(src, 0, 0, std::string(trim(assignment)),
                      "expected key=value, got '" + std::string(assignment) + "'");
  }
  const std::string key(trim(assignment.substr(0, eq)));
  const std::string_view value = assignment.substr(eq + 1);
  if (key.empty()) {
    throw ConfigError(src, 0, 0, "", "empty key in '" + std::string(assignment) + "'");
  }
  const Field* f = table.find(key);
  if (f == nullptr) {
    std::string msg = table.is_section(key) ? "is a section, not a value" : "unknown key";
    const std::string near = suggest_key(key, table.paths());
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    throw ConfigError(src, 0, 0, key, msg);
  }
  assign_field(*f, value, false, SourceLocation{src, 0, 0});
}

std::pair<std::string, std::string> split_setting(std::string_view text,
                                                  std::string_view source) {
  const auto colon = text.find(':');
  const auto eq = text.find('=');
  const bool no_file = colon == std::string_view::npos || colon == 0 ||
                       (eq != std::string_view::npos && eq < colon);
  if (no_file) {
    throw ConfigError(std::string(source), 0, 0, "",
                      "expected file:key=value (e.g. bit:level_s=0.8), got '" + std::string(text) +
                          "'");
  }
  std::string file(trim(text.substr(0, colon)));
  const std::string suffix = ".yaml";
  if (file.size() > suffix.size() &&
      file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0) {
    file.resize(file.size() - suffix.size());
  }
  return {file, std::string(text.substr(colon + 1))};
}

void check_values(const FieldTable& table, std::string_view source) {
  const SourceLocation at{std::string(source), 0, 0};
  for (const Field& f : table.fields()) {
    if (f.kind == FieldKind::kText) continue;
    // Reals print in their exact round-trip text, so the value checked is the value held.
    assign_field(f, field_value_text(f), false, at);
  }
}

std::string suggest_key(std::string_view unknown, const std::vector<std::string>& known) {
  if (unknown.empty() || known.empty()) return "";
  // A correct leaf under the wrong section is the likeliest slip: prefer it.
  const std::string_view leaf = leaf_of(unknown);
  for (const std::string& k : known) {
    if (leaf_of(k) == leaf && k != unknown) return k;
  }
  // A key cut short ("leakage.k1" for "leakage.k1_m3_s_pa"): the unit suffix was left off.
  if (unknown.size() >= 3) {
    for (const std::string& k : known) {
      if (k.size() > unknown.size() && k.compare(0, unknown.size(), unknown) == 0) return k;
    }
  }
  std::size_t best = std::numeric_limits<std::size_t>::max();
  std::string best_key;
  for (const std::string& k : known) {
    // Compare with the whole path and, for a key typed without its section, with the leaf.
    const std::size_t d = std::min(edit_distance(unknown, k),
                                   unknown.find('.') == std::string_view::npos
                                       ? edit_distance(unknown, leaf_of(k))
                                       : std::numeric_limits<std::size_t>::max());
    if (d < best) {
      best = d;
      best_key = k;
    }
  }
  // Plausible typo: at most a third of the characters wrong (and at least 2 allowed).
  const std::size_t limit = std::max<std::size_t>(2, unknown.size() / 3);
  return best <= limit ? best_key : "";
}

std::string field_value_text(const Field& field) {
  switch (field.kind) {
    case FieldKind::kReal: {
      // Shortest %g text that reads back to the same double (at most 17 digits, IEEE-754).
      char buf[64];
      for (int prec = 1; prec <= 17; ++prec) {
        std::snprintf(buf, sizeof buf, "%.*g", prec, *field.real);
        if (std::strtod(buf, nullptr) == *field.real) break;
      }
      return buf;
    }
    case FieldKind::kInteger:
      return field.integer != nullptr ? std::to_string(*field.integer)
                                      : std::to_string(field.load_integer());
    case FieldKind::kBool:
      return *field.boolean ? "true" : "false";
    case FieldKind::kChoice: {
      const std::size_t i = field.get_choice();
      return i < field.choices.size() ? field.choices[i] : "?";
    }
    case FieldKind::kText:
      return *field.text;
  }
  return "";
}

}  // namespace ehsa::sim
