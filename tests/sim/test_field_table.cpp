// The validated configuration mechanism (FieldTable + YAML + --param) on a small table that
// mirrors the shape of the plant's: sections, reals with ranges and units, an int, a bool and an
// enum. Each error class must name the file, the line (and column) and the key path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/field_table.hpp"

namespace ehsa::sim {
namespace {

struct Demo {
  double rated_current_a = 0.01;
  double k1_m3_s_pa = 4e-15;
  int max_order = 5;
  bool noise_enabled = true;
  int fluid = 0;
};

const char* const kFluids[] = {"MIL-PRF-5606", "MIL-PRF-83282"};

class FieldTableTest : public ::testing::Test {
 protected:
  FieldTableTest() {
    table_.add_real("servovalve.rated_current_a", d_.rated_current_a, 0.001, 1.0, "A", "E");
    table_.add_real("leakage.k1_m3_s_pa", d_.k1_m3_s_pa, 0.0, 1e-9, "m^3/(s Pa)", "E");
    table_.add_integer("integrator.max_order", d_.max_order, 1, 5);
    table_.add_bool("sensors.noise_enabled", d_.noise_enabled);
    table_.add_choice(
        "fluid.type", {kFluids[0], kFluids[1]},
        [this] { return static_cast<std::size_t>(d_.fluid); },
        [this](std::size_t i) { d_.fluid = static_cast<int>(i); });
  }

  // A complete valid document with `line2` as the second line of the servovalve section.
  static std::string doc(const std::string& servovalve_value = "0.02") {
    return "servovalve:\n"                                      // line 1
           "  rated_current_a: " + servovalve_value + "\n"      // line 2
           "leakage:\n"                                         // line 3
           "  k1_m3_s_pa: 2.0e-13\n"                            // line 4
           "integrator:\n"                                      // line 5
           "  max_order: 3\n"                                   // line 6
           "sensors:\n"                                         // line 7
           "  noise_enabled: false\n"                           // line 8
           "fluid:\n"                                           // line 9
           "  type: MIL-PRF-83282\n";                           // line 10
  }

  // Loads `text` expecting a ConfigError and returns it.
  ConfigError load_error(const std::string& text, const std::string& file = "t.yaml") {
    try {
      load_yaml_text(text, file, table_);
    } catch (const ConfigError& e) {
      return e;
    }
    ADD_FAILURE() << "no ConfigError for:\n" << text;
    return ConfigError("", 0, 0, "", "");
  }

  Demo d_;
  FieldTable table_;
};

TEST_F(FieldTableTest, LoadsEveryKindOfValue) {
  load_yaml_text(doc(), "t.yaml", table_);
  EXPECT_EQ(d_.rated_current_a, 0.02);
  EXPECT_EQ(d_.k1_m3_s_pa, 2.0e-13);
  EXPECT_EQ(d_.max_order, 3);
  EXPECT_FALSE(d_.noise_enabled);
  EXPECT_EQ(d_.fluid, 1);
}

TEST_F(FieldTableTest, ValueBelowMinimumNamesFileLineKeyValueAndLimit) {
  const ConfigError e = load_error(doc("-3"));
  // "  rated_current_a: -3": the value starts at column 20 (1-based).
  EXPECT_STREQ(e.what(), "t.yaml:2:20: servovalve.rated_current_a: value -3 below minimum 0.001 (A)");
  EXPECT_EQ(e.file(), "t.yaml");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 20);
  EXPECT_EQ(e.key_path(), "servovalve.rated_current_a");
}

TEST_F(FieldTableTest, ValueAboveMaximumNamesTheLimit) {
  const ConfigError e = load_error(doc("2.5"));
  EXPECT_STREQ(e.what(), "t.yaml:2:20: servovalve.rated_current_a: value 2.5 above maximum 1 (A)");
}

TEST_F(FieldTableTest, InclusiveBoundsAreAccepted) {
  load_yaml_text(doc("0.001"), "t.yaml", table_);
  EXPECT_EQ(d_.rated_current_a, 0.001);
  load_yaml_text(doc("1"), "t.yaml", table_);
  EXPECT_EQ(d_.rated_current_a, 1.0);
}

TEST_F(FieldTableTest, UnknownKeyGivesItsLineAndADidYouMean) {
  std::string text = doc();
  text.replace(text.find("rated_current_a"), 15, "rated_curent_a");
  const ConfigError e = load_error(text);
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 3);
  EXPECT_EQ(e.key_path(), "servovalve.rated_curent_a");
  EXPECT_NE(std::string(e.what()).find("unknown key (did you mean 'servovalve.rated_current_a'?)"),
            std::string::npos)
      << e.what();
}

TEST_F(FieldTableTest, UnknownSectionSuggestsTheNearestSection) {
  std::string text = doc();
  text.replace(text.find("leakage:"), 8, "leakge:");
  const ConfigError e = load_error(text);
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key_path(), "leakge");
  EXPECT_NE(std::string(e.what()).find("did you mean 'leakage'"), std::string::npos) << e.what();
}

TEST_F(FieldTableTest, MissingKeyIsNamedWithTheLineOfItsMapping) {
  std::string text2 = doc();
  // The integrator section is there but empty: the error points at it.
  text2.replace(text2.find("integrator:\n  max_order: 3\n"), 27, "integrator: {}\n");
  const ConfigError e = load_error(text2);
  EXPECT_EQ(e.key_path(), "integrator.max_order");
  EXPECT_EQ(e.line(), 5);
  EXPECT_NE(std::string(e.what()).find("missing key (required in the mapping 'integrator' at line 5)"),
            std::string::npos)
      << e.what();
}

TEST_F(FieldTableTest, MissingSectionIsReportedAtTheTopLevelMapping) {
  std::string text = doc();
  text.erase(text.find("fluid:\n"));
  const ConfigError e = load_error(text);
  EXPECT_EQ(e.key_path(), "fluid.type");
  EXPECT_EQ(e.line(), 1);
  EXPECT_NE(std::string(e.what()).find("missing key"), std::string::npos);
}

TEST_F(FieldTableTest, StringWhereANumberGoesIsATypeError) {
  const ConfigError e = load_error(doc("ten"));
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key_path(), "servovalve.rated_current_a");
  EXPECT_NE(std::string(e.what()).find("expected a number, got 'ten'"), std::string::npos);
}

TEST_F(FieldTableTest, TrailingGarbageAfterANumberIsATypeError) {
  const ConfigError e = load_error(doc("1e3x"));
  EXPECT_NE(std::string(e.what()).find("expected a number, got '1e3x'"), std::string::npos);
}

TEST_F(FieldTableTest, QuotedNumberIsAStringNotANumber) {
  const ConfigError e = load_error(doc("\"0.02\""));
  EXPECT_NE(std::string(e.what()).find("quoted string"), std::string::npos) << e.what();
}

TEST_F(FieldTableTest, SequenceWhereAScalarGoesIsATypeError) {
  const ConfigError e = load_error(doc("[0.01, 0.02]"));
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("expected a single value, got a sequence"),
            std::string::npos);
}

TEST_F(FieldTableTest, ScalarWhereASectionGoesIsATypeError) {
  std::string text = doc();
  text.replace(text.find("integrator:\n  max_order: 3\n"), 27, "integrator: 3\n");
  const ConfigError e = load_error(text);
  EXPECT_EQ(e.key_path(), "integrator");
  EXPECT_EQ(e.line(), 5);
  EXPECT_NE(std::string(e.what()).find("expected a mapping"), std::string::npos);
}

TEST_F(FieldTableTest, NanAndInfinityAreRejectedInEverySpelling) {
  for (const char* v : {".nan", ".NaN", "nan", ".inf", "-.inf", "+.inf", "inf", "-Infinity"}) {
    const ConfigError e = load_error(doc(v));
    EXPECT_EQ(e.line(), 2) << v;
    EXPECT_NE(std::string(e.what()).find("is not finite"), std::string::npos) << e.what();
  }
}

TEST_F(FieldTableTest, NumberOverflowingADoubleIsRejected) {
  const ConfigError e = load_error(doc("1e999"));
  EXPECT_NE(std::string(e.what()).find("out of the range of a double"), std::string::npos);
}

TEST_F(FieldTableTest, NonIntegerForAnIntegerFieldIsATypeError) {
  std::string text = doc();
  text.replace(text.find("max_order: 3"), 12, "max_order: 2.5");
  const ConfigError e = load_error(text);
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.key_path(), "integrator.max_order");
  EXPECT_NE(std::string(e.what()).find("expected an integer"), std::string::npos);
}

TEST_F(FieldTableTest, BoolAcceptsOnlyTrueOrFalse) {
  std::string text = doc();
  text.replace(text.find("noise_enabled: false"), 20, "noise_enabled: yes");
  const ConfigError e = load_error(text);
  EXPECT_EQ(e.line(), 8);
  EXPECT_NE(std::string(e.what()).find("expected true or false, got 'yes'"), std::string::npos);
}

TEST_F(FieldTableTest, UnknownEnumNameListsTheChoicesAndSuggestsOne) {
  std::string text = doc();
  text.replace(text.find("MIL-PRF-83282"), 13, "MIL-PRF-8328");
  const ConfigError e = load_error(text);
  EXPECT_EQ(e.line(), 10);
  EXPECT_EQ(e.key_path(), "fluid.type");
  const std::string w = e.what();
  EXPECT_NE(w.find("is not one of: MIL-PRF-5606, MIL-PRF-83282"), std::string::npos) << w;
  EXPECT_NE(w.find("did you mean 'MIL-PRF-83282'"), std::string::npos) << w;
}

TEST_F(FieldTableTest, DuplicateKeyIsAnErrorAtTheSecondOccurrence) {
  std::string text = doc();
  text.insert(text.find("leakage:"), "  rated_current_a: 0.03\n");  // becomes line 3
  const ConfigError e = load_error(text);
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("duplicate key (first given at line 2)"), std::string::npos);
}

TEST_F(FieldTableTest, DottedKeysReachTheSamePathsAndCountAsDuplicates) {
  std::string text = doc();
  const std::string nested = "leakage:\n  k1_m3_s_pa: 2.0e-13\n";
  text.replace(text.find(nested), nested.size(), "leakage.k1_m3_s_pa: 3.0e-13\n");
  load_yaml_text(text, "t.yaml", table_);
  EXPECT_EQ(d_.k1_m3_s_pa, 3.0e-13);
  const ConfigError e = load_error(doc() + "leakage.k1_m3_s_pa: 3.0e-13\n");  // line 11
  EXPECT_EQ(e.line(), 11);
  EXPECT_NE(std::string(e.what()).find("duplicate key (first given at line 4)"), std::string::npos)
      << e.what();
}

TEST_F(FieldTableTest, MissingValueIsAnError) {
  const ConfigError e = load_error(doc(""));
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("missing value"), std::string::npos);
}

TEST_F(FieldTableTest, EmptyAndCommentOnlyFilesGiveAClearError) {
  for (const char* text : {"", "   \n\n", "# only a comment\n"}) {
    const ConfigError e = load_error(text, "empty.yaml");
    EXPECT_EQ(e.file(), "empty.yaml");
    EXPECT_NE(std::string(e.what()).find("file is empty"), std::string::npos) << e.what();
  }
}

TEST_F(FieldTableTest, BinaryGarbageIsRejectedAsNotText) {
  const std::string bytes("\x7f" "ELF\x02\x01\x01\x00\x00\xff\xfe\n", 13);
  const ConfigError e = load_error(bytes, "garbage.bin");
  EXPECT_EQ(e.file(), "garbage.bin");
  EXPECT_NE(std::string(e.what()).find("not a text file"), std::string::npos) << e.what();
  const ConfigError e2 = load_error("a: 1\nb: \xff\xfe\n", "latin.yaml");
  EXPECT_EQ(e2.line(), 2);
  EXPECT_NE(std::string(e2.what()).find("invalid UTF-8"), std::string::npos) << e2.what();
}

TEST_F(FieldTableTest, YamlSyntaxErrorCarriesTheParserLine) {
  const ConfigError e = load_error("servovalve:\n  rated_current_a: [1, 2\nleakage: 3\n");
  EXPECT_GE(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
}

TEST_F(FieldTableTest, NonMappingRootIsRejected) {
  const ConfigError e = load_error("- 1\n- 2\n");
  EXPECT_NE(std::string(e.what()).find("expected a mapping of keys at the top level, got a sequence"),
            std::string::npos)
      << e.what();
}

TEST_F(FieldTableTest, OverrideSetsTheValueThroughTheSameTable) {
  apply_override(table_, "leakage.k1_m3_s_pa=2e-13");
  EXPECT_EQ(d_.k1_m3_s_pa, 2e-13);
  apply_override(table_, " fluid.type = MIL-PRF-83282");
  EXPECT_EQ(d_.fluid, 1);
}

TEST_F(FieldTableTest, OverrideErrorsNameTheKey) {
  try {
    apply_override(table_, "leakage.k1_m3_s_pa=-1");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "--param: leakage.k1_m3_s_pa: value -1 below minimum 0 (m^3/(s Pa))");
  }
  try {
    apply_override(table_, "leakage.k1_m3_s_p=1e-13");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "leakage.k1_m3_s_p");
    EXPECT_NE(std::string(e.what()).find("did you mean 'leakage.k1_m3_s_pa'"), std::string::npos);
  }
  try {
    apply_override(table_, "leakage.k1_m3_s_pa");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("expected key=value"), std::string::npos);
  }
  try {
    apply_override(table_, "servovalve.rated_current_a=1e3x");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "servovalve.rated_current_a");
  }
}

TEST_F(FieldTableTest, RealValuesRoundTripThroughTheirText) {
  d_.k1_m3_s_pa = 1.0 / 3.0 * 1e-13;
  const Field* f = table_.find("leakage.k1_m3_s_pa");
  ASSERT_NE(f, nullptr);
  const double before = d_.k1_m3_s_pa;
  apply_override(table_, "leakage.k1_m3_s_pa=" + field_value_text(*f));
  EXPECT_EQ(d_.k1_m3_s_pa, before);  // the shortest round-trip text is exact by construction
}

// Integer keys bound to integer types other than int (the settings' counts and seeds).
TEST(FieldTableCountTest, BindsWideAndUnsignedIntegersWithTheirLimits) {
  std::uint64_t seed = 0;
  std::size_t particles = 0;
  std::uint32_t flights = 0;
  FieldTable t;
  t.add_count("seed", seed, 0, 4294967295.0);
  t.add_count("particles", particles, 10, 1000);
  t.add_count("flights", flights, 2, 100000);
  load_yaml_text("seed: 4294967295\nparticles: 1000\nflights: 60\n", "c.yaml", t);
  EXPECT_EQ(seed, 4294967295u);
  EXPECT_EQ(particles, 1000u);
  EXPECT_EQ(flights, 60u);
  EXPECT_EQ(field_value_text(*t.find("seed")), "4294967295");
  apply_override(t, "flights=7");
  EXPECT_EQ(flights, 7u);
  try {
    apply_override(t, "particles=-3");
    FAIL() << "a negative count was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "particles");
    EXPECT_NE(e.message().find("below minimum 10"), std::string::npos) << e.what();
  }
  EXPECT_EQ(particles, 1000u);
  try {
    apply_override(t, "seed=1.5");
    FAIL() << "a fraction was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(e.message().find("expected an integer"), std::string::npos) << e.what();
  }
}

TEST(FieldTableLocationTest, LoadReportsWhereEachValueWasWritten) {
  double a = 0.0, b = 0.0;
  FieldTable t;
  t.add_real("a", a, 0, 10, "");
  t.add_real("s.b", b, 0, 10, "");
  std::map<std::string, SourceLocation> at;
  load_yaml_text("# comment\na: 1\ns:\n  b:   2\n", "c.yaml", t, &at);
  ASSERT_EQ(at.size(), 2u);
  EXPECT_EQ(at.at("a").file, "c.yaml");
  EXPECT_EQ(at.at("a").line, 2);
  EXPECT_EQ(at.at("a").column, 4);
  EXPECT_EQ(at.at("s.b").line, 4);
  EXPECT_EQ(at.at("s.b").column, 8);
}

TEST(FieldTableCheckTest, CheckValuesHoldsValuesSetInCodeToTheRules) {
  double a = 5.0;
  std::size_t n = 3;
  FieldTable t;
  t.add_real("a", a, 0, 10, "m");
  t.add_count("n", n, 1, 4);
  EXPECT_NO_THROW(check_values(t, "command line"));
  a = 10.5;
  try {
    check_values(t, "command line");
    FAIL() << "accepted a value above its maximum";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "command line");
    EXPECT_EQ(e.key_path(), "a");
    EXPECT_NE(e.message().find("value 10.5 above maximum 10 (m)"), std::string::npos) << e.what();
  }
  a = 1.0;
  n = 0;
  try {
    check_values(t, "command line");
    FAIL() << "accepted a count below its minimum";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "n");
  }
}

TEST(SuggestKeyTest, ProposesOnlyPlausibleTypos) {
  const std::vector<std::string> known = {"fluid.type", "servovalve.rated_current_a"};
  EXPECT_EQ(suggest_key("servovalve.rated_curent_a", known), "servovalve.rated_current_a");
  EXPECT_EQ(suggest_key("rated_current_a", known), "servovalve.rated_current_a");
  EXPECT_EQ(suggest_key("servovalve.rated", known), "servovalve.rated_current_a");  // cut short
  EXPECT_EQ(suggest_key("completely.different", known), "");
}

}  // namespace
}  // namespace ehsa::sim
