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

// In flight (kSpoolOnPressureAndSpeed): the valve feeds the leak paths and the moving piston,
// x_s = x0 + a dP + b v, and the rod speed follows the load, so v correlates with dP. A 0.7 Hz
// load sweep drives dP; v is 0.6 of it (normalised) plus a 1.9 Hz manoeuvre. a = 1.2e-12 m/Pa
// ((K_c + k)/K_q of the tail-rotor valve in flight), b = 8.3e-4 s (A/K_q, 10 cm^2 over K_q ~ 1.2
// m^2/s), as the plant's tail-rotor actuator gives them. Without noise the fit returns a and b to
// round-off (1e-9 relative: centred sums over 6000 samples); the one-regressor slope on the same
// samples is off by b cov(v, dP)/var(dP) = 1.2e-12 m/Pa, more than the whole leak signal at
// failure (which moves a by ~60 %).
namespace {
struct FlightSample {
  double xs, dp, v;
};
FlightSample flight_sample(int i, double a, double b, double noise_m, Rng* rng) {
  const double t = 1e-3 * i;
  const double load = std::sin(2.0 * M_PI * 0.7 * t);
  const double dp = 4e6 + 2e6 * load;                                       // Pa
  const double v = 5e-3 * (0.6 * load + 0.8 * std::sin(2.0 * M_PI * 1.9 * t));  // m/s
  const double xs = 3e-6 + a * dp + b * v + (rng ? noise_m * rng->normal() : 0.0);
  return {xs, dp, v};
}
PressureGainConfig flight_config() {
  PressureGainConfig c;
  c.regression = ehsa::features::GainRegression::kSpoolOnPressureAndSpeed;
  c.spool_band_m = 1e-3;
  c.max_rod_speed_m_s = 0.1;
  return c;
}
}  // namespace

TEST_F(PressureGainTest, InFlightFitSeparatesTheLeakTermFromTheRodSpeed) {
  const double a = 1.2e-12, b = 8.3e-4;
  PressureGainFeature one, two;
  PressureGainConfig c1 = flight_config();
  c1.regression = ehsa::features::GainRegression::kSpoolOnPressure;
  ASSERT_EQ(one.configure(c1), Status::kOk);
  ASSERT_EQ(two.configure(flight_config()), Status::kOk);
  one.begin(0.0);
  two.begin(0.0);
  for (int i = 0; i < 6000; ++i) {
    const FlightSample s = flight_sample(i, a, b, 0.0, nullptr);
    ASSERT_EQ(one.add(s.xs, s.dp, s.v), Status::kOk);
    ASSERT_EQ(two.add(s.xs, s.dp, s.v), Status::kOk);
  }
  double a_two = 0.0, b_two = 0.0, a_one = 0.0, b_one = -1.0;
  ASSERT_EQ(two.finish(a_two, b_two), Status::kOk);
  EXPECT_NEAR(a_two, a, 1e-9 * a);
  EXPECT_NEAR(b_two, b, 1e-9 * b);
  ASSERT_EQ(one.finish(a_one, b_one), Status::kOk);
  EXPECT_EQ(b_one, 0.0);  // no speed term in the one-regressor fit
  EXPECT_GT(std::fabs(a_one - a), 0.6 * a);
}

// Spool noise 0.5 um (the LVDT's order after the 5 Hz low-pass): the estimate is within 4 of its
// standard errors, sigma / (sqrt(n) sd(dP) sqrt(1 - r^2)), computed from the same samples.
TEST_F(PressureGainTest, InFlightFitIsWithinItsStandardError) {
  const double a = 1.2e-12, b = 8.3e-4, sigma = 0.5e-6;
  Rng rng(17);
  PressureGainFeature f;
  ASSERT_EQ(f.configure(flight_config()), Status::kOk);
  f.begin(0.0);
  const int n = 6000;
  double sp = 0, sv = 0, spp = 0, svv = 0, spv = 0;
  for (int i = 0; i < n; ++i) {
    const FlightSample s = flight_sample(i, a, b, sigma, &rng);
    ASSERT_EQ(f.add(s.xs, s.dp, s.v), Status::kOk);
    sp += s.dp;
    sv += s.v;
    spp += s.dp * s.dp;
    svv += s.v * s.v;
    spv += s.dp * s.v;
  }
  const double vp = spp / n - (sp / n) * (sp / n), vv = svv / n - (sv / n) * (sv / n),
               cv = spv / n - (sp / n) * (sv / n);
  const double r2 = cv * cv / (vp * vv);
  const double se = sigma / (std::sqrt(static_cast<double>(n)) * std::sqrt(vp) * std::sqrt(1.0 - r2));
  double a_hat = 0.0, b_hat = 0.0;
  ASSERT_EQ(f.finish(a_hat, b_hat), Status::kOk);
  EXPECT_LT(std::fabs(a_hat - a), 4.0 * se) << "se " << se;
  EXPECT_LT(se, 0.05 * a);  // the bound is a real test: 4 se is under 20 % of a
}

// Collinear regressors (v proportional to dP), or a rod that does not move: kNotReady, the
// output untouched; a non-positive speed spread is refused at configure.
TEST_F(PressureGainTest, InFlightFitRefusesCollinearOrMotionlessRuns) {
  PressureGainFeature f;
  ASSERT_EQ(f.configure(flight_config()), Status::kOk);
  f.begin(0.0);
  for (int i = 0; i < 1000; ++i) {
    const double dp = 4e6 + 2e6 * std::sin(2.0 * M_PI * 0.7 * 1e-3 * i);
    const double v = 1e-9 * dp;
    ASSERT_EQ(f.add(1.2e-12 * dp + 8.3e-4 * v, dp, v), Status::kOk);
  }
  double out = 42.0, b = 42.0;
  EXPECT_EQ(f.finish(out, b), Status::kNotReady);
  f.begin(0.0);
  for (int i = 0; i < 1000; ++i) {
    const double dp = 4e6 + 2e6 * std::sin(2.0 * M_PI * 0.7 * 1e-3 * i);
    ASSERT_EQ(f.add(1.2e-12 * dp, dp, 0.0), Status::kOk);
  }
  EXPECT_EQ(f.finish(out, b), Status::kNotReady);
  EXPECT_EQ(out, 42.0);
  EXPECT_EQ(b, 42.0);
  PressureGainConfig c = flight_config();
  c.min_speed_spread_m_s = 0.0;
  EXPECT_EQ(f.configure(c), Status::kInvalidArgument);
}
