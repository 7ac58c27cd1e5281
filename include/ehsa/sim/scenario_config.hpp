#pragma once
// Loading config/scenarios.yaml: a top-level `scenarios:` sequence of mappings, each validated
// through a FieldTable built for its `type` (keys of another type are rejected, ranges
// checked, unknown keys get a did-you-mean). BIT profiles carry a `segments:` sequence.
#include <string>
#include <string_view>
#include <vector>

#include "ehsa/sim/field_table.hpp"
#include "ehsa/sim/scenario.hpp"

namespace ehsa::sim {

struct ScenarioSet {
  std::string file;                     ///< where the set was loaded from (for messages)
  std::vector<ScenarioSpec> scenarios;  ///< in file order, names unique

  // The scenario called `name`; ConfigError (with a did-you-mean) if there is none.
  const ScenarioSpec& find(std::string_view name) const;
};

ScenarioSet load_scenarios_text(std::string_view text, const std::string& file);
ScenarioSet load_scenarios_file(const std::string& path);
// The copy of config/scenarios.yaml embedded in the binary ("<builtin>/scenarios.yaml").
ScenarioSet load_builtin_scenarios();

// One "key=value" override of a scenario's own keys (the --set syntax of ehsa-sim), checked by
// the same table as the file for that scenario's type: e.g. "amplitude_m=0.002",
// "environment.oil_temp_k=253.15", "load.force_n=5000". name, type and segments cannot be set.
// ConfigError ("--set: key: message") on failure; `s` is unchanged then.
void apply_scenario_override(ScenarioSpec& s, std::string_view assignment);

// The tables the loader checks one scenario of `type` / one BIT segment of `kind` with, bound
// to `s` / `g` (which must outlive the table): which keys the type allows, which are required,
// their kinds and ranges. ("segments" of a bit scenario is not a field: it is a sequence.)
FieldTable scenario_field_table(ScenarioSpec& s, ScenarioType type);
FieldTable segment_field_table(BitSegment& g, SegmentKind kind);

// Whole file as text; ConfigError naming the file if it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace ehsa::sim
