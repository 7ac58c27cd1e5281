// The leakage BIT on the reference plant: the engine's feature (spool per unit pressure at the
// blocked load) must rise with the internal leakage coefficient, about linearly, since
// 1/K_p = (K_c + k1) / K_q (Merritt, blocked-load valve); the cold lockout must hold.
#include <gtest/gtest.h>

#include <cmath>

#include "ehsa/campaign/bit.hpp"
#include "ehsa/campaign/engine_setup.hpp"
#include "ehsa/campaign/failure.hpp"
#include "ehsa/plant/ehsa/params.hpp"

using ehsa::campaign::BitConfig;

TEST(LeakageBitTest, FeatureRisesLinearlyWithTheLeakCoefficient) {
  const ehsa::plant::EhsaParams base;  // the reference EHSA
  const BitConfig bit;
  const double k1[] = {4e-15, 8e-14, 1.6e-13, 2.4e-13};
  double f[4];
  for (int i = 0; i < 4; ++i) {
    f[i] = ehsa::campaign::bit_feature(base, k1[i], 313.15, 20.7e6, bit, 11);
    ASSERT_TRUE(std::isfinite(f[i])) << "no feature at k1 = " << k1[i];
  }
  for (int i = 1; i < 4; ++i) EXPECT_GT(f[i], f[i - 1]) << "not monotonic at " << k1[i];
  // Linear in k1: equal k1 steps give equal feature steps. The tolerance covers the spool LVDT
  // noise (0.5 um sd averaged over about 2000 settled samples per BIT) and the valve's
  // nonlinearity over the 4-12 MPa levels: 30 % of a step.
  const double s1 = f[2] - f[1], s2 = f[3] - f[2];
  EXPECT_NEAR(s2, s1, 0.3 * s1);
  // The leak term alone: slope (f(k1) - f(k1_healthy)) / (k1 - k1_healthy) is 1/K_q at the
  // blocked load, between 0.1 and 10 m/(m^3/s) for any valve sized like PHYSICS.md's (K_q of a
  // 15 l/min valve at 125 um travel is about 2 m^2/s).
  const double inv_kq = (f[3] - f[0]) / (k1[3] - k1[0]);
  EXPECT_GT(inv_kq, 0.1);
  EXPECT_LT(inv_kq, 10.0);
}

TEST(LeakageBitTest, ColdLockoutSkipsTheBitAndGivesNoFeature) {
  const ehsa::plant::EhsaParams base;
  const BitConfig bit;
  ehsa::plant::EhsaPlant plant(base, 3);
  ehsa::sim::Environment env;
  env.oil_temp_k = bit.min_oil_temp_k - 5.0;
  int frames = 0;
  const auto r = ehsa::campaign::run_bit(plant, env, bit, 1, 1.0,
                                         [&](const auto&, const auto&) { ++frames; });
  EXPECT_FALSE(r.ran);
  EXPECT_FALSE(r.skipped.empty());
  EXPECT_EQ(frames, 0);
  EXPECT_TRUE(std::isnan(ehsa::campaign::bit_feature(base, 4e-15, env.oil_temp_k, 20.7e6, bit, 3)));
}

TEST(LeakageBitTest, HoldsReachTheirPressureLevels) {
  const ehsa::plant::EhsaParams base;
  const BitConfig bit;
  ehsa::plant::EhsaPlant plant(base, 5);
  const auto r = ehsa::campaign::run_bit(plant, ehsa::sim::Environment{}, bit, 1, 1.0, {});
  ASSERT_TRUE(r.ran);
  ASSERT_EQ(r.holds.size(), bit.dp_levels_pa.size());
  for (const auto& h : r.holds) {
    // The PI loop settles within 0.4 s; over the settled 40 % the mean is within 2 % of the
    // target (dP sensor noise averages out; the residual is the loop's slow tail).
    EXPECT_NEAR(h.dp_pa, h.target_dp_pa, 0.02 * h.target_dp_pa);
    // On the stop: the rod is past the hold command, at +25 mm (the stop, with its compliance).
    EXPECT_NEAR(h.pos_m, 0.025, 2e-4);
  }
}

TEST(LeakageBitTest, BadConfigurationNamesTheField) {
  const ehsa::plant::EhsaParams base;
  ehsa::plant::EhsaPlant plant(base, 5);
  BitConfig bit;
  bit.level_s = -1.0;
  try {
    (void)ehsa::campaign::run_bit(plant, ehsa::sim::Environment{}, bit, 1, 1.0, {});
    FAIL() << "accepted a negative level time";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("level_s"), std::string::npos) << e.what();
  }
}
