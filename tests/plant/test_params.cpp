#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <type_traits>

#include "ehsa/plant/degradation.hpp"
#include "ehsa/plant/ehsa/params.hpp"
#include "ehsa/plant/errors.hpp"

using namespace ehsa::plant;

namespace {
std::string message_of(const EhsaParams& p) {
  try {
    validate(p);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ParamsTest, ReferenceDefaultsAreValid) { EXPECT_NO_THROW(validate(EhsaParams{})); }

// Every field's default lies inside its own declared range and every path is unique: the table
// is what YAML, --param and validate() share, so a duplicate or a default outside the range
// would be a config that cannot round-trip.
TEST(ParamsTest, EveryPathIsUniqueAndEveryDefaultInsideItsRange) {
  EhsaParams p;
  std::set<std::string> paths;
  int count = 0;
  visit_params(p, [&](std::string_view path, auto& field, const ParamInfo& info) {
    ++count;
    EXPECT_TRUE(paths.insert(std::string(path)).second) << path;
    using T = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int>) {
      EXPECT_GE(field, info.min) << path;
      EXPECT_LE(field, info.max) << path;
    }
    const std::string tag = info.tag;
    EXPECT_TRUE(tag == "S" || tag == "R" || tag == "E" || tag == "D") << path;
  });
  EXPECT_GT(count, 100);
}

TEST(ParamsTest, RejectsNanNamingThePath) {
  EhsaParams p;
  p.leakage.k1_m3_s_pa = std::numeric_limits<double>::quiet_NaN();
  const std::string msg = message_of(p);
  EXPECT_NE(msg.find("leakage.k1_m3_s_pa"), std::string::npos) << msg;
  EXPECT_NE(msg.find("nan"), std::string::npos) << msg;
}

TEST(ParamsTest, RejectsOutOfRangeNamingValueAndLimit) {
  EhsaParams p;
  p.servovalve.rated_current_a = -0.01;
  const std::string msg = message_of(p);
  EXPECT_NE(msg.find("servovalve.rated_current_a"), std::string::npos) << msg;
  EXPECT_NE(msg.find("-0.01"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[0.001, 0.2] A"), std::string::npos) << msg;
  EhsaParams q;
  q.integrator.max_order = 7;
  EXPECT_NE(message_of(q).find("integrator.max_order"), std::string::npos);
  EhsaParams r;
  r.fluid.type = 5;
  EXPECT_NE(message_of(r).find("fluid.type"), std::string::npos);
}

// validate() reports and never repairs: the offending value is still there afterwards.
TEST(ParamsTest, ValidationNeverClampsTheValue) {
  EhsaParams p;
  p.friction.viscous_n_s_m = 2.0e6;
  EXPECT_THROW(validate(p), ParameterError);
  EXPECT_EQ(p.friction.viscous_n_s_m, 2.0e6);
}

TEST(ParamsTest, RejectsCrossFieldViolations) {
  EhsaParams p;
  p.servovalve.magnetic_spring_n_m_rad = 9.0;  // beats K_a + K_w (r + b)^2 = 7.8 N m/rad
  EXPECT_NE(message_of(p).find("servovalve.magnetic_spring_n_m_rad"), std::string::npos);
  EhsaParams q;
  q.sensors.dp.range_max = q.sensors.dp.range_min;
  EXPECT_NE(message_of(q).find("sensors.dp.range_max_pa"), std::string::npos);
}

TEST(ParamsTest, EnumFieldExposesItsNames) {
  EhsaParams p;
  visit_params(p, [&](std::string_view path, auto& field, const ParamInfo&) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<T, ParamEnum>) {
      if (path == "fluid.type") {
        EXPECT_STREQ(field.name(), "MIL-PRF-5606");
        field.value = field.find("MIL-PRF-83282");
      } else {
        EXPECT_EQ(path, "integrator.linear_solver");
        EXPECT_STREQ(field.name(), "eigen-dense");
        EXPECT_EQ(field.find("no-such-solver"), -1);
      }
    }
  });
  EXPECT_EQ(p.fluid.type, kFluidMil83282);
}

// Linear: halfway in time is halfway in value. Exp: geometric, halfway is sqrt(from * to).
TEST(ProfileTest, LinearAndExponentialShapesInterpolateAsDefined) {
  ParameterProfile lin{"leakage.k1_m3_s_pa", 4e-15, 4e-13, 10.0, 20.0, kShapeLinear};
  EXPECT_EQ(profile_value(lin, 0.0), 4e-15);
  EXPECT_NEAR(profile_value(lin, 15.0), 0.5 * (4e-15 + 4e-13), 1e-27);
  EXPECT_EQ(profile_value(lin, 30.0), 4e-13);
  ParameterProfile ex = lin;
  ex.shape = kShapeExp;
  EXPECT_NEAR(profile_value(ex, 15.0), std::sqrt(4e-15 * 4e-13), 1e-27);
  EhsaParams p;
  apply_profiles(p, {ex}, 15.0);
  EXPECT_NEAR(p.leakage.k1_m3_s_pa, 4e-14, 1e-26);
}

TEST(ProfileTest, RejectsUnknownPathsWrongTypesAndOutOfRangeTargets) {
  EXPECT_THROW(check_profile({"leakage.k9", 0, 1, 0, 1, kShapeLinear}), ParameterError);
  EXPECT_THROW(check_profile({"integrator.max_order", 1, 2, 0, 1, kShapeLinear}), ParameterError);
  EXPECT_THROW(check_profile({"leakage.k1_m3_s_pa", 0, 1.0, 0, 1, kShapeLinear}), ParameterError);
  EXPECT_THROW(check_profile({"leakage.k1_m3_s_pa", 0, 1e-13, 0, 1, kShapeExp}), ParameterError);
  EXPECT_THROW(check_profile({"leakage.k1_m3_s_pa", 1e-15, 1e-13, 2, 1, kShapeLinear}), ParameterError);
  EXPECT_NO_THROW(check_profile({"servovalve.magnet_strength", 1.0, 0.7, 0, 100, kShapeLinear}));
}
