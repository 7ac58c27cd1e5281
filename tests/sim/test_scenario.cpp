// Command generators against closed forms, and config/scenarios.yaml through the validated
// loader.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/scenario.hpp"
#include "ehsa/sim/scenario_config.hpp"

namespace ehsa::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

ScenarioSpec make(ScenarioType type) {
  ScenarioSpec s;
  s.name = "t";
  s.type = type;
  s.duration_s = 10.0;
  return s;
}

// First time in (a, b) where the command crosses `level` upwards or downwards, by bisection
// on the generator itself (independent of the generator's phase formula).
double crossing(const CommandProfile& p, double level, double a, double b) {
  double fa = p.at(a).pos_cmd_m - level;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    const double fm = p.at(m).pos_cmd_m - level;
    if ((fa < 0.0) == (fm < 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// Zero crossings of the command about its offset in [t0, t1], found on a fine grid.
std::vector<double> zero_crossings(const CommandProfile& p, double t0, double t1, double dt) {
  std::vector<double> z;
  const double x0 = p.spec().offset_m;
  double prev = p.at(t0).pos_cmd_m - x0;
  for (double t = t0 + dt; t <= t1; t += dt) {
    const double cur = p.at(t).pos_cmd_m - x0;
    if ((prev < 0.0) != (cur < 0.0)) z.push_back(crossing(p, x0, t - dt, t));
    prev = cur;
  }
  return z;
}

TEST(CommandProfileTest, StepSwitchesExactlyAtItsStartTime) {
  ScenarioSpec s = make(ScenarioType::kStep);
  s.offset_m = 0.002;
  s.amplitude_m = 0.001;
  s.start_s = 0.1;
  const CommandProfile p(s);
  EXPECT_EQ(p.at(0.0).pos_cmd_m, 0.002);
  EXPECT_EQ(p.at(std::nextafter(0.1, 0.0)).pos_cmd_m, 0.002);
  EXPECT_EQ(p.at(0.1).pos_cmd_m, 0.002 + 0.001);
  EXPECT_EQ(p.at(5.0).pos_cmd_m, 0.002 + 0.001);
  EXPECT_EQ(p.at(5.0).ext_force_n, 0.0);
}

TEST(CommandProfileTest, SineMatchesItsClosedFormAtGivenTimes) {
  ScenarioSpec s = make(ScenarioType::kSine);
  s.offset_m = -0.001;
  s.amplitude_m = 0.002;
  s.frequency_hz = 2.0;
  s.start_s = 0.25;
  const CommandProfile p(s);
  EXPECT_EQ(p.at(0.2).pos_cmd_m, -0.001);  // before the start: the offset
  // Quarter, half and three-quarter periods after the start: +A, 0, -A. Tolerance: sin of an
  // argument rounded to 1 ulp of ~10 rad is off by ~1e-15 relative, times A.
  EXPECT_NEAR(p.at(0.25 + 0.125).pos_cmd_m, -0.001 + 0.002, 1e-17);
  EXPECT_NEAR(p.at(0.25 + 0.25).pos_cmd_m, -0.001, 1e-17);
  EXPECT_NEAR(p.at(0.25 + 0.375).pos_cmd_m, -0.001 - 0.002, 1e-17);
  for (double t : {0.3, 1.1, 7.77}) {
    EXPECT_NEAR(p.at(t).pos_cmd_m, -0.001 + 0.002 * std::sin(2.0 * kPi * 2.0 * (t - 0.25)), 1e-17);
  }
}

TEST(CommandProfileTest, LinearChirpInstantaneousFrequencyRisesLinearly) {
  ScenarioSpec s = make(ScenarioType::kChirp);
  s.amplitude_m = 0.001;
  s.f0_hz = 1.0;
  s.f1_hz = 21.0;
  s.sweep_s = 10.0;
  const CommandProfile p(s);
  // Closed form of the value: A sin(2 pi (f0 t + (f1 - f0) t^2 / (2 T))).
  for (double t : {0.37, 2.5, 9.1}) {
    const double ph = 2.0 * kPi * (1.0 * t + 20.0 * t * t / 20.0);
    EXPECT_NEAR(p.at(t).pos_cmd_m, 0.001 * std::sin(ph), 1e-15);
  }
  // Half-period between consecutive zero crossings gives the local frequency 1 / (2 dt) at
  // their midpoint. For a linear sweep the mean frequency over the interval is exactly the
  // frequency at the midpoint, so only the crossing search (1e-12 s) limits the accuracy.
  const auto z = zero_crossings(p, 0.01, 9.99, 2e-3);
  ASSERT_GT(z.size(), 100u);
  for (std::size_t i = 0; i + 1 < z.size(); i += 17) {
    const double mid = 0.5 * (z[i] + z[i + 1]);
    const double f_measured = 0.5 / (z[i + 1] - z[i]);
    EXPECT_NEAR(f_measured, 1.0 + 20.0 * mid / 10.0, 1e-6) << "t = " << mid;
  }
}

TEST(CommandProfileTest, LogChirpInstantaneousFrequencyRisesGeometrically) {
  ScenarioSpec s = make(ScenarioType::kChirp);
  s.amplitude_m = 0.001;
  s.f0_hz = 0.5;
  s.f1_hz = 50.0;
  s.sweep_s = 8.0;
  s.sweep = SweepKind::kLog;
  const CommandProfile p(s);
  const auto z = zero_crossings(p, 0.01, 7.99, 1e-3);
  ASSERT_GT(z.size(), 50u);
  for (std::size_t i = 0; i + 1 < z.size(); i += 11) {
    const double mid = 0.5 * (z[i] + z[i + 1]);
    const double f_expected = 0.5 * std::pow(100.0, mid / 8.0);
    const double dt = z[i + 1] - z[i];
    const double f_measured = 0.5 / dt;
    // 0.5 / dt is the mean of f over the half period; for f = f0 e^(a t) the mean exceeds the
    // midpoint value by (a dt)^2 / 24 relative (Taylor, next term O((a dt)^4)), a = ln(k) / T.
    const double a = std::log(100.0) / 8.0;
    const double bias = (a * dt) * (a * dt) / 24.0;
    EXPECT_NEAR(f_measured / f_expected, 1.0 + bias, 0.01 * bias + 1e-9) << "t = " << mid;
  }
}

TEST(CommandProfileTest, ChirpHoldsTheEndFrequencyAfterTheSweep) {
  ScenarioSpec s = make(ScenarioType::kChirp);
  s.amplitude_m = 0.001;
  s.f0_hz = 1.0;
  s.f1_hz = 5.0;
  s.sweep_s = 2.0;
  const CommandProfile p(s);
  const auto z = zero_crossings(p, 3.0, 6.0, 1e-3);
  ASSERT_GT(z.size(), 10u);
  for (std::size_t i = 0; i + 1 < z.size(); ++i) EXPECT_NEAR(0.5 / (z[i + 1] - z[i]), 5.0, 1e-6);
}

TEST(CommandProfileTest, RampHasItsSlopeAndStopsAtItsEnd) {
  ScenarioSpec s = make(ScenarioType::kRamp);
  s.offset_m = 0.001;
  s.start_s = 0.5;
  s.rate_m_s = -0.004;
  s.end_m = -0.005;  // reached after 1.5 s of ramp
  const CommandProfile p(s);
  EXPECT_EQ(p.at(0.4).pos_cmd_m, 0.001);
  const double slope = (p.at(1.5).pos_cmd_m - p.at(0.75).pos_cmd_m) / 0.75;
  EXPECT_NEAR(slope, -0.004, 1e-15);  // difference of two values near 1e-3: ~1e-18 rounding
  EXPECT_NEAR(p.at(1.0).pos_cmd_m, 0.001 - 0.004 * 0.5, 1e-18);
  EXPECT_EQ(p.at(2.0).pos_cmd_m, -0.005);
  EXPECT_EQ(p.at(9.0).pos_cmd_m, -0.005);
}

TEST(CommandProfileTest, HoldLoadKeepsPositionAndRampsTheForce) {
  ScenarioSpec s = make(ScenarioType::kHoldLoad);
  s.offset_m = 0.003;
  s.load.force_n = 10000.0;
  s.load.start_s = 0.2;
  s.load.rise_s = 0.4;
  const CommandProfile p(s);
  EXPECT_EQ(p.at(0.1).ext_force_n, 0.0);
  EXPECT_NEAR(p.at(0.3).ext_force_n, 2500.0, 1e-9);
  EXPECT_NEAR(p.at(0.5).ext_force_n, 7500.0, 1e-9);
  EXPECT_NEAR(p.at(0.6).ext_force_n, 10000.0, 1e-9);  // 0.6 - 0.2 rounds just below 0.4
  EXPECT_EQ(p.at(0.61).ext_force_n, 10000.0);
  EXPECT_EQ(p.at(3.0).ext_force_n, 10000.0);
  for (double t : {0.0, 0.3, 3.0}) EXPECT_EQ(p.at(t).pos_cmd_m, 0.003);
  EXPECT_EQ(p.at(0.3).phase, core::Phase::kIdle);  // on ground by default
}

TEST(CommandProfileTest, BitSegmentsRunInOrderWithRampsFromThePreviousLevel) {
  ScenarioSpec s = make(ScenarioType::kBit);
  s.segments = {{SegmentKind::kHold, 0.5, 0.001, 0.0, 1.0, 0.0},
                {SegmentKind::kRamp, 1.0, 0.003, 0.0, 1.0, 0.0},
                {SegmentKind::kSine, 1.0, 0.003, 0.0005, 2.0, 500.0}};
  const CommandProfile p(s);
  EXPECT_EQ(p.bit_length_s(), 2.5);
  EXPECT_EQ(p.at(0.2).pos_cmd_m, 0.001);
  EXPECT_EQ(p.at(0.2).segment, 0);
  EXPECT_EQ(p.at(0.2).phase, core::Phase::kBit);
  // Ramp from 1 mm to 3 mm over [0.5, 1.5]: 2 mm/s.
  EXPECT_NEAR(p.at(1.0).pos_cmd_m, 0.002, 1e-18);
  EXPECT_EQ(p.at(1.0).segment, 1);
  EXPECT_NEAR(p.at(1.5 + 0.125).pos_cmd_m, 0.003 + 0.0005, 1e-18);  // quarter period of 2 Hz
  EXPECT_EQ(p.at(1.6).ext_force_n, 500.0);
  EXPECT_EQ(p.at(1.6).segment, 2);
  // After the profile: last level held, BIT phase over.
  EXPECT_EQ(p.at(3.0).pos_cmd_m, 0.003);
  EXPECT_EQ(p.at(3.0).phase, core::Phase::kIdle);
  EXPECT_EQ(p.at(3.0).segment, -1);
}

TEST(CommandProfileTest, CurrentSegmentDrivesTheValveOpenLoopAndKeepsThePreviousLevel) {
  ScenarioSpec s = make(ScenarioType::kBit);
  BitSegment current;
  current.kind = SegmentKind::kCurrent;
  current.duration_s = 0.1;
  current.current_a = 0.0005;
  s.segments = {{SegmentKind::kHold, 0.2, 0.002, 0.0, 1.0, 0.0}, current};
  const CommandProfile p(s);
  EXPECT_FALSE(p.at(0.1).open_loop);
  const CommandSample c = p.at(0.25);
  EXPECT_TRUE(c.open_loop);
  EXPECT_EQ(c.current_cmd_a, 0.0005);
  EXPECT_EQ(c.pos_cmd_m, 0.002);  // the loop resumes from the level held before
  EXPECT_EQ(p.at(0.5).pos_cmd_m, 0.002);
  EXPECT_FALSE(p.at(0.5).open_loop);
}

TEST(CommandProfileTest, IsAPureFunctionOfTime) {
  ScenarioSpec s = make(ScenarioType::kChirp);
  s.amplitude_m = 0.001;
  const CommandProfile p(s);
  const double late = p.at(7.3).pos_cmd_m;
  (void)p.at(0.1);
  (void)p.at(9.9);
  EXPECT_EQ(p.at(7.3).pos_cmd_m, late);
  EXPECT_EQ(CommandProfile(s).at(7.3).pos_cmd_m, late);
}

// ---- config/scenarios.yaml ----

ConfigError scenario_error(const std::string& text) {
  try {
    (void)load_scenarios_text(text, "s.yaml");
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return ConfigError("", 0, 0, "", "");
}

TEST(ScenarioConfigTest, BuiltinScenariosLoadWithEveryType) {
  const ScenarioSet set = load_builtin_scenarios();
  EXPECT_EQ(set.file, "<builtin>/scenarios.yaml");
  bool seen[6] = {};
  for (const ScenarioSpec& s : set.scenarios) seen[static_cast<int>(s.type)] = true;
  for (bool b : seen) EXPECT_TRUE(b);
  const ScenarioSpec& bit = set.find("bit_preflight");
  EXPECT_EQ(bit.segments.size(), 8u);
  EXPECT_EQ(bit.segments[4].kind, SegmentKind::kRamp);
  EXPECT_EQ(set.find("hold_10kN_cold").environment.oil_temp_k, 253.15);
  EXPECT_EQ(set.find("step_1mm").environment.oil_temp_k, 313.15);  // default: 40 C
}

TEST(ScenarioConfigTest, UnknownScenarioNameSuggestsTheNearestAndNamesTheBuiltinFile) {
  try {
    (void)load_builtin_scenarios().find("step_1m");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "<builtin>/scenarios.yaml");
    EXPECT_NE(std::string(e.what()).find("did you mean 'step_1mm'"), std::string::npos);
  }
}

TEST(ScenarioConfigTest, LoadsAStepWithOptionalKeysDefaulted) {
  const ScenarioSet set = load_scenarios_text(
      "scenarios:\n"
      "  - {name: a, type: step, duration_s: 2, amplitude_m: 0.001}\n",
      "s.yaml");
  ASSERT_EQ(set.scenarios.size(), 1u);
  EXPECT_EQ(set.scenarios[0].amplitude_m, 0.001);
  EXPECT_EQ(set.scenarios[0].start_s, 0.0);
  EXPECT_TRUE(set.scenarios[0].environment.on_ground);
}

TEST(ScenarioConfigTest, KeyOfAnotherTypeIsRejectedNamingWhoUsesIt) {
  const ConfigError e = scenario_error(
      "scenarios:\n"
      "  - name: a\n"
      "    type: sine\n"
      "    duration_s: 2\n"
      "    amplitude_m: 0.001\n"
      "    frequency_hz: 1\n"
      "    rate_m_s: 0.1\n");
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key_path(), "scenarios[0].rate_m_s");
  EXPECT_NE(std::string(e.what()).find("does not apply to scenario type 'sine' (used by: ramp)"),
            std::string::npos)
      << e.what();
}

TEST(ScenarioConfigTest, OutOfRangeEnvironmentValueNamesItsPathAndLine) {
  const ConfigError e = scenario_error(
      "scenarios:\n"
      "  - name: a\n"
      "    type: hold_load\n"
      "    duration_s: 2\n"
      "    load: {force_n: 100}\n"
      "    environment:\n"
      "      oil_temp_k: 40\n");
  EXPECT_STREQ(e.what(), "s.yaml:7:19: scenarios[0].environment.oil_temp_k: value 40 below "
                         "minimum 200 (K)");
}

TEST(ScenarioConfigTest, HoldLoadRequiresItsForce) {
  const ConfigError e = scenario_error(
      "scenarios:\n"
      "  - {name: a, type: hold_load, duration_s: 2}\n");
  EXPECT_EQ(e.key_path(), "scenarios[0].load.force_n");
  EXPECT_EQ(e.line(), 2);
}

TEST(ScenarioConfigTest, MissingTypeAndUnknownTypeAreErrors) {
  const ConfigError missing = scenario_error("scenarios:\n  - {name: a, duration_s: 2}\n");
  EXPECT_EQ(missing.key_path(), "scenarios[0].type");
  EXPECT_NE(std::string(missing.what()).find("one of: step, sine, chirp, ramp, hold_load, bit"),
            std::string::npos)
      << missing.what();
  const ConfigError e = scenario_error("scenarios:\n  - {name: a, type: stpe, duration_s: 2}\n");
  EXPECT_NE(std::string(e.what()).find("did you mean 'step'"), std::string::npos) << e.what();
}

TEST(ScenarioConfigTest, OverrideSetsAKeyOfTheScenariosTypeOnly) {
  ScenarioSpec s = load_builtin_scenarios().find("step_1mm");
  apply_scenario_override(s, "amplitude_m=0.002");
  apply_scenario_override(s, "environment.oil_temp_k=253.15");
  EXPECT_EQ(s.amplitude_m, 0.002);
  EXPECT_EQ(s.environment.oil_temp_k, 253.15);
  try {
    apply_scenario_override(s, "frequency_hz=3");  // a sine key: not in a step's table
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "--set");
    EXPECT_EQ(e.key_path(), "frequency_hz");
  }
  try {
    apply_scenario_override(s, "environment.oil_temp_k=40");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "--set: environment.oil_temp_k: value 40 below minimum 200 (K)");
  }
  EXPECT_THROW(apply_scenario_override(s, "type=sine"), ConfigError);
  EXPECT_THROW(apply_scenario_override(s, " type =sine"), ConfigError);
  EXPECT_EQ(s.type, ScenarioType::kStep);
  EXPECT_EQ(s.environment.oil_temp_k, 253.15);  // unchanged by the failed overrides
}

TEST(ScenarioConfigTest, OverrideCannotBreakARampsSlopeRule) {
  ScenarioSpec s = load_builtin_scenarios().find("ramp_slow");
  EXPECT_THROW(apply_scenario_override(s, "end_m=-0.01"), ConfigError);
  EXPECT_EQ(s.end_m, 0.020);
}

TEST(ScenarioConfigTest, RampWhoseSlopeLeadsAwayFromItsEndIsRejected) {
  const ConfigError e = scenario_error(
      "scenarios:\n"
      "  - name: r\n"
      "    type: ramp\n"
      "    duration_s: 2\n"
      "    rate_m_s: -0.01\n"
      "    end_m: 0.01\n");
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key_path(), "scenarios[0].rate_m_s");
}

TEST(ScenarioConfigTest, BadSegmentIsReportedWithItsIndexAndLine) {
  const ConfigError e = scenario_error(
      "scenarios:\n"
      "  - name: b\n"
      "    type: bit\n"
      "    duration_s: 2\n"
      "    segments:\n"
      "      - {kind: hold, duration_s: 0.5, level_m: 0}\n"
      "      - {kind: sine, duration_s: 0.5, level_m: 0, amplitude_m: 0.001}\n");
  EXPECT_EQ(e.key_path(), "scenarios[0].segments[1].frequency_hz");
  EXPECT_EQ(e.line(), 7);
  const ConfigError e2 = scenario_error(
      "scenarios:\n"
      "  - {name: b, type: bit, duration_s: 2, segments: []}\n");
  EXPECT_EQ(e2.key_path(), "scenarios[0].segments");
}

TEST(ScenarioConfigTest, CurrentSegmentTakesACurrentInsteadOfALevel) {
  const ScenarioSet set = load_scenarios_text(
      "scenarios:\n"
      "  - name: b\n"
      "    type: bit\n"
      "    duration_s: 1\n"
      "    segments:\n"
      "      - {kind: current, duration_s: 0.1, current_a: -0.001}\n",
      "s.yaml");
  EXPECT_EQ(set.scenarios[0].segments[0].current_a, -0.001);
  const ConfigError e = scenario_error(
      "scenarios:\n"
      "  - name: b\n"
      "    type: bit\n"
      "    duration_s: 1\n"
      "    segments:\n"
      "      - {kind: current, duration_s: 0.1, current_a: 0.001, level_m: 0}\n");
  EXPECT_EQ(e.key_path(), "scenarios[0].segments[0].level_m");
  EXPECT_EQ(e.line(), 6);
}

TEST(ScenarioConfigTest, DuplicateNamesAndUnknownTopLevelKeysAreRejected) {
  const ConfigError dup = scenario_error(
      "scenarios:\n"
      "  - {name: a, type: step, duration_s: 2, amplitude_m: 0.001}\n"
      "  - {name: a, type: step, duration_s: 2, amplitude_m: 0.002}\n");
  EXPECT_EQ(dup.line(), 3);
  EXPECT_NE(std::string(dup.what()).find("duplicate scenario name"), std::string::npos);
  const ConfigError top = scenario_error("scenario:\n  - {name: a}\n");
  EXPECT_EQ(top.key_path(), "scenario");
  EXPECT_NE(std::string(top.what()).find("unknown key"), std::string::npos);
}

}  // namespace
}  // namespace ehsa::sim
