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
