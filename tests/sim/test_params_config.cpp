// EhsaParams through the YAML loader and --param, on the real plant table and the committed
// reference file config/ehsa_reference.yaml.
#include <gtest/gtest.h>

#include <string>

#include "ehsa/core/rng.hpp"
#include "ehsa/plant/ehsa/params.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/embedded.hpp"
#include "ehsa/sim/params_config.hpp"
#include "ehsa/sim/scenario_config.hpp"

namespace ehsa::sim {
namespace {

const std::string kReferencePath = std::string(EHSA_SOURCE_DIR) + "/config/ehsa_reference.yaml";

// 1-based line of the first occurrence of `needle` in `text`, computed independently of yaml-cpp.
int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  int line = 1;
  for (std::size_t i = 0; i < pos; ++i) line += text[i] == '\n' ? 1 : 0;
  return line;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

// `text` with the value of the (first) line starting with `key_prefix` ("  name:") set to
// `value`, whatever it was; the comment is kept.
std::string with_value(std::string text, const std::string& key_prefix, const std::string& value) {
  const auto pos = text.find("\n" + key_prefix);
  EXPECT_NE(pos, std::string::npos) << key_prefix;
  if (pos == std::string::npos) return text;
  const auto begin = pos + 1 + key_prefix.size();
  const auto end = text.find_first_of("#\n", begin);
  text.replace(begin, end - begin, " " + value + "   ");
  return text;
}

class ParamsConfigTest : public ::testing::Test {
 protected:
  ConfigError load_error(const std::string& text) {
    try {
      (void)load_params_text(text, "ref.yaml");
    } catch (const ConfigError& e) {
      return e;
    }
    ADD_FAILURE() << "no ConfigError";
    return ConfigError("", 0, 0, "", "");
  }
  const std::string reference_ = read_text_file(kReferencePath);
};

TEST_F(ParamsConfigTest, ReferenceFileLoadsToExactlyTheStructDefaults) {
  const plant::EhsaParams loaded = load_params_file(kReferencePath);
  // Round-trip texts are equal exactly when the doubles are.
  EXPECT_EQ(param_values(loaded), param_values(plant::EhsaParams{}));
}

TEST_F(ParamsConfigTest, BuiltinParametersAreTheStructDefaults) {
  EXPECT_EQ(param_values(load_builtin_params()), param_values(plant::EhsaParams{}));
}

TEST_F(ParamsConfigTest, EmbeddedCopiesEqualTheFilesOnDisk) {
  EXPECT_EQ(std::string(embedded_file("ehsa_reference.yaml")), reference_);
  EXPECT_EQ(std::string(embedded_file("scenarios.yaml")),
            read_text_file(std::string(EHSA_SOURCE_DIR) + "/config/scenarios.yaml"));
}

TEST_F(ParamsConfigTest, UnknownBuiltinFileIsAConfigErrorNamingIt) {
  try {
    (void)embedded_file("nope.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "<builtin>/nope.yaml");
  }
}

TEST_F(ParamsConfigTest, TableCoversEveryFieldOnceWithAUnitlessDash) {
  plant::EhsaParams p;
  const FieldTable t = param_table(p);
  const auto paths = t.paths();
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (std::size_t j = i + 1; j < paths.size(); ++j) EXPECT_NE(paths[i], paths[j]);
  }
  const Field* f = t.find("fluid.air_content");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->unit, "");  // the plant's "-" means dimensionless: not printed
  EXPECT_EQ(t.find("servovalve.rated_current_a")->unit, "A");
}

TEST_F(ParamsConfigTest, OutOfRangeValueNamesFileLineKeyValueAndLimit) {
  const std::string text = with_value(reference_, "  rated_current_a:", "-3");
  const ConfigError e = load_error(text);
  const int line = line_of(text, "rated_current_a: -3");
  EXPECT_EQ(std::string(e.what()), "ref.yaml:" + std::to_string(line) +
                                       ":20: servovalve.rated_current_a: value -3 below minimum "
                                       "0.001 (A)");
}

TEST_F(ParamsConfigTest, MisspelledKeyGetsADidYouMeanAndItsLine) {
  const std::string text = replaced(reference_, "  k1_m3_s_pa:", "  k1_m3_s_p:");
  const ConfigError e = load_error(text);
  EXPECT_EQ(e.line(), line_of(text, "k1_m3_s_p:"));
  EXPECT_EQ(e.key_path(), "leakage.k1_m3_s_p");
  EXPECT_NE(std::string(e.what()).find("did you mean 'leakage.k1_m3_s_pa'"), std::string::npos)
      << e.what();
}

TEST_F(ParamsConfigTest, MissingKeyIsNamedWithItsSectionsLine) {
  const auto found = reference_.find("\n  viscous_n_s_m:");
  ASSERT_NE(found, std::string::npos);
  const auto start = found + 1;
  std::string text = reference_;
  text.erase(start, text.find('\n', start) - start + 1);
  const ConfigError e = load_error(text);
  EXPECT_EQ(e.key_path(), "friction.viscous_n_s_m");
  // yaml-cpp marks a block mapping at its first key: the line after "friction:".
  EXPECT_EQ(e.line(), line_of(text, "friction:\n") + 1);
  EXPECT_NE(std::string(e.what()).find("missing key (required in the mapping 'friction'"),
            std::string::npos)
      << e.what();
}

TEST_F(ParamsConfigTest, CrossFieldRuleOfThePlantIsReportedAtTheKeysLine) {
  // K_m = 50 N m/rad is inside its range but far above K_a + K_w (r + b)^2 of the reference
  // valve (a few N m/rad): a latching torque motor, which validate() rejects.
  const std::string text = with_value(reference_, "  magnetic_spring_n_m_rad:", "50");
  const ConfigError e = load_error(text);
  EXPECT_EQ(e.key_path(), "servovalve.magnetic_spring_n_m_rad");
  EXPECT_EQ(e.line(), line_of(text, "magnetic_spring_n_m_rad: 50"));
}

TEST_F(ParamsConfigTest, EnumFieldRejectsAnUnknownFluid) {
  const ConfigError e = load_error(replaced(reference_, "type: MIL-PRF-5606", "type: Skydrol"));
  EXPECT_EQ(e.key_path(), "fluid.type");
  EXPECT_NE(std::string(e.what()).find("MIL-PRF-83282"), std::string::npos);
}

TEST_F(ParamsConfigTest, OverrideChangesOnlyTheNamedField) {
  plant::EhsaParams p;
  apply_param_overrides(p, {"leakage.k1_m3_s_pa=2e-13", "fluid.type=MIL-PRF-83282"});
  EXPECT_EQ(p.leakage.k1_m3_s_pa, 2e-13);
  EXPECT_EQ(p.fluid.type, plant::kFluidMil83282);
  plant::EhsaParams expected;
  expected.leakage.k1_m3_s_pa = 2e-13;
  expected.fluid.type = plant::kFluidMil83282;
  EXPECT_EQ(param_values(p), param_values(expected));
}

TEST_F(ParamsConfigTest, BadOverrideNamesTheKeyAndLeavesParamsUnchanged) {
  plant::EhsaParams p;
  try {
    apply_param_overrides(p, {"leakage.k1_m3_s_pa=2e-13", "leakage.k1_m3_s_pa=abc"});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "--param");
    EXPECT_EQ(e.key_path(), "leakage.k1_m3_s_pa");
    EXPECT_NE(std::string(e.what()).find("expected a number, got 'abc'"), std::string::npos);
  }
  EXPECT_EQ(param_values(p), param_values(plant::EhsaParams{}));
  try {
    apply_param_override(p, "servovalve.magnetic_spring_n_m_rad=50");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "servovalve.magnetic_spring_n_m_rad");
  }
  EXPECT_EQ(p.servovalve.magnetic_spring_n_m_rad, plant::EhsaParams{}.servovalve.magnetic_spring_n_m_rad);
}

TEST_F(ParamsConfigTest, ReferenceFileIsAFixedPointOfTheWriter) {
  // The committed file is exactly what --write-params makes of the defaults with its own
  // comments: so regenerating it after a plant change only adds or changes what changed.
  EXPECT_EQ(params_to_yaml(plant::EhsaParams{}, reference_), reference_);
}

TEST_F(ParamsConfigTest, WrittenParametersReadBackExactly) {
  plant::EhsaParams p;
  p.leakage.k1_m3_s_pa = 1.0 / 3.0 * 1e-13;   // needs all 17 digits
  p.fluid.type = plant::kFluidMil83282;
  p.sensors.rod_lvdt.ch.adc_bits = 16;
  p.load.gusts_enabled = !p.load.gusts_enabled;
  p.mechanics.initial_position_m = -0.0123456789;
  const std::string text = params_to_yaml(p);  // no previous file: generated comments
  EXPECT_EQ(param_values(load_params_text(text, "written.yaml")), param_values(p));
}

TEST_F(ParamsConfigTest, WriterKeepsOldCommentsAndAddsNewKeys) {
  // A previous file lacking a key (as after the plant adds a field) still lends its comments.
  const auto found = reference_.find("\n  viscous_n_s_m:");
  ASSERT_NE(found, std::string::npos);
  std::string old = reference_;
  old.erase(found + 1, old.find('\n', found + 1) - found);
  const std::string text = params_to_yaml(plant::EhsaParams{}, old);
  EXPECT_NE(text.find("\n  viscous_n_s_m: 3000 "), std::string::npos);
  EXPECT_NE(text.find("# [E] (N s/m); valid [0, 1e6]"), std::string::npos) << text;
  EXPECT_NE(text.find("PHYSICS.md: F0 100-300 N"), std::string::npos);  // an old comment kept
}

// "Never a crash": whatever the bytes, the loader either succeeds or throws ConfigError (no
// other exception type, no signal). Mutations of the real file exercise the structure-aware
// paths (YAML punctuation, anchors, tags, flow style); random bytes the text check.
TEST_F(ParamsConfigTest, MutatedOrRandomInputGivesOnlyConfigErrors) {
  core::Rng rng(20261213);
  const std::string specials = ":-[]{}&*!|>'\"%@`#,?\n\t ~.0e+";
  int config_errors = 0;
  for (int i = 0; i < 400; ++i) {
    std::string text = reference_;
    if (i % 4 == 3) {
      text.assign(static_cast<std::size_t>(rng.below(300)), '\0');
      for (char& c : text) c = static_cast<char>(rng.below(256));
    } else {
      for (int m = 0; m < 1 + static_cast<int>(rng.below(4)); ++m) {
        const auto pos = static_cast<std::size_t>(rng.below(text.size()));
        switch (rng.below(3)) {
          case 0:
            text.erase(pos, static_cast<std::size_t>(rng.below(40)));
            break;
          case 1:
            text.insert(pos, 1, specials[static_cast<std::size_t>(rng.below(specials.size()))]);
            break;
          default:
            text[pos] = specials[static_cast<std::size_t>(rng.below(specials.size()))];
            break;
        }
      }
    }
    try {
      (void)load_params_text(text, "fuzz.yaml");
    } catch (const ConfigError& e) {
      ++config_errors;
      EXPECT_EQ(e.file(), "fuzz.yaml");
    } catch (const std::exception& e) {
      ADD_FAILURE() << "non-ConfigError exception: " << e.what() << "\ninput:\n" << text;
    }
  }
  // Most mutations must be caught (a comment-only change is the usual survivor).
  EXPECT_GT(config_errors, 200);
}

}  // namespace
}  // namespace ehsa::sim
