#pragma once
// Test support for the every-key tests of the configuration files: a reading of the files'
// text that shares nothing with yaml-cpp or the loaders (lines, "key: value  # comment" leaves
// of two-space block mappings, their lines and columns), the wrong values of each field kind,
// values just outside a field's limits, and the check of one ConfigError against the expected
// file, key, line, column and message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/field_table.hpp"

namespace ehsa::sim::config_text {

// ---------------------------------------------------------------------------------------------
// Independent reading of the text.

struct Line {
  std::size_t begin = 0;  // offset of its first character
  std::size_t end = 0;    // offset of its '\n' (or the text size)
  int number = 0;         // 1-based
  std::size_t indent = 0;
  bool blank_or_comment = false;
};

inline std::vector<Line> lines_of(const std::string& text) {
  std::vector<Line> out;
  std::size_t pos = 0;
  int n = 1;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    Line l;
    l.begin = pos;
    l.end = end;
    l.number = n++;
    const std::size_t first = text.find_first_not_of(' ', pos);
    l.indent = (first == std::string::npos ? end : first) - pos;
    l.blank_or_comment = first == std::string::npos || first >= end || text[first] == '#';
    out.push_back(l);
    pos = end + 1;
  }
  return out;
}

inline int line_number_at(const std::string& text, std::size_t offset) {
  int line = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) line += text[i] == '\n' ? 1 : 0;
  return line;
}

inline int column_at(const std::string& text, std::size_t offset) {
  const std::size_t nl = text.rfind('\n', offset == 0 ? 0 : offset - 1);
  const std::size_t line_begin = (nl == std::string::npos || offset == 0) ? 0 : nl + 1;
  return static_cast<int>(offset - line_begin) + 1;
}

// One "key: value" of a block mapping (or of a flow mapping on one line).
struct KeyText {
  std::string path;               // dotted, relative to its mapping
  int line = 0;
  std::size_t key_begin = 0;      // offset of the key's first character
  std::size_t value_begin = 0;    // value span (a block scalar: with its continuation lines)
  std::size_t value_end = 0;
  std::size_t line_begin = 0, line_end = 0;  // the whole line (without its '\n')
};

// Parses "key: value  # comment" starting at `at` on line `l`; false if it is a section header
// ("key:" with nothing after it). Sets key_begin, value span and the key name.
inline bool parse_key_value(const std::string& text, const Line& l, std::size_t at,
                            std::string& key, KeyText& kt) {
  const std::size_t colon = text.find(':', at);
  key = text.substr(at, colon - at);
  kt.line = l.number;
  kt.key_begin = at;
  kt.line_begin = l.begin;
  kt.line_end = l.end;
  std::size_t v = text.find_first_not_of(' ', colon + 1);
  if (v == std::string::npos || v >= l.end || text[v] == '#') return false;
  std::size_t e = text.find(" #", v);
  if (e == std::string::npos || e > l.end) e = l.end;
  while (e > v && text[e - 1] == ' ') --e;
  kt.value_begin = v;
  kt.value_end = e;
  return true;
}

// The leaves of a block-style document with two-space indentation and no sequences (the layout
// of config/ehsa_reference.yaml), by dotted path; `sections` gets each section's header line.
inline std::vector<KeyText> block_leaves(const std::string& text,
                                         std::map<std::string, int>* sections) {
  std::vector<KeyText> out;
  std::vector<std::pair<std::size_t, std::string>> stack;  // (indent, section name)
  for (const Line& l : lines_of(text)) {
    if (l.blank_or_comment) continue;
    while (!stack.empty() && stack.back().first >= l.indent) stack.pop_back();
    std::string prefix;
    for (const auto& s : stack) prefix += s.second + ".";
    std::string key;
    KeyText kt;
    if (parse_key_value(text, l, l.begin + l.indent, key, kt)) {
      kt.path = prefix + key;
      out.push_back(kt);
    } else {
      stack.emplace_back(l.indent, key);
      if (sections != nullptr) (*sections)[prefix + key] = l.number;
    }
  }
  return out;
}

inline const KeyText* find_key(const std::vector<KeyText>& keys, const std::string& path) {
  for (const KeyText& k : keys) {
    if (k.path == path) return &k;
  }
  return nullptr;
}

// ---------------------------------------------------------------------------------------------
// What a bad value of each field kind is, and what the loader must say about it.

struct BadValue {
  std::string text;     // as written in YAML
  std::string message;  // part of the message it must give
};

inline std::vector<BadValue> wrong_values(const Field& f) {
  std::vector<BadValue> out;
  switch (f.kind) {
    case FieldKind::kReal:
      out = {{"abc", "expected a number, got 'abc'"},
             {"'1.5'", "expected a number, got the quoted string '1.5'"},
             {".nan", "value .nan is not finite"},
             {"-.inf", "value -.inf is not finite"},
             {"1.5.2", "expected a number, got '1.5.2'"}};
      break;
    case FieldKind::kInteger:
      out = {{"abc", "expected an integer, got 'abc'"},
             {"'3'", "expected an integer, got the quoted string '3'"},
             {"1.5", "expected an integer, got '1.5'"},
             {"1e3", "expected an integer, got '1e3'"}};
      break;
    case FieldKind::kBool:
      out = {{"maybe", "expected true or false, got 'maybe'"},
             {"1", "expected true or false, got '1'"},
             {"'true'", "expected true or false, got 'true'"}};
      break;
    case FieldKind::kChoice:
      out = {{"NoSuchName", "value 'NoSuchName' is not one of: "}};
      break;
    case FieldKind::kText:
      break;  // any scalar is a text; only the node kinds below are wrong
  }
  // Flow forms, valid YAML both in a block and inside a flow mapping.
  out.push_back({"[1, 2]", "got a sequence"});
  out.push_back({"{a: 1}", "got a mapping"});
  return out;
}

// Text just outside [min, max] (nullopt-like empty string when that side has no finite limit
// or no representable neighbour). Reals: the adjacent double, printed with 17 digits so it reads
// back exactly (a limit of 0 uses -1e-300/1e-300: the adjacent subnormal is not a value anyone
// writes and strtod flags it as underflow); integers: one past the limit.
inline std::string just_below(const Field& f) {
  if (!std::isfinite(f.min)) return "";
  char buf[64];
  if (f.kind == FieldKind::kInteger) {
    std::snprintf(buf, sizeof buf, "%.0f", f.min - 1.0);
  } else {
    const double v = f.min == 0.0 ? -1e-300 : std::nextafter(f.min, -HUGE_VAL);
    if (!std::isfinite(v)) return "";
    std::snprintf(buf, sizeof buf, "%.17g", v);
  }
  return buf;
}

inline std::string just_above(const Field& f) {
  if (!std::isfinite(f.max)) return "";
  char buf[64];
  if (f.kind == FieldKind::kInteger) {
    std::snprintf(buf, sizeof buf, "%.0f", f.max + 1.0);
  } else {
    const double v = f.max == 0.0 ? 1e-300 : std::nextafter(f.max, HUGE_VAL);
    if (!std::isfinite(v)) return "";
    std::snprintf(buf, sizeof buf, "%.17g", v);
  }
  return buf;
}

inline std::string spliced(const std::string& text, std::size_t begin, std::size_t end,
                    const std::string& with) {
  return text.substr(0, begin) + with + text.substr(end);
}

// Calls `load(text)` expecting a ConfigError; fails the test (with `what`) if none comes.
template <class Load>
inline bool load_error(Load load, const std::string& text, ConfigError& out,
                       const std::string& what) {
  try {
    load(text);
  } catch (const ConfigError& e) {
    out = e;
    return true;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": not a ConfigError: " << e.what();
    return false;
  }
  ADD_FAILURE() << what << ": accepted";
  return false;
}

// Checks one error against the expected file, key, line (and column when > 0) and message part.
inline void expect_error(const ConfigError& e, const std::string& file, const std::string& key,
                         int line, int column, const std::string& message,
                         const std::string& what) {
  EXPECT_EQ(e.file(), file) << what << ": " << e.what();
  EXPECT_EQ(e.key_path(), key) << what << ": " << e.what();
  EXPECT_EQ(e.line(), line) << what << ": " << e.what();
  if (column > 0) {
    EXPECT_EQ(e.column(), column) << what << ": " << e.what();
  }
  EXPECT_NE(e.message().find(message), std::string::npos) << what << ": " << e.what();
  // One line, in compiler-diagnostic form: file:line[:column]: key: message.
  const std::string what_text = e.what();
  EXPECT_EQ(what_text.find('\n'), std::string::npos) << what << ": " << what_text;
  const std::string head = file + ":" + std::to_string(line) + ":";
  EXPECT_EQ(what_text.compare(0, head.size(), head), 0) << what << ": " << what_text;
  EXPECT_NE(what_text.find(": " + key + ": "), std::string::npos) << what << ": " << what_text;
}
}  // namespace ehsa::sim::config_text
