// Every key of the settings files of config/ (bit.yaml, engine.yaml, life.yaml, campaign.yaml,
// hil.yaml), one at a time, as test_config_every_key does for the plant file: its value
// replaced by each wrong kind of value, the key deleted, the value set just outside its limit,
// an unknown key in every mapping. Each must give exactly one ConfigError naming that key's
// path, the file and the line (and column) of the value; a deleted key is named at the line of
// the mapping that should hold it. Then the cross-field rules and the sequence of BIT levels,
// and that every value of each file reaches the struct the table binds it to.
//
// The keys come from the loaders' own tables, so a key added to a table is walked as soon as it
// exists; the expected lines and columns come from the text (tests/support/config_text.hpp).
#include <gtest/gtest.h>

#include "ehsa/core/ehsa_channels.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "ehsa/campaign/campaign.hpp"
#include "ehsa/campaign/heli_settings.hpp"
#include "ehsa/campaign/settings.hpp"
#include "ehsa/hil/life.hpp"
#include "ehsa/hil/settings.hpp"
#include "ehsa/sim/bit_config.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/embedded.hpp"
#include "ehsa/sim/engine_config.hpp"
#include "ehsa/sim/field_table.hpp"
#include "ehsa/sim/scenario_config.hpp"

// tests/support
#include "config_text.hpp"

namespace ehsa::sim {
namespace {

using namespace config_text;  // NOLINT: the shared text reading of tests/support

// Storage the tables bind to (one per test: a table must not outlive what it binds).
struct Bound {
  BitConfig bit;
  EngineSettings engine;
  campaign::LifeConfig life;
  campaign::FailureDefinition failure;
  campaign::CampaignConfig campaign;
  campaign::SelectionConfig selection;
  hil::LifeConfig hil;
  campaign::HeliCampaignConfig heli;
};

struct SettingsFile {
  std::string name;                                      // file name in config/
  std::function<FieldTable(Bound&)> table;               // the loader's table
  std::function<void(const std::string&, const std::string&)> load;  // (text, file name)
  std::vector<std::string> sequences;                    // keys that are not table fields
};

// gtest prints a parameter with this (the file name, not the object's bytes).
void PrintTo(const SettingsFile& f, std::ostream* os) { *os << f.name; }

std::vector<SettingsFile> settings_files() {
  return {
      {"bit.yaml", [](Bound& b) { return bit_field_table(b.bit); },
       [](const std::string& text, const std::string& file) {
         (void)load_bit_config_text(text, file);
       },
       {"dp_levels_pa"}},
      {"engine.yaml", [](Bound& b) { return engine_field_table(b.engine); },
       [](const std::string& text, const std::string& file) {
         (void)load_engine_settings_text(text, file);
       },
       {}},
      {"life.yaml", [](Bound& b) { return campaign::life_field_table(b.life, b.failure); },
       [](const std::string& text, const std::string& file) {
         campaign::LifeConfig l;
         campaign::FailureDefinition f;
         campaign::load_life_text(text, file, l, f);
       },
       {}},
      {"campaign.yaml",
       [](Bound& b) { return campaign::campaign_field_table(b.campaign, b.selection); },
       [](const std::string& text, const std::string& file) {
         campaign::CampaignConfig c;
         campaign::SelectionConfig s;
         campaign::load_campaign_text(text, file, c, s);
       },
       {}},
      {"heli_campaign.yaml", [](Bound& b) { return campaign::heli_campaign_field_table(b.heli); },
       [](const std::string& text, const std::string& file) {
         campaign::HeliCampaignConfig c;
         campaign::load_heli_campaign_text(text, file, c);
       },
       {}},
      {"hil.yaml", [](Bound& b) { return hil::life_field_table(b.hil); },
       [](const std::string& text, const std::string& file) {
         hil::LifeConfig c;
         hil::load_life_text(text, file, c);
       },
       {}},
  };
}

std::string source_text(const std::string& name) {
  return read_text_file(std::string(EHSA_SOURCE_DIR) + "/config/" + name);
}

class SettingsEveryKeyTest : public ::testing::TestWithParam<SettingsFile> {
 protected:
  SettingsEveryKeyTest()
      : file_(GetParam()),
        path_("config/" + file_.name),
        text_(source_text(file_.name)),
        table_(file_.table(bound_)) {
    leaves_ = block_leaves(text_, &sections_);
  }
  // Loads `text` as the file (errors name config/<name>).
  std::function<void(const std::string&)> loader() const {
    return [this](const std::string& text) { file_.load(text, path_); };
  }

  const SettingsFile file_;
  const std::string path_;
  const std::string text_;
  Bound bound_;
  const FieldTable table_;
  std::vector<KeyText> leaves_;
  std::map<std::string, int> sections_;
};

// The first line of `text` that holds a key: where yaml-cpp marks the top-level mapping.
int first_key_line(const std::string& text) {
  for (const Line& l : lines_of(text)) {
    if (!l.blank_or_comment) return l.number;
  }
  return 0;
}

TEST_P(SettingsEveryKeyTest, FileHoldsExactlyTheKeysOfTheTableOnceEach) {
  std::set<std::string> in_file;
  for (const KeyText& k : leaves_) EXPECT_TRUE(in_file.insert(k.path).second) << k.path;
  std::set<std::string> expected(file_.sequences.begin(), file_.sequences.end());
  for (const Field& f : table_.fields()) EXPECT_TRUE(expected.insert(f.path).second) << f.path;
  EXPECT_EQ(in_file, expected);
  EXPECT_GE(table_.fields().size(), 7u);
}

TEST_P(SettingsEveryKeyTest, BuiltInCopyIsTheFileAndLoads) {
  EXPECT_EQ(std::string(embedded_file(file_.name)), text_);
  EXPECT_NO_THROW(file_.load(text_, path_));
}

// Every value written in the file arrives in the field its key is bound to.
TEST_P(SettingsEveryKeyTest, EveryValueOfTheFileReachesItsField) {
  // Load through the public loaders into fresh storage, then read back through the table.
  Bound loaded;
  if (file_.name == "bit.yaml") {
    loaded.bit = load_bit_config_text(text_, path_);
  } else if (file_.name == "engine.yaml") {
    loaded.engine = load_engine_settings_text(text_, path_);
  } else if (file_.name == "life.yaml") {
    campaign::load_life_text(text_, path_, loaded.life, loaded.failure);
  } else if (file_.name == "campaign.yaml") {
    campaign::load_campaign_text(text_, path_, loaded.campaign, loaded.selection);
  } else if (file_.name == "heli_campaign.yaml") {
    campaign::load_heli_campaign_text(text_, path_, loaded.heli);
  } else {
    hil::load_life_text(text_, path_, loaded.hil);
  }
  const FieldTable table = file_.table(loaded);
  for (const Field& f : table.fields()) {
    const KeyText* k = find_key(leaves_, f.path);
    ASSERT_NE(k, nullptr) << f.path;
    const std::string written = text_.substr(k->value_begin, k->value_end - k->value_begin);
    const std::string stored = field_value_text(f);
    if (f.kind == FieldKind::kReal || f.kind == FieldKind::kInteger) {
      EXPECT_EQ(std::strtod(stored.c_str(), nullptr), std::strtod(written.c_str(), nullptr))
          << f.path << ": written " << written << ", stored " << stored;
    } else {
      EXPECT_EQ(stored, written) << f.path;
    }
  }
}

TEST_P(SettingsEveryKeyTest, WrongKindOfValueNamesTheKeyFileLineAndColumn) {
  int cases = 0;
  for (const Field& f : table_.fields()) {
    const KeyText* k = find_key(leaves_, f.path);
    ASSERT_NE(k, nullptr) << f.path;
    for (const BadValue& bad : wrong_values(f)) {
      const std::string text = spliced(text_, k->value_begin, k->value_end, bad.text);
      const std::string what = f.path + " = " + bad.text;
      ConfigError e("", 0, 0, "", "");
      if (!load_error(loader(), text, e, what)) continue;
      expect_error(e, path_, f.path, k->line, column_at(text, k->value_begin), bad.message, what);
      ++cases;
    }
  }
  EXPECT_GE(cases, static_cast<int>(3 * table_.fields().size()));
}

TEST_P(SettingsEveryKeyTest, DeletedKeyIsNamedAtTheLineOfItsMapping) {
  std::vector<std::string> keys = file_.sequences;
  for (const Field& f : table_.fields()) keys.push_back(f.path);
  for (const std::string& key : keys) {
    const KeyText* k = find_key(leaves_, key);
    ASSERT_NE(k, nullptr) << key;
    const std::string text = spliced(text_, k->line_begin, k->line_end + 1, "");
    const std::string what = "without " + key;
    ConfigError e("", 0, 0, "", "");
    if (!load_error(loader(), text, e, what)) continue;
    const auto dot = key.rfind('.');
    if (dot == std::string::npos) {  // a top-level key: the root mapping starts at its first key
      const int root = first_key_line(text);
      expect_error(e, path_, key, root, 0,
                   "missing key (required in the top-level mapping at line " +
                       std::to_string(root) + ")",
                   what);
      continue;
    }
    const std::string section = key.substr(0, dot);
    std::map<std::string, int> sections_after;
    (void)block_leaves(text, &sections_after);
    const std::vector<Line> lines = lines_of(text);
    const int header = sections_after.at(section);
    std::size_t next = static_cast<std::size_t>(header);  // index of the line after the header
    while (next < lines.size() && lines[next].blank_or_comment) ++next;
    if (next >= lines.size() ||
        lines[next].indent <= lines[static_cast<std::size_t>(header - 1)].indent) {
      // The key was its section's only one: the section is left without a value.
      const std::string leaf = section.substr(section.rfind('.') + 1);
      expect_error(e, path_, section, header, 0,
                   "expected a mapping (section '" + leaf + "'), got nothing (null)", what);
      continue;
    }
    expect_error(e, path_, key, lines[next].number, 0,
                 "missing key (required in the mapping '" + section + "' at line " +
                     std::to_string(lines[next].number) + ")",
                 what);
  }
}

TEST_P(SettingsEveryKeyTest, ValueJustOutsideItsLimitNamesTheKeyAndTheLimit) {
  int limits = 0, numeric = 0;
  for (const Field& f : table_.fields()) {
    if (f.kind != FieldKind::kReal && f.kind != FieldKind::kInteger) continue;
    ++numeric;
    const KeyText* k = find_key(leaves_, f.path);
    ASSERT_NE(k, nullptr) << f.path;
    // Every numeric key of the settings has both limits.
    EXPECT_TRUE(std::isfinite(f.min) && std::isfinite(f.max)) << f.path;
    const std::pair<std::string, const char*> sides[] = {{just_below(f), "below minimum "},
                                                         {just_above(f), "above maximum "}};
    for (const auto& [value, message] : sides) {
      if (value.empty()) continue;
      const std::string text = spliced(text_, k->value_begin, k->value_end, value);
      const std::string what = f.path + " = " + value;
      ConfigError e("", 0, 0, "", "");
      if (!load_error(loader(), text, e, what)) continue;
      expect_error(e, path_, f.path, k->line, column_at(text, k->value_begin),
                   "value " + value + " " + message, what);
      ++limits;
    }
  }
  EXPECT_EQ(limits, 2 * numeric);
}

TEST_P(SettingsEveryKeyTest, UnknownKeyInEveryMappingNamesItsLine) {
  // Top level: a new first key.
  {
    const int first = first_key_line(text_);
    const Line l = lines_of(text_)[static_cast<std::size_t>(first - 1)];
    const std::string text = spliced(text_, l.begin, l.begin, "no_such_key: 1\n");
    ConfigError e("", 0, 0, "", "");
    if (load_error(loader(), text, e, "top level")) {
      expect_error(e, path_, "no_such_key", first, 1, "unknown key", "top level");
    }
  }
  for (const auto& [section, header] : sections_) {
    // A new line right after the section header, at the indentation of its keys.
    const Line header_line = lines_of(text_)[static_cast<std::size_t>(header - 1)];
    const std::string indent(header_line.indent + 2, ' ');
    const std::string text = spliced(text_, header_line.end + 1, header_line.end + 1,
                                     indent + "no_such_key: 1\n");
    ConfigError e("", 0, 0, "", "");
    if (!load_error(loader(), text, e, section)) continue;
    expect_error(e, path_, section + ".no_such_key", header + 1,
                 static_cast<int>(indent.size()) + 1, "unknown key", section);
  }
}

// Test names by file: ConfigFiles/SettingsEveryKeyTest.<test>/bit, .../engine, ...
std::string file_stem(const ::testing::TestParamInfo<SettingsFile>& p) {
  return p.param.name.substr(0, p.param.name.find('.'));
}
INSTANTIATE_TEST_SUITE_P(ConfigFiles, SettingsEveryKeyTest, ::testing::ValuesIn(settings_files()),
                         file_stem);

// ---------------------------------------------------------------------------------------------
// The sequence of BIT pressure levels and the cross-field rules.

// `file`'s text with the value of `key` replaced; `line`/`column` of the new value.
std::string with_value(const std::string& name, const std::string& key, const std::string& value,
                       int& line, int& column) {
  const std::string text = source_text(name);
  const std::vector<KeyText> leaves = block_leaves(text, nullptr);
  const KeyText* k = find_key(leaves, key);
  EXPECT_NE(k, nullptr) << key;
  if (k == nullptr) return text;
  const std::string out = spliced(text, k->value_begin, k->value_end, value);
  line = k->line;
  column = column_at(out, k->value_begin);
  return out;
}

void expect_bit_error(const std::string& levels, const std::string& key, int element_offset,
                      const std::string& message) {
  int line = 0, column = 0;
  const std::string text = with_value("bit.yaml", "dp_levels_pa", levels, line, column);
  ConfigError e("", 0, 0, "", "");
  const auto load = [](const std::string& t) { (void)load_bit_config_text(t, "config/bit.yaml"); };
  if (!load_error(load, text, e, levels)) return;
  expect_error(e, "config/bit.yaml", key, line, column + element_offset, message, levels);
}

TEST(BitLevelsTest, EachLevelIsCheckedLikeAKeyAndNamedByItsIndex) {
  expect_bit_error("[12.0e6, abc]", "dp_levels_pa[1]", 9, "expected a number, got 'abc'");
  expect_bit_error("[12.0e6, '8e6']", "dp_levels_pa[1]", 9,
                   "expected a number, got the quoted string '8e6'");
  expect_bit_error("[12.0e6, .nan]", "dp_levels_pa[1]", 9, "value .nan is not finite");
  expect_bit_error("[12, 8.0e6]", "dp_levels_pa[0]", 1, "value 12 below minimum 100000 (Pa)");
  expect_bit_error("[12.0e6, 8.0e6, 5.0000000000000007e7]", "dp_levels_pa[2]", 16,
                   "above maximum 50000000 (Pa)");
  expect_bit_error("[12.0e6, [1, 2]]", "dp_levels_pa[1]", 9,
                   "expected a single value, got a sequence");
}

TEST(BitLevelsTest, TheLevelsMustBeASequenceOfAtLeastTwo) {
  expect_bit_error("[12.0e6]", "dp_levels_pa", 0, "expected at least 2 values, got 1");
  expect_bit_error("[]", "dp_levels_pa", 0, "expected at least 2 values, got 0");
  expect_bit_error("12.0e6", "dp_levels_pa", 0, "expected a sequence, got a scalar");
  expect_bit_error("{a: 1}", "dp_levels_pa", 0, "expected a sequence, got a mapping");
}

TEST(BitLevelsTest, LevelsAreLoadedInOrder) {
  int line = 0, column = 0;
  const std::string text =
      with_value("bit.yaml", "dp_levels_pa", "[3.0e6, 9.5e6, 1.25e6, 7e6]", line, column);
  const BitConfig c = load_bit_config_text(text, "config/bit.yaml");
  EXPECT_EQ(c.dp_levels_pa, (std::vector<double>{3.0e6, 9.5e6, 1.25e6, 7e6}));
}

template <class Load>
void expect_rule(const std::string& name, Load load,
                 const std::vector<std::pair<std::string, std::string>>& values,
                 const std::string& key, const std::string& message) {
  std::string text = source_text(name);
  int line = 0, column = 0;
  for (const auto& [k, v] : values) {
    const std::vector<KeyText> leaves = block_leaves(text, nullptr);
    const KeyText* kt = find_key(leaves, k);
    ASSERT_NE(kt, nullptr) << k;
    text = spliced(text, kt->value_begin, kt->value_end, v);
    if (k == key) {
      line = kt->line;
      column = column_at(text, kt->value_begin);
    }
  }
  ConfigError e("", 0, 0, "", "");
  const std::string file = "config/" + name;
  if (!load_error([&](const std::string& t) { load(t, file); }, text, e, key)) return;
  expect_error(e, file, key, line, column, message, key);
}

TEST(SettingsRulesTest, ARangesMaximumBelowItsMinimumIsNamedAtTheMaximum) {
  const auto load = [](const std::string& t, const std::string& f) {
    campaign::LifeConfig l;
    campaign::FailureDefinition d;
    campaign::load_life_text(t, f, l, d);
  };
  struct Range {
    std::string lo, hi;         // keys
    std::string low, high, at;  // a reversed pair of values, and one value for both
  };
  for (const Range& r : std::vector<Range>{
           {"histories.hours_per_flight_min", "histories.hours_per_flight_max", "5.0", "4.5", "5.0"},
           {"histories.life_after_onset_min_h", "histories.life_after_onset_max_h", "300", "299",
            "300"},
           {"histories.power_exponent_min", "histories.power_exponent_max", "2.5", "2.0", "2.5"},
           {"environment.oil_temp_min_k", "environment.oil_temp_max_k", "300", "299.5", "300"}}) {
    expect_rule("life.yaml", load, {{r.lo, r.low}, {r.hi, r.high}}, r.hi, "must be >= " + r.lo);
    // Equal is a fixed value, not an error.
    std::string text = source_text("life.yaml");
    for (const std::string& k : {r.lo, r.hi}) {
      const std::vector<KeyText> leaves = block_leaves(text, nullptr);
      const KeyText* kt = find_key(leaves, k);
      ASSERT_NE(kt, nullptr);
      text = spliced(text, kt->value_begin, kt->value_end, r.at);
    }
    EXPECT_NO_THROW(load(text, "config/life.yaml")) << r.lo;
  }
}

TEST(SettingsRulesTest, CampaignPersistenceAndHistoryCountAreChecked) {
  const auto load = [](const std::string& t, const std::string& f) {
    campaign::CampaignConfig c;
    campaign::SelectionConfig s;
    campaign::load_campaign_text(t, f, c, s);
  };
  expect_rule("campaign.yaml", load, {{"persistence_k", "4"}}, "persistence_k",
              "must be <= persistence_n");
  expect_rule("campaign.yaml", load, {{"degraded_histories", "0"}, {"healthy_histories", "0"}},
              "healthy_histories", "at least one history");
}

TEST(SettingsRulesTest, EnginePredictionGridBoundsMustBracketTheStep) {
  const auto load = [](const std::string& t, const std::string& f) {
    (void)load_engine_settings_text(t, f);
  };
  const std::string grid = "campaign.prediction_grid.";
  // The bounds are checked only with the grid on (the file has it off).
  expect_rule("engine.yaml", load, {{grid + "span_factor", "1.2"}}, grid + "span_factor",
              "must be 0 (a fixed step) or >= 1.5");
  expect_rule("engine.yaml", load, {{grid + "span_factor", "3"}, {grid + "dt_min_h", "6.0"}},
              grid + "dt_min_h", "must be <= campaign.prediction_dt_h");
  expect_rule("engine.yaml", load, {{grid + "span_factor", "3"}, {grid + "dt_max_h", "4.0"}},
              grid + "dt_max_h", "must be >= campaign.prediction_dt_h");
  (void)load_engine_settings_text(source_text("engine.yaml"), "config/engine.yaml");
}

// The helicopter campaign's file: the hazard zone must hold c_eol, the settle time lie inside
// the window, the filter model be one the filter chains run, and one history exist.
TEST(SettingsRulesTest, HeliCampaignHazardZoneWindowAndModelAreChecked) {
  const auto load = [](const std::string& t, const std::string& f) {
    campaign::HeliCampaignConfig c;
    campaign::load_heli_campaign_text(t, f, c);
  };
  expect_rule("heli_campaign.yaml", load, {{"failure.hazard_c_lower", "0.95"}}, "failure.hazard_c_lower",
              "must be <= failure.c_eol");
  expect_rule("heli_campaign.yaml", load, {{"failure.hazard_c_upper", "0.85"}}, "failure.hazard_c_upper",
              "must be >= failure.c_eol");
  expect_rule("heli_campaign.yaml", load, {{"windows.settle_s", "2"}}, "windows.settle_s",
              "must be < windows.window_s");
  expect_rule("heli_campaign.yaml", load, {{"prognosis.growth_form", "shape"}}, "prognosis.growth_form",
              "the filter chains run");
  expect_rule("heli_campaign.yaml", load, {{"histories.degraded", "0"}, {"histories.healthy", "0"}},
              "histories.healthy", "at least one history");
}

// The built-in file is the struct's defaults, key for key (the campaign's results in the README
// were run on the defaults before the file existed), and an override goes through its table.
TEST(SettingsUseTest, HeliCampaignFileIsTheDefaultsAndOverridesAreChecked) {
  const campaign::HeliCampaignConfig loaded = campaign::load_heli_campaign_settings("");
  campaign::HeliCampaignConfig def, file = loaded;
  const FieldTable a = campaign::heli_campaign_field_table(def), b = campaign::heli_campaign_field_table(file);
  ASSERT_EQ(a.fields().size(), b.fields().size());
  for (std::size_t i = 0; i < a.fields().size(); ++i)
    EXPECT_EQ(field_value_text(a.fields()[i]), field_value_text(b.fields()[i])) << a.fields()[i].path;
  campaign::HeliCampaignConfig c = loaded;
  campaign::apply_heli_campaign_setting(c, "windows.window_s=4", "--setting");
  EXPECT_EQ(c.window_s, 4.0);
  try {
    campaign::apply_heli_campaign_setting(c, "windows.settle_s=5", "--setting");
    ADD_FAILURE() << "settle_s above window_s accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "windows.settle_s");
    EXPECT_EQ(c.settle_s, loaded.settle_s);  // unchanged
  }
  c.particles = 5;  // as a command-line option would set it
  EXPECT_THROW(campaign::check_heli_campaign_settings(c, "command line"), ConfigError);
}

TEST(SettingsRulesTest, HilHealthyFlightsMustBeFewerThanTheFlights) {
  const auto load = [](const std::string& t, const std::string& f) {
    hil::LifeConfig c;
    hil::load_life_text(t, f, c);
  };
  expect_rule("hil.yaml", load, {{"healthy_flights", "60"}}, "healthy_flights",
              "must be below flights (60)");
}

// ---------------------------------------------------------------------------------------------
// What the loaded files feed.

TEST(SettingsUseTest, CampaignConfigCombinesTheFourFilesAndTheFilesAreRead) {
  const campaign::CampaignConfig builtin = campaign::load_campaign_config({});
  EXPECT_EQ(builtin.bit.dp_levels_pa, load_builtin_bit_config().dp_levels_pa);
  EXPECT_EQ(builtin.engine.front.feature_min_samples,
            load_builtin_engine_settings().front.feature_min_samples);
  // A file given by path is read instead of the built-in copy.
  campaign::CampaignFiles files;
  files.bit = std::string(EHSA_SOURCE_DIR) + "/config/no_such_bit.yaml";
  try {
    (void)campaign::load_campaign_config(files);
    FAIL() << "read the built-in copy instead of the given file";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), files.bit);
  }
}

TEST(SettingsUseTest, EngineFrontEndFollowsTheBitLevels) {
  const EngineSettings s = load_builtin_engine_settings();
  BitConfig bit = load_builtin_bit_config();
  bit.dp_levels_pa = {10e6, 2e6, 6e6};
  bit.approach_s = 0.25;
  bit.dwell_s = 0.5;
  const engine::EngineConfig c = bit_engine_config(s.front, bit);
  const features::PressureGainConfig& g = c.chains[0].pressure_gain.gain;
  const double m = s.front.feature_dp_margin_of_lowest_level;
  EXPECT_EQ(g.dp_min_pa, 2e6 - m * 2e6);
  EXPECT_EQ(g.dp_max_pa, 10e6 + m * 2e6);
  EXPECT_EQ(g.min_dp_spread_pa, s.front.feature_min_dp_spread_of_level_span * 8e6);
  EXPECT_EQ(c.chains[0].pressure_gain.settle_s, 0.75);
  EXPECT_EQ(g.min_samples, static_cast<std::uint32_t>(s.front.feature_min_samples));
  const engine::ScreenedChannel* pos = engine::find_channel(c.checks, core::kChPos);
  ASSERT_NE(pos, nullptr);
  EXPECT_EQ(pos->limits.stuck_frames, static_cast<std::uint32_t>(s.front.checks_pos_stuck_frames));
  // The CUSUM off and the sensor check on in the reference file; switched, their values pass
  // through.
  EXPECT_FALSE(c.chains[0].detector.cusum_enabled);
  EXPECT_TRUE(c.chains[0].sensor_check.enabled);
  EngineSettings off = s;
  off.front.sensor_check_enabled = false;
  EXPECT_FALSE(bit_engine_config(off.front, bit).chains[0].sensor_check.enabled);
  EngineSettings on = s;
  on.front.detector_cusum_enabled = true;
  on.front.sensor_check_enabled = true;
  const engine::EngineConfig d = bit_engine_config(on.front, bit);
  EXPECT_TRUE(d.chains[0].detector.cusum_enabled);
  EXPECT_EQ(d.chains[0].detector.cusum_drift, s.front.detector_cusum_drift);
  EXPECT_EQ(d.chains[0].detector.cusum_threshold, s.front.detector_cusum_threshold);
  EXPECT_TRUE(d.chains[0].sensor_check.enabled);
  EXPECT_EQ(d.chains[0].sensor_check.baseline_bits,
            static_cast<std::uint32_t>(s.front.sensor_check_baseline_bits));
  EXPECT_EQ(d.chains[0].sensor_check.limit_pa, s.front.sensor_check_limit_pa);
}

TEST(SettingsUseTest, HilProfileScalesWithTheFlightLength) {
  const EngineSettings s = load_builtin_engine_settings();
  engine::EngineConfig c = engine::default_engine_config();
  apply_hil_settings(s.hil, 2.5, c);
  const engine::ChainConfig& ch = c.chains[0];
  EXPECT_EQ(ch.prediction_dt_h, 2.5);
  EXPECT_EQ(ch.rul_summary.histogram_bin_width, s.hil.rul_histogram_bin_width_flights * 2.5);
  EXPECT_EQ(ch.detector.window, static_cast<std::size_t>(s.hil.detector_window));
}

// ---------------------------------------------------------------------------------------------
// --setting file:key=value: one key of a file through its table, the rules once at the end.

TEST(SettingOverrideTest, EveryKeyOfEveryFileCanBeSetAndIsCheckedByItsTable) {
  campaign::SelectionConfig s;
  campaign::CampaignConfig c = campaign::load_campaign_config({}, &s);
  // Each file's table, with every key set to its own value: accepted and unchanged.
  for (const SettingsFile& f : settings_files()) {
    if (f.name == "hil.yaml" || f.name == "heli_campaign.yaml") continue;  // ehsa-hil's, ehsa-campaign heli's (below)
    Bound b;
    const FieldTable t = f.table(b);
    const std::string stem = f.name.substr(0, f.name.find('.'));
    for (const Field& field : t.fields()) {
      // Reading the current value through a table bound to the loaded configuration.
      Bound now;
      now.bit = c.bit;
      now.engine = c.engine;
      now.life = c.life;
      now.failure = c.failure;
      now.campaign = c;
      now.selection = s;
      const FieldTable current = f.table(now);
      const std::string value = field_value_text(*current.find(field.path));
      EXPECT_NO_THROW(campaign::apply_setting(c, s, stem + ":" + field.path + "=" + value))
          << stem << ":" << field.path;
    }
  }
  // ehsa-campaign heli's file: its own --setting, key=value.
  campaign::HeliCampaignConfig h = campaign::load_heli_campaign_settings("");
  {
    campaign::HeliCampaignConfig bound;
    const FieldTable keys = campaign::heli_campaign_field_table(bound);
    for (const Field& field : keys.fields()) {
      campaign::HeliCampaignConfig now = h;
      const std::string value = field_value_text(*campaign::heli_campaign_field_table(now).find(field.path));
      EXPECT_NO_THROW(campaign::apply_heli_campaign_setting(h, field.path + "=" + value, "--setting")) << field.path;
    }
  }
  campaign::apply_heli_campaign_setting(h, "prognosis.growth_form=exponential", "--setting");
  EXPECT_EQ(h.growth_form, prognosis::GrowthForm::kExponential);
  // A change arrives where the key says.
  campaign::apply_setting(c, s, "bit:level_s=0.75");
  EXPECT_EQ(c.bit.level_s, 0.75);
  campaign::apply_setting(c, s, "bit.yaml:dp_levels_pa=10e6, 5e6");
  EXPECT_EQ(c.bit.dp_levels_pa, (std::vector<double>{10e6, 5e6}));
  campaign::apply_setting(c, s, "engine:campaign.horizon_steps=200");
  EXPECT_EQ(c.engine.campaign.horizon_steps, 200);
  campaign::apply_setting(c, s, "life:failure.rated_dp_pa=2e7");
  EXPECT_EQ(c.failure.rated_dp_pa, 2e7);
  campaign::apply_setting(c, s, "campaign:select_features.levels=4");
  EXPECT_EQ(s.levels, 4);
}

TEST(SettingOverrideTest, BadSettingsNameTheOptionAndTheKey) {
  campaign::SelectionConfig s;
  campaign::CampaignConfig c = campaign::load_campaign_config({}, &s);
  const campaign::CampaignConfig before = c;
  const auto error_of = [&](const std::string& text) {
    try {
      campaign::apply_setting(c, s, text);
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), "--setting") << e.what();
      return std::string(e.what());
    }
    ADD_FAILURE() << text << ": accepted";
    return std::string();
  };
  EXPECT_EQ(error_of("bit:level_s=-1"),
            "--setting: level_s: value -1 below minimum 0.001 (s)");
  EXPECT_EQ(error_of("bit:dp_levels_pa=12e6"),
            "--setting: dp_levels_pa: expected at least 2 values, got 1");
  EXPECT_EQ(error_of("bit:dp_levels_pa=12e6,x"),
            "--setting: dp_levels_pa[1]: expected a number, got 'x'");
  EXPECT_NE(error_of("engine:feature.min_sample=5").find("did you mean 'feature.min_samples'"),
            std::string::npos);
  EXPECT_NE(error_of("nope:a=1").find("unknown settings file 'nope'"), std::string::npos);
  EXPECT_NE(error_of("level_s=1").find("expected file:key=value"), std::string::npos);
  // Nothing was changed by a refused setting.
  EXPECT_EQ(c.bit.level_s, before.bit.level_s);
  EXPECT_EQ(c.bit.dp_levels_pa, before.bit.dp_levels_pa);
}

TEST(SettingOverrideTest, CrossFieldRulesApplyOnceEveryKeyIsSet) {
  campaign::SelectionConfig s;
  campaign::CampaignConfig c = campaign::load_campaign_config({}, &s);
  // Raising both ends of a range one key at a time passes through a reversed range.
  campaign::apply_setting(c, s, "life:histories.hours_per_flight_min=4");
  campaign::apply_setting(c, s, "life:histories.hours_per_flight_max=5");
  EXPECT_NO_THROW(campaign::check_settings(c, s, "command line"));
  campaign::apply_setting(c, s, "campaign:persistence_k=5");
  try {
    campaign::check_settings(c, s, "command line");
    FAIL() << "persistence k > n accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "command line: persistence_k: must be <= persistence_n");
  }

  hil::LifeConfig h = hil::load_life_config({});
  hil::apply_setting(h, "hil:flights=3");
  EXPECT_THROW(hil::check_settings(h, "command line"), ConfigError);  // 24 healthy of 3
  hil::apply_setting(h, "hil:healthy_flights=2");
  EXPECT_NO_THROW(hil::check_settings(h, "command line"));
  EXPECT_EQ(h.flights, 3u);
  hil::apply_setting(h, "engine:hil.detector.window=12");
  EXPECT_EQ(h.engine.hil.detector_window, 12);
  EXPECT_THROW(hil::apply_setting(h, "campaign:seed=1"), ConfigError);  // not ehsa-hil's
}

}  // namespace
}  // namespace ehsa::sim
