// The leakage BIT on the reference plant: the engine's feature (spool per unit pressure at the
// blocked load) must rise with the internal leakage coefficient, about linearly, since
// 1/K_p = (K_c + k1) / K_q (Merritt, blocked-load valve); a cold-locked BIT gives no feature.
#include <gtest/gtest.h>

#include <cmath>

#include "ehsa/campaign/engine_setup.hpp"
#include "ehsa/campaign/failure.hpp"
#include "ehsa/plant/ehsa/params.hpp"
#include "ehsa/sim/bit.hpp"
#include "ehsa/sim/bit_config.hpp"
#include "ehsa/sim/engine_config.hpp"

using ehsa::sim::BitConfig;

namespace {
// The built-in config/bit.yaml and engine.yaml.
const BitConfig kBit = ehsa::sim::load_builtin_bit_config();
const ehsa::sim::EngineFrontSettings kEngine = ehsa::sim::load_builtin_engine_settings().front;
}  // namespace

TEST(LeakageBitTest, FeatureRisesLinearlyWithTheLeakCoefficient) {
  const ehsa::plant::EhsaParams base;  // the reference EHSA
  const BitConfig& bit = kBit;
  const double k1[] = {4e-15, 8e-14, 1.6e-13, 2.4e-13};
  double f[4];
  for (int i = 0; i < 4; ++i) {
    f[i] = ehsa::campaign::bit_feature(base, k1[i], 313.15, 20.7e6, bit, kEngine, 11);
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

TEST(LeakageBitTest, ColdLockoutGivesNoFeature) {
  // The stimulus itself is tested in tests/sim/test_bit.cpp; here: no BIT, no feature.
  const ehsa::plant::EhsaParams base;
  const double cold_k = kBit.min_oil_temp_k - 5.0;
  const double warm_k = kBit.min_oil_temp_k + 5.0;
  EXPECT_TRUE(
      std::isnan(ehsa::campaign::bit_feature(base, 4e-15, cold_k, 20.7e6, kBit, kEngine, 3)));
  EXPECT_TRUE(
      std::isfinite(ehsa::campaign::bit_feature(base, 4e-15, warm_k, 20.7e6, kBit, kEngine, 3)));
}

// The healthy feature against the supply pressure. Near null the valve's pressure sensitivity is
// proportional to the supply (Merritt sec. 5.2: K_p0 = 2 p_s / U for an underlap U, the same
// scaling for a critical centre), so spool per pressure goes as 1 / p_s: the log-log slope over
// +/- 10 % of the reference supply is -1. Tolerance 10 % of the slope: the sensor noise on one
// BIT (same seed at each pressure, so most of it cancels) and the part of the valve's null
// coefficient that is not from the land geometry. The leak term has its own dependence
// (identified by the threshold sweep, not a closed form): at the failure leakage the feature
// falls with the supply too, but less than the healthy level does relative to it, so the
// relative change of the fault indicator is smaller than that of the healthy feature.
TEST(LeakageBitTest, HealthyFeatureGoesAsOneOverTheSupplyPressure) {
  const ehsa::plant::EhsaParams base;
  const double p[] = {0.9 * 20.7e6, 20.7e6, 1.1 * 20.7e6};
  double healthy[3], failed[3];
  for (int i = 0; i < 3; ++i) {
    healthy[i] = ehsa::campaign::bit_feature(base, base.leakage.k1_m3_s_pa, 313.15, p[i], kBit,
                                             kEngine, 21);
    failed[i] = ehsa::campaign::bit_feature(base, 2.4e-13, 313.15, p[i], kBit, kEngine, 21);
    ASSERT_TRUE(std::isfinite(healthy[i]) && std::isfinite(failed[i])) << p[i];
  }
  const double slope = std::log(healthy[2] / healthy[0]) / std::log(p[2] / p[0]);
  EXPECT_NEAR(slope, -1.0, 0.1) << "healthy feature ~ p_s^" << slope;
  // The mid point lies on the power law (the dependence is smooth, not a kink at the reference).
  EXPECT_NEAR(std::log(healthy[1] / healthy[0]) / std::log(p[1] / p[0]), slope, 0.1);
  const double ind_lo = failed[0] / healthy[0] - 1.0, ind_hi = failed[2] / healthy[2] - 1.0;
  EXPECT_GT(failed[0], failed[2]);
  EXPECT_LT(std::fabs(std::log(ind_hi / ind_lo)), std::fabs(std::log(healthy[2] / healthy[0])));
}
