#include <gtest/gtest.h>

#include <cmath>

#include "ehsa/plant/components/sensors.hpp"

using namespace ehsa::plant;

// The discretisation is exact for an input held over the sample, so a unit step must follow
// the continuous underdamped response 1 - e^(-z w t) (cos(w_d t) + z / sqrt(1 - z^2) sin(w_d t))
// at every sample instant; 1e-9 covers the 12-term Taylor series after scaling and squaring.
TEST(SecondOrderLowPassTest, StepResponseMatchesTheContinuousFilterAtSampleInstants) {
  const double f = 300.0, z = 0.7, dt = 1.0e-3;
  SecondOrderLowPass lp;
  lp.configure(f, z, dt);
  lp.reset(0.0);
  const double w = 2.0 * 3.14159265358979323846 * f, wd = w * std::sqrt(1.0 - z * z);
  for (int k = 1; k <= 20; ++k) {
    const double y = lp.update(1.0);
    const double t = k * dt;
    const double exact = 1.0 - std::exp(-z * w * t) * (std::cos(wd * t) + z / std::sqrt(1.0 - z * z) * std::sin(wd * t));
    EXPECT_NEAR(y, exact, 1e-9) << k;
  }
}

// A 500 Hz filter sampled at 1 kHz sits at Nyquist, where a bilinear design breaks down; the
// exact discretisation stays stable and settles to unit DC gain (1e-9: the series truncation).
TEST(SecondOrderLowPassTest, StaysStableAndUnitGainAtNyquistBandwidth) {
  SecondOrderLowPass lp;
  lp.configure(500.0, 0.7, 1.0e-3);
  lp.reset(0.0);
  double y = 0.0;
  for (int k = 0; k < 200; ++k) y = lp.update(2.5);
  EXPECT_NEAR(y, 2.5, 2.5e-9);
}

// Noise-free readings are the nearest ADC level: error within half an LSB.
TEST(AdcTest, QuantisesToTheNearestLevel) {
  const ChannelParams c{0.0, -0.03, 0.03, 14};
  ehsa::core::Rng rng(1);
  const double lsb = 0.06 / 16384.0;
  for (double x = -0.029; x < 0.029; x += 0.0013) {
    const auto r = read_channel(c, x, rng);
    EXPECT_TRUE(r.in_range);
    EXPECT_LE(std::fabs(r.value - x), 0.5 * lsb + 1e-15);
    const double code = (r.value - c.range_min) / lsb;
    EXPECT_NEAR(code, std::round(code), 1e-6);
  }
}

// Outside the range the reading saturates and says so; the channel parameters are untouched.
TEST(AdcTest, FlagsOutOfRangeReadingsAndSaturates) {
  const ChannelParams c{0.0, 0.0, 35.0e6, 12};
  ehsa::core::Rng rng(1);
  const auto hi = read_channel(c, 40.0e6, rng);
  EXPECT_FALSE(hi.in_range);
  EXPECT_NEAR(hi.value, 35.0e6 - 35.0e6 / 4096.0, 1e-6);
  const auto lo = read_channel(c, -1.0e6, rng);
  EXPECT_FALSE(lo.in_range);
  EXPECT_EQ(lo.value, 0.0);
  EXPECT_EQ(c.range_max, 35.0e6);
}

// Noise sd 100 LSB on a constant: the readings' sd is sqrt(sd^2 + LSB^2 / 12) ~ sd; with
// N = 1e5 its relative sampling error is 1 / sqrt(2 N) = 0.22 %, tolerance 1 %.
TEST(AdcTest, NoiseStandardDeviationMatchesTheParameter) {
  const ChannelParams c{2.0e4, -25.0e6, 25.0e6, 14};
  ehsa::core::Rng rng(99);
  const int n = 100000;
  double s = 0.0, s2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = read_channel(c, 1.0e6, rng).value;
    s += v;
    s2 += v * v;
  }
  const double mean = s / n;
  EXPECT_NEAR(std::sqrt(s2 / n - mean * mean) / c.noise_sd, 1.0, 0.01);
  EXPECT_NEAR(mean, 1.0e6, 4.0 * c.noise_sd / std::sqrt(n) + 0.5 * 50.0e6 / 16384.0);
}
