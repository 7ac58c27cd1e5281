#include "ehsa/sim/scenario_config.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/embedded.hpp"
#include "ehsa/sim/field_table.hpp"
#include "yaml_fields.hpp"

namespace ehsa::sim {

namespace {

// Bounds wide enough for any test bench or flight condition, narrow enough to catch unit
// slips (mm written as m, C written as K, bar written as Pa).
constexpr double kMaxPositionM = 0.1;      // 4x the 25 mm reference half-stroke; 1 (mm as m) fails
constexpr double kMaxDurationS = 86400.0;  // one day of simulated time
constexpr double kMaxFrequencyHz = 500.0;  // half the 1 kHz sample rate
constexpr double kMaxForceN = 1.0e6;       // 10x the stall force of 30 cm^2 at 20.7 MPa

template <std::size_t N>
std::vector<std::string> names_of(const char* const (&names)[N]) {
  return std::vector<std::string>(names, names + N);
}

template <class E>
Field& add_enum(FieldTable& t, const std::string& path, E& ref,
                const std::vector<std::string>& names) {
  return t.add_choice(
      path, names, [&ref] { return static_cast<std::size_t>(ref); },
      [&ref](std::size_t i) { ref = static_cast<E>(i); });
}

FieldTable scenario_table(ScenarioSpec& s, ScenarioType type) {
  FieldTable t;
  t.add_text("name", s.name);
  t.add_text("description", s.description).required = false;
  add_enum(t, "type", s.type, names_of(kScenarioTypeNames));
  t.add_real("duration_s", s.duration_s, 1e-3, kMaxDurationS, "s");
  t.add_real("offset_m", s.offset_m, -kMaxPositionM, kMaxPositionM, "m").required = false;

  Environment& e = s.environment;
  t.add_real("environment.oil_temp_k", e.oil_temp_k, 200.0, 450.0, "K").required = false;
  t.add_real("environment.supply_pa", e.supply_pa, 0.0, 50.0e6, "Pa").required = false;
  t.add_real("environment.return_pa", e.return_pa, 0.0, 5.0e6, "Pa").required = false;
  t.add_real("environment.airspeed_m_s", e.airspeed_m_s, 0.0, 400.0, "m/s").required = false;
  t.add_real("environment.altitude_m", e.altitude_m, -500.0, 20000.0, "m").required = false;
  t.add_bool("environment.on_ground", e.on_ground).required = false;

  LoadProfile& l = s.load;
  t.add_real("load.force_n", l.force_n, -kMaxForceN, kMaxForceN, "N").required =
      type == ScenarioType::kHoldLoad;
  t.add_real("load.start_s", l.start_s, 0.0, kMaxDurationS, "s").required = false;
  t.add_real("load.rise_s", l.rise_s, 0.0, kMaxDurationS, "s").required = false;
  t.add_real("load.amplitude_n", l.amplitude_n, 0.0, kMaxForceN, "N").required = false;
  t.add_real("load.frequency_hz", l.frequency_hz, 1e-3, kMaxFrequencyHz, "Hz").required = false;

  const auto start = [&] {
    t.add_real("start_s", s.start_s, 0.0, kMaxDurationS, "s").required = false;
  };
  switch (type) {
    case ScenarioType::kStep:
      start();
      t.add_real("amplitude_m", s.amplitude_m, -kMaxPositionM, kMaxPositionM, "m");
      break;
    case ScenarioType::kSine:
      start();
      t.add_real("amplitude_m", s.amplitude_m, 0.0, kMaxPositionM, "m");
      t.add_real("frequency_hz", s.frequency_hz, 1e-3, kMaxFrequencyHz, "Hz");
      break;
    case ScenarioType::kChirp:
      start();
      t.add_real("amplitude_m", s.amplitude_m, 0.0, kMaxPositionM, "m");
      t.add_real("f0_hz", s.f0_hz, 1e-3, kMaxFrequencyHz, "Hz");
      t.add_real("f1_hz", s.f1_hz, 1e-3, kMaxFrequencyHz, "Hz");
      t.add_real("sweep_s", s.sweep_s, 1e-3, kMaxDurationS, "s");
      add_enum(t, "sweep", s.sweep, names_of(kSweepKindNames)).required = false;
      break;
    case ScenarioType::kRamp:
      start();
      t.add_real("rate_m_s", s.rate_m_s, -1.0, 1.0, "m/s");
      t.add_real("end_m", s.end_m, -kMaxPositionM, kMaxPositionM, "m");
      break;
    case ScenarioType::kHoldLoad:
    case ScenarioType::kBit:
      break;
  }
  return t;
}

FieldTable segment_table(BitSegment& g, SegmentKind kind) {
  FieldTable t;
  add_enum(t, "kind", g.kind, names_of(kSegmentKindNames));
  t.add_real("duration_s", g.duration_s, 1e-3, kMaxDurationS, "s");
  if (kind == SegmentKind::kCurrent) {
    // Bounded like the plant's current input; the controller's current limit still applies.
    t.add_real("current_a", g.current_a, -0.2, 0.2, "A");
  } else {
    t.add_real("level_m", g.level_m, -kMaxPositionM, kMaxPositionM, "m");
  }
  t.add_real("force_n", g.force_n, -kMaxForceN, kMaxForceN, "N").required = false;
  if (kind == SegmentKind::kSine) {
    t.add_real("amplitude_m", g.amplitude_m, 0.0, kMaxPositionM, "m");
    t.add_real("frequency_hz", g.frequency_hz, 1e-3, kMaxFrequencyHz, "Hz");
  }
  return t;
}

// Read a discriminator key (type / kind) first: it decides which table applies.
template <class E>
E read_kind(const YAML::Node& map, const char* key, const std::vector<std::string>& names,
            const std::string& file, const std::string& prefix) {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) {
    const SourceLocation at = detail::location_of(map, file);
    std::string choices;
    for (const auto& name : names) choices += (choices.empty() ? "" : ", ") + name;
    throw ConfigError(file, at.line, at.column, prefix + key,
                      "missing key (required in the mapping at line " + std::to_string(at.line) +
                          "; one of: " + choices + ")");
  }
  E value{};
  FieldTable t;
  add_enum(t, key, value, names);
  const SourceLocation at = detail::location_of(n, file);
  if (!n.IsScalar()) {
    throw ConfigError(file, at.line, at.column, prefix + key,
                      std::string("expected a name, got ") + detail::node_kind_name(n));
  }
  assign_field(t.fields().front(), n.Scalar(), false, at, prefix + key);
  return value;
}

// A key valid for another type than this one gets a message saying so, not "unknown key".
void reject_foreign_keys(const YAML::Node& map, const FieldTable& table,
                         const std::string& type_name, const std::string& file,
                         const std::string& prefix, const std::vector<std::string>& skip) {
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) continue;
    const std::string key = kv.first.Scalar();
    if (table.find(key) || table.is_section(key)) continue;
    bool skipped = false;
    for (const auto& s : skip) skipped = skipped || s == key;
    if (skipped) continue;
    std::string users;
    for (std::size_t i = 0; i < std::size(kScenarioTypeNames); ++i) {
      ScenarioSpec probe;
      if (scenario_table(probe, static_cast<ScenarioType>(i)).find(key)) {
        users += (users.empty() ? "" : ", ") + std::string(kScenarioTypeNames[i]);
      }
    }
    if (key == "segments") users = "bit";
    if (!users.empty()) {
      const SourceLocation at = detail::location_of(kv.first, file);
      throw ConfigError(file, at.line, at.column, prefix + key,
                        "does not apply to scenario type '" + type_name + "' (used by: " +
                            users + ")");
    }
  }
}

[[noreturn]] void fail_at(const YAML::Node& n, const std::string& file, const std::string& key,
                          const std::string& msg) {
  const SourceLocation at = detail::location_of(n, file);
  throw ConfigError(file, at.line, at.column, key, msg);
}

// Cross-field rule of a ramp (the table checks each key alone): nullptr when fine.
const char* ramp_problem(const ScenarioSpec& s) {
  if (s.type == ScenarioType::kRamp && !(s.rate_m_s * (s.end_m - s.offset_m) > 0.0)) {
    return "slope does not lead from offset_m to end_m (it must be nonzero, with the sign of "
           "end_m - offset_m)";
  }
  return nullptr;
}

ScenarioSpec load_one(const YAML::Node& node, const std::string& file,
                      const std::string& prefix) {
  if (!node.IsMap()) {
    fail_at(node, file, prefix.substr(0, prefix.size() - 1),
            std::string("expected a mapping (one scenario), got ") + detail::node_kind_name(node));
  }
  ScenarioSpec s;
  const auto type = read_kind<ScenarioType>(node, "type", names_of(kScenarioTypeNames),
                                           file, prefix);
  const std::vector<std::string> skip =
      type == ScenarioType::kBit ? std::vector<std::string>{"segments"} : std::vector<std::string>{};
  FieldTable table = scenario_table(s, type);
  reject_foreign_keys(node, table, kScenarioTypeNames[static_cast<int>(type)], file, prefix, skip);
  detail::load_mapping(node, table, file, prefix, skip);

  for (char c : s.name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok || s.name.empty()) {
      fail_at(node["name"], file, prefix + "name",
              "'" + s.name + "' is not a plain name (letters, digits, _ - . only)");
    }
  }
  if (s.name.empty()) fail_at(node["name"], file, prefix + "name", "empty name");

  if (const char* msg = ramp_problem(s)) fail_at(node["rate_m_s"], file, prefix + "rate_m_s", msg);

  if (type == ScenarioType::kBit) {
    const YAML::Node segs = node["segments"];
    if (!segs.IsDefined()) {
      fail_at(node, file, prefix + "segments",
              "missing key (a bit scenario needs a sequence of segments)");
    }
    if (!segs.IsSequence() || segs.size() == 0) {
      fail_at(segs, file, prefix + "segments",
              std::string("expected a non-empty sequence of segments, got ") +
                  detail::node_kind_name(segs));
    }
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const YAML::Node g = segs[i];
      const std::string gp = prefix + "segments[" + std::to_string(i) + "].";
      if (!g.IsMap()) {
        fail_at(g, file, gp.substr(0, gp.size() - 1),
                std::string("expected a mapping (one segment), got ") + detail::node_kind_name(g));
      }
      BitSegment seg;
      const auto kind = read_kind<SegmentKind>(g, "kind", names_of(kSegmentKindNames),
                                               file, gp);
      detail::load_mapping(g, segment_table(seg, kind), file, gp);
      s.segments.push_back(seg);
    }
  }
  return s;
}

}  // namespace

FieldTable scenario_field_table(ScenarioSpec& s, ScenarioType type) {
  return scenario_table(s, type);
}

FieldTable segment_field_table(BitSegment& g, SegmentKind kind) { return segment_table(g, kind); }

void apply_scenario_override(ScenarioSpec& s, std::string_view assignment) {
  std::string key(assignment.substr(0, assignment.find('=')));
  key.erase(0, key.find_first_not_of(" \t"));
  key.erase(key.find_last_not_of(" \t") + 1);
  if (key == "type" || key == "name" || key == "segments") {
    throw ConfigError("--set", 0, 0, key,
                      "cannot be overridden (choose another scenario or edit the scenario file)");
  }
  ScenarioSpec trial = s;
  apply_override(scenario_table(trial, trial.type), assignment, "--set");
  if (const char* msg = ramp_problem(trial)) throw ConfigError("--set", 0, 0, "rate_m_s", msg);
  s = std::move(trial);
}

const ScenarioSpec& ScenarioSet::find(std::string_view name) const {
  std::vector<std::string> names;
  for (const ScenarioSpec& s : scenarios) {
    if (s.name == name) return s;
    names.push_back(s.name);
  }
  std::string msg = "no scenario named '" + std::string(name) + "'";
  const std::string near = suggest_key(name, names);
  if (!near.empty()) msg += " (did you mean '" + near + "'?)";
  msg += "; use --list to see them";
  throw ConfigError(file, 0, 0, "scenario", msg);
}

ScenarioSet load_scenarios_text(std::string_view text, const std::string& file) {
  const YAML::Node root = detail::parse_mapping_document(text, file);
  // The root holds only `scenarios`: an empty table with that key skipped rejects the rest.
  detail::load_mapping(root, FieldTable{}, file, "", {"scenarios"});
  const YAML::Node list = root["scenarios"];
  if (!list.IsDefined()) fail_at(root, file, "scenarios", "missing key (the list of scenarios)");
  if (!list.IsSequence() || list.size() == 0) {
    fail_at(list, file, "scenarios",
            std::string("expected a non-empty sequence, got ") + detail::node_kind_name(list));
  }
  ScenarioSet set;
  set.file = file;
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string prefix = "scenarios[" + std::to_string(i) + "].";
    ScenarioSpec s = load_one(list[i], file, prefix);
    if (!names.insert(s.name).second) {
      fail_at(list[i]["name"], file, prefix + "name", "duplicate scenario name '" + s.name + "'");
    }
    set.scenarios.push_back(std::move(s));
  }
  return set;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ConfigError(path, 0, 0, "", std::string("cannot open file: ") + std::strerror(errno));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError(path, 0, 0, "", "read error");
  return ss.str();
}

ScenarioSet load_scenarios_file(const std::string& path) {
  return load_scenarios_text(read_text_file(path), path);
}

ScenarioSet load_builtin_scenarios() {
  return load_scenarios_text(embedded_file("scenarios.yaml"),
                             std::string(kBuiltinPrefix) + "scenarios.yaml");
}

}  // namespace ehsa::sim
