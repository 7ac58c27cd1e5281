#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/features/pressure_gain.hpp"

using ehsa::core::Rng;
using ehsa::core::Status;
using ehsa::features::PressureGainConfig;
using ehsa::features::PressureGainFeature;

class PressureGainTest : public ::testing::Test {
 protected:
  void SetUp() override {
    PressureGainConfig c;
    c.regression = ehsa::features::GainRegression::kPressureOnSpool;
    ASSERT_EQ(f_.configure(c), Status::kOk);
  }
  // A slow triangle sweep of the spool through +/- amp around a null bias, dP linear in it.
  void sweep(double gain, double bias_m, double amp_m, double noise_pa, int n, Rng& rng) {
    f_.begin(bias_m);
    for (int i = 0; i < n; ++i) {
      const double phase = static_cast<double>(i) / n;
      const double tri = phase < 0.5 ? 4 * phase - 1 : 3 - 4 * phase;  // -1..1..-1
      const double xs = bias_m + amp_m * tri;
      const double dp = gain * (xs - bias_m) + noise_pa * rng.normal();
      ASSERT_EQ(f_.add(xs, dp, 0.0), Status::kOk);
    }
  }
  PressureGainFeature f_;
};

TEST_F(PressureGainTest, RecoversTheSlopeExactlyWithoutNoise) {
  Rng rng(1);
  sweep(2.0e11, 0.0, 40e-6, 0.0, 1000, rng);
  double g = 0;
  ASSERT_EQ(f_.finish(g), Status::kOk);
  EXPECT_NEAR(g, 2.0e11, 2.0e11 * 1e-9);  // pure rounding: LS of exact linear data
}

TEST_F(PressureGainTest, NullBiasDoesNotChangeTheGain) {
  Rng rng(2);
  sweep(1.5e11, 30e-6, 40e-6, 0.0, 1000, rng);
  double g = 0;
  ASSERT_EQ(f_.finish(g), Status::kOk);
  EXPECT_NEAR(g, 1.5e11, 1.5e11 * 1e-9);
}

TEST_F(PressureGainTest, NoisyFitIsWithinItsStandardError) {
  // LS slope sd = sigma / sqrt(n var(x)); triangle of amplitude A has var(x) = A^2 / 3.
  Rng rng(3);
  const double sigma = 2e4, amp = 40e-6;
  const int n = 4000;
  sweep(2.0e11, 0.0, amp, sigma, n, rng);
  double g = 0;
  ASSERT_EQ(f_.finish(g), Status::kOk);
  const double se = sigma / std::sqrt(n * amp * amp / 3.0);
  EXPECT_NEAR(g, 2.0e11, 5 * se);
}

TEST_F(PressureGainTest, SkipsSamplesOutsideTheWindowAndWhileTheRodMoves) {
  f_.begin(0.0);
  EXPECT_EQ(f_.add(1e-3, 1e6, 0.0), Status::kOk);   // far outside the spool band
  EXPECT_EQ(f_.add(0.0, 1e6, 0.1), Status::kOk);    // rod moving at 0.1 m/s
  EXPECT_EQ(f_.accepted(), 0u);
  EXPECT_EQ(f_.skipped(), 2u);
}

TEST_F(PressureGainTest, RefusesNonFiniteSamplesWithoutCountingThem) {
  f_.begin(0.0);
  EXPECT_EQ(f_.add(NAN, 0.0, 0.0), Status::kNotFinite);
  EXPECT_EQ(f_.add(0.0, INFINITY, 0.0), Status::kNotFinite);
  EXPECT_EQ(f_.accepted(), 0u);
  EXPECT_EQ(f_.skipped(), 0u);
}

TEST_F(PressureGainTest, TooFewSamplesOrNoSpreadGivesNotReadyAndLeavesOutputAlone) {
  f_.begin(0.0);
  for (int i = 0; i < 50; ++i) ASSERT_EQ(f_.add(1e-6 * i, 1.0 * i, 0.0), Status::kOk);
  double g = -1;
  EXPECT_EQ(f_.finish(g), Status::kNotReady);  // 50 < min_samples
  f_.begin(0.0);
  for (int i = 0; i < 500; ++i) ASSERT_EQ(f_.add(1e-7, 1.0 * i, 0.0), Status::kOk);
  EXPECT_EQ(f_.finish(g), Status::kNotReady);  // spool constant: slope undefined
  EXPECT_EQ(g, -1);
}

TEST_F(PressureGainTest, SpoolOnPressureReturnsTheReciprocalGainUnbiasedBySpoolNoise) {
  // x_s = dP / K_p + bias + noise with dP exact: regressing x_s on dP is unbiased, while dP on
  // a noisy x_s is attenuated by var(x) / (var(x) + var(noise)) (errors in the regressor).
  const double kp = 7e12, bias = 1e-6, noise = 5e-7;
  PressureGainConfig c;  // default regression: spool on pressure
  ASSERT_EQ(f_.configure(c), Status::kOk);
  PressureGainFeature other;
  PressureGainConfig co;
  co.regression = ehsa::features::GainRegression::kPressureOnSpool;
  co.min_spool_spread_m = 1e-8;
  ASSERT_EQ(other.configure(co), Status::kOk);
  Rng rng(9);
  f_.begin(0.0);
  other.begin(0.0);
  const int n = 6000;
  for (int i = 0; i < n; ++i) {
    const double dp = 4e6 + 8e6 * static_cast<double>(i % 3) / 2.0;  // 4, 8, 12 MPa levels
    const double xs = dp / kp + bias + noise * rng.normal();
    ASSERT_EQ(f_.add(xs, dp, 0.0), Status::kOk);
    ASSERT_EQ(other.add(xs, dp, 0.0), Status::kOk);
  }
  double s = 0, g = 0;
  ASSERT_EQ(f_.finish(s), Status::kOk);
  ASSERT_EQ(other.finish(g), Status::kOk);
  // Slope sd = noise / sqrt(n var(dP)); var(dP) of three equal levels 4, 8, 12 MPa = 32/3e12.
  const double se = noise / std::sqrt(n * 32.0 / 3.0 * 1e12);
  EXPECT_NEAR(s, 1.0 / kp, 5 * se);
  // The other way round is biased low by far more than its own sampling error.
  const double var_x = 32.0 / 3.0 * 1e12 / (kp * kp);
  EXPECT_NEAR(g, kp * var_x / (var_x + noise * noise), 0.05 * kp);
  EXPECT_LT(g, 0.5 * kp);
}

TEST_F(PressureGainTest, RejectsInvalidConfigurationAndKeepsThePreviousOne) {
  PressureGainConfig bad;
  bad.spool_band_m = -1;
  EXPECT_EQ(f_.configure(bad), Status::kInvalidArgument);
  bad = PressureGainConfig{};
  bad.min_samples = 2;
  EXPECT_EQ(f_.configure(bad), Status::kInvalidArgument);
  EXPECT_TRUE(f_.configured());
}

TEST_F(PressureGainTest, AccumulatingDoesNotAllocate) {
  Rng rng(4);
  ehsa::test::AllocScope scope;
  sweep(2.0e11, 0.0, 40e-6, 1e4, 20000, rng);
  double g = 0;
  const Status s = f_.finish(g);
  const auto stats = scope.stop();
  EXPECT_EQ(s, Status::kOk);
  EXPECT_EQ(stats.allocations, 0u);
}

TEST_F(PressureGainTest, SkipsSamplesOutsideThePressureWindowAndWhileDpMoves) {
  PressureGainConfig c;
  c.dp_min_pa = 2e6;
  c.dp_max_pa = 14e6;
  c.max_dp_rate_pa_s = 1e6;
  ASSERT_EQ(f_.configure(c), Status::kOk);
  f_.begin(0.0);
  EXPECT_EQ(f_.add(1e-6, 1e6, 0.0, 0.0), Status::kOk);    // below the window
  EXPECT_EQ(f_.add(1e-6, 15e6, 0.0, 0.0), Status::kOk);   // above
  EXPECT_EQ(f_.add(1e-6, 8e6, 0.0, 5e6), Status::kOk);    // dP still moving (transient)
  EXPECT_EQ(f_.add(1e-6, 8e6, 0.0, -5e6), Status::kOk);
  EXPECT_EQ(f_.accepted(), 0u);
  EXPECT_EQ(f_.skipped(), 4u);
  EXPECT_EQ(f_.add(1e-6, 8e6, 0.0, 1e5), Status::kOk);    // settled, inside: accepted
  EXPECT_EQ(f_.accepted(), 1u);
  EXPECT_EQ(f_.add(1e-6, 8e6, 0.0, NAN), Status::kNotFinite);
}

TEST_F(PressureGainTest, RejectsAnEmptyPressureWindow) {
  PressureGainConfig c;
  c.dp_min_pa = 5e6;
  c.dp_max_pa = 5e6;
  EXPECT_EQ(f_.configure(c), Status::kInvalidArgument);
  c.dp_max_pa = 6e6;
  c.max_dp_rate_pa_s = 0.0;
  EXPECT_EQ(f_.configure(c), Status::kInvalidArgument);
}
