#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

#include "alloc_counter.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/signal/low_pass.hpp"

using ehsa::core::Status;
using ehsa::signal::BiquadCoefficients;
using ehsa::signal::FirstOrderCoefficients;
using ehsa::signal::LowPass1;
using ehsa::signal::LowPass2;

namespace {

constexpr double kPi = 3.14159265358979323846;

// |H(e^{jw})| of the recursion LowPass2 runs, y = y1 + a2 (y1 - y2) + b0 (x + 2 x1 + x2 - 4 y1),
// i.e. H = b0 (1 + z^-1)^2 / ((1 - z^-1)(1 - a2 z^-1) + 4 b0 z^-1). Written this way the
// denominator has no cancellation of O(1) terms, so it is accurate to a few ulps even where
// |den| ~ 1e-8, and the check depends only on b0 and a2 (what the filter actually uses).
double magnitude(const BiquadCoefficients& c, double f_hz, double fs_hz) {
  const std::complex<double> z1 = std::polar(1.0, -2.0 * kPi * f_hz / fs_hz);  // z^-1
  const std::complex<double> num = c.b0 * (1.0 + z1) * (1.0 + z1);
  const std::complex<double> one_minus_z1 = 1.0 - z1;
  // 1 - a2 z^-1 = (1 - z^-1) + (1 - a2) z^-1; 1 - a2 is exact in floating point (Sterbenz).
  const std::complex<double> den = one_minus_z1 * (one_minus_z1 + (1.0 - c.a2) * z1) + 4.0 * c.b0 * z1;
  return std::abs(num / den);
}
// The same from the textbook direct form 1 + a1 z^-1 + a2 z^-2, and the bound on its rounding:
// each O(1) term carries ~eps, so the relative error is ~4 eps / |den|.
double direct_form_magnitude(const BiquadCoefficients& c, double f_hz, double fs_hz,
                             double* rel_error_bound) {
  const std::complex<double> z1 = std::polar(1.0, -2.0 * kPi * f_hz / fs_hz);
  const std::complex<double> num = c.b0 + c.b1 * z1 + c.b2 * z1 * z1;
  const std::complex<double> den = 1.0 + c.a1 * z1 + c.a2 * z1 * z1;
  *rel_error_bound = 16.0 * std::numeric_limits<double>::epsilon() / std::abs(den);
  return std::abs(num / den);
}
double magnitude(const FirstOrderCoefficients& c, double f_hz, double fs_hz) {
  const std::complex<double> z1 = std::polar(1.0, -2.0 * kPi * f_hz / fs_hz);
  return std::abs((c.b0 + c.b1 * z1) / (1.0 + c.a1 * z1));
}

// Closed form of a prewarped bilinear Butterworth of order n: the bilinear map sends the digital
// frequency w to the analogue 2 f_s tan(w T / 2), so |H|^2 = 1 / (1 + (tan(pi f/fs)/K)^(2n)).
double butterworth_magnitude(int order, double f_hz, double fc_hz, double fs_hz) {
  const double r = std::tan(kPi * f_hz / fs_hz) / std::tan(kPi * fc_hz / fs_hz);
  return 1.0 / std::sqrt(1.0 + std::pow(r, 2.0 * order));
}

// Amplitude of the steady-state response to sin(2 pi f t): run the filter for `settle_s`, then
// project one whole number of periods onto sin and cos (exact for a sinusoid of that period).
template <typename Filter>
double simulated_gain(Filter& lp, double f_hz, double fs_hz, double settle_s, int periods) {
  const long settle = std::lround(settle_s * fs_hz);
  const long per_period = std::lround(fs_hz / f_hz);
  const long n_measure = per_period * periods;
  double s_acc = 0.0;
  double c_acc = 0.0;
  for (long n = 0; n < settle + n_measure; ++n) {
    const double phase = 2.0 * kPi * f_hz * static_cast<double>(n) / fs_hz;
    EXPECT_EQ(lp.update(std::sin(phase)), Status::kOk);
    if (n >= settle) {
      s_acc += lp.value() * std::sin(phase);
      c_acc += lp.value() * std::cos(phase);
    }
  }
  const double scale = 2.0 / static_cast<double>(n_measure);
  return std::hypot(s_acc * scale, c_acc * scale);
}

struct Design {
  double fc_hz;
  double fs_hz;
};
// 0.5 Hz at 1 kHz is the seed's conditioning case (poles within 2.2e-3 of z = 1); 400 Hz is near
// Nyquist where the prewarping matters most.
constexpr Design kDesigns[] = {{0.5, 1000.0}, {0.05, 1000.0}, {10.0, 1000.0}, {400.0, 1000.0},
                               {3.0, 200.0}};

}  // namespace

// ------------------------------------------------------------------------------ LowPass2
TEST(LowPass2Test, HasMinusThreeDecibelsExactlyAtTheCutOff) {
  for (const Design& d : kDesigns) {
    LowPass2 lp;
    ASSERT_EQ(lp.configure(d.fc_hz, d.fs_hz), Status::kOk);
    // 1e-9: |den| ~ 1.4e-5 at fc = 0.5 Hz is a difference of O(1) terms, so coefficient rounding
    // (1e-16) becomes ~1e-11 relative; 1e-9 leaves two orders of margin.
    EXPECT_NEAR(magnitude(lp.coefficients(), d.fc_hz, d.fs_hz), 1.0 / std::sqrt(2.0), 1e-9)
        << "fc " << d.fc_hz << " fs " << d.fs_hz;
  }
}

TEST(LowPass2Test, MagnitudeFollowsTheWarpedButterworthClosedForm) {
  for (const Design& d : kDesigns) {
    LowPass2 lp;
    ASSERT_EQ(lp.configure(d.fc_hz, d.fs_hz), Status::kOk);
    for (double ratio : {0.01, 0.3, 1.0, 2.0, 0.9 * 0.5 * d.fs_hz / d.fc_hz}) {
      const double f = ratio * d.fc_hz;
      if (f >= 0.5 * d.fs_hz) continue;
      // The cancellation-free evaluation is accurate to ~1e-13 relative (rounding of tan in the
      // coefficients, a few ulps per complex operation); 1e-9 is the design requirement.
      const double expected = butterworth_magnitude(2, f, d.fc_hz, d.fs_hz);
      EXPECT_NEAR(magnitude(lp.coefficients(), f, d.fs_hz), expected, 1e-9 * expected + 1e-15)
          << "f " << f << " fc " << d.fc_hz;
    }
  }
}

TEST(LowPass2Test, DirectFormCoefficientsDescribeTheSameFilter) {
  for (const Design& d : kDesigns) {
    LowPass2 lp;
    ASSERT_EQ(lp.configure(d.fc_hz, d.fs_hz), Status::kOk);
    const BiquadCoefficients c = lp.coefficients();
    // Unity DC gain identity behind the increment form: 1 + a1 + a2 = b0 + b1 + b2 = 4 b0,
    // up to the rounding of the three O(1) terms.
    EXPECT_NEAR(1.0 + c.a1 + c.a2, 4.0 * c.b0, 4.0 * std::numeric_limits<double>::epsilon());
    for (double ratio : {0.01, 1.0, 2.0}) {
      const double f = ratio * d.fc_hz;
      if (f >= 0.5 * d.fs_hz) continue;
      double rel = 0.0;
      const double direct = direct_form_magnitude(c, f, d.fs_hz, &rel);
      const double stable = magnitude(c, f, d.fs_hz);
      EXPECT_NEAR(direct, stable, rel * stable + 1e-15) << "f " << f << " fc " << d.fc_hz;
    }
  }
}

TEST(LowPass2Test, StepResponseSettlesToExactlyOneAtSeedCutOff) {
  LowPass2 lp;
  ASSERT_EQ(lp.configure(0.5, 1000.0), Status::kOk);
  lp.reset(0.0);
  double peak = 0.0;
  // Envelope exp(-zeta w_c t), zeta w_c = 2.22 /s: after 30 s it is 1e-29, so what is left is the
  // filter's own DC gain, which the increment form makes 1 up to the rounding of the last update.
  for (int n = 0; n < 30000; ++n) {
    ASSERT_EQ(lp.update(1.0), Status::kOk);
    peak = std::max(peak, lp.value());
  }
  EXPECT_NEAR(lp.value(), 1.0, 1e-12);
  // Continuous 2nd-order Butterworth (zeta = 1/sqrt 2) overshoots by exp(-pi) = 4.32 %. At
  // fc/fs = 5e-4 the bilinear warping ((w T)^2 / 12 ~ 1e-6) and the sampling of the peak
  // (1 ms in a 0.7 s wide peak) each change it far less than 1e-4.
  EXPECT_NEAR(peak, 1.0 + std::exp(-kPi), 1e-4);
}

TEST(LowPass2Test, StepResponseHasNoRoundingDeadBandAtVeryLowCutOff) {
  // At 0.05 Hz / 1 kHz b0 = 2.5e-8: an uncompensated update stops moving once 4 b0 e < ulp/2,
  // i.e. e ~ 1e-9 short of the target. With the carried rounding error it must get within a few
  // ulps. 200 s = 44 / (zeta w_c) leaves a transient of exp(-44) ~ 1e-19.
  LowPass2 lp;
  ASSERT_EQ(lp.configure(0.05, 1000.0), Status::kOk);
  lp.reset(0.0);
  for (int n = 0; n < 200000; ++n) ASSERT_EQ(lp.update(1.0), Status::kOk);
  EXPECT_NEAR(lp.value(), 1.0, 4.0 * std::numeric_limits<double>::epsilon());
}

TEST(LowPass2Test, ConstantInputAfterSettlingIsAnExactFixedPoint) {
  LowPass2 lp;
  ASSERT_EQ(lp.configure(0.5, 1000.0), Status::kOk);
  // Offsets like a supply pressure in Pa: the increment form must not drift on them.
  for (double level : {2.07e7, -3.25, 1e-6}) {
    lp.reset(level);
    for (int n = 0; n < 100000; ++n) ASSERT_EQ(lp.update(level), Status::kOk);
    EXPECT_EQ(lp.value(), level);  // exact: the increment is b0 * 0 at the fixed point
  }
}

TEST(LowPass2Test, ImpulseResponseDecaysAndSumsToTheDcGain) {
  LowPass2 lp;
  ASSERT_EQ(lp.configure(0.5, 1000.0), Status::kOk);
  lp.reset(0.0);
  double sum = 0.0;
  double late_max = 0.0;
  for (int n = 0; n < 40000; ++n) {
    ASSERT_EQ(lp.update(n == 0 ? 1.0 : 0.0), Status::kOk);
    sum += lp.value();
    if (n >= 30000) late_max = std::max(late_max, std::fabs(lp.value()));
  }
  // The envelope after 30 s is exp(-66) times the ~3e-3 peak: zero at double precision.
  EXPECT_LT(late_max, 1e-25);
  // sum h[n] = H(1) = 1. Summing 4e4 terms of the ~1e-3 sequence rounds at ~1e-13 relative.
  EXPECT_NEAR(sum, 1.0, 1e-11);
}

TEST(LowPass2Test, SimulatedSineAtCutOffIsAttenuatedByThreeDecibels) {
  LowPass2 lp;
  ASSERT_EQ(lp.configure(0.5, 1000.0), Status::kOk);
  lp.reset(0.0);
  // 40 s of settling leaves a transient of exp(-2.22 * 40) ~ 1e-39; the projection over 4 whole
  // periods of 2000 samples is exact for the steady sinusoid, so the measured gain equals |H|
  // up to summation rounding (~1e-13). 1e-6 dB is therefore a safe and still sharp tolerance.
  const double gain = simulated_gain(lp, 0.5, 1000.0, 40.0, 4);
  EXPECT_NEAR(20.0 * std::log10(gain), -10.0 * std::log10(2.0), 1e-6);  // -3.0103 dB
}

TEST(LowPass2Test, RejectsBadCutOffAndKeepsItsState) {
  LowPass2 lp;
  ASSERT_EQ(lp.configure(5.0, 1000.0), Status::kOk);
  lp.reset(2.0);
  ASSERT_EQ(lp.update(3.0), Status::kOk);
  const LowPass2 before = lp;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(lp.configure(0.0, 1000.0), Status::kInvalidArgument);
  EXPECT_EQ(lp.configure(-1.0, 1000.0), Status::kInvalidArgument);
  EXPECT_EQ(lp.configure(500.0, 1000.0), Status::kInvalidArgument);  // = Nyquist
  EXPECT_EQ(lp.configure(600.0, 1000.0), Status::kInvalidArgument);
  EXPECT_EQ(lp.configure(nan, 1000.0), Status::kInvalidArgument);
  EXPECT_EQ(lp.configure(inf, 1000.0), Status::kInvalidArgument);
  EXPECT_EQ(lp.configure(1.0, nan), Status::kInvalidArgument);
  EXPECT_EQ(lp.configure(1.0, 0.0), Status::kInvalidArgument);
  EXPECT_EQ(lp.cutoff_hz(), 5.0);
  EXPECT_EQ(lp.value(), before.value());
  // The state is unchanged too: both filters continue identically.
  LowPass2 twin = before;
  for (int n = 0; n < 100; ++n) {
    ASSERT_EQ(lp.update(std::sin(0.1 * n)), Status::kOk);
    ASSERT_EQ(twin.update(std::sin(0.1 * n)), Status::kOk);
    ASSERT_EQ(lp.value(), twin.value());
  }
}

TEST(LowPass2Test, RefusesNonFiniteSampleWithoutTouchingState) {
  LowPass2 lp;
  ASSERT_EQ(lp.configure(0.5, 1000.0), Status::kOk);
  LowPass2 twin = lp;
  for (int n = 0; n < 500; ++n) {
    const double x = std::cos(0.01 * n);
    ASSERT_EQ(lp.update(x), Status::kOk);
    ASSERT_EQ(twin.update(x), Status::kOk);
    if (n % 50 == 7) {
      EXPECT_EQ(lp.update(std::numeric_limits<double>::quiet_NaN()), Status::kNotFinite);
      EXPECT_EQ(lp.update(-std::numeric_limits<double>::infinity()), Status::kNotFinite);
    }
    ASSERT_EQ(lp.value(), twin.value());
  }
}

TEST(LowPass2Test, RefusesUpdateBeforeConfigure) {
  LowPass2 lp;
  EXPECT_EQ(lp.update(1.0), Status::kNotInitialized);
  EXPECT_EQ(lp.value(), 0.0);
}

TEST(LowPass2Test, ResetToValueStartsWithoutTransient) {
  LowPass2 lp;
  ASSERT_EQ(lp.configure(0.5, 1000.0), Status::kOk);
  lp.reset(7.5);
  for (int n = 0; n < 1000; ++n) {
    ASSERT_EQ(lp.update(7.5), Status::kOk);
    ASSERT_EQ(lp.value(), 7.5);
  }
}

TEST(LowPass2Test, MakesNoHeapAllocationPerSample) {
  LowPass2 lp;
  ASSERT_EQ(lp.configure(0.5, 1000.0), Status::kOk);
  ehsa::core::Rng rng(11);
  ehsa::test::AllocScope scope;
  int refused = 0;
  for (int n = 0; n < 20000; ++n) refused += lp.update(rng.normal()) == Status::kOk ? 0 : 1;
  const auto stats = scope.stop();
  EXPECT_EQ(stats.allocations, 0u);
  EXPECT_EQ(refused, 0);
}

// ------------------------------------------------------------------------------ LowPass1
TEST(LowPass1Test, HasMinusThreeDecibelsExactlyAtTheCutOff) {
  for (const Design& d : kDesigns) {
    LowPass1 lp;
    ASSERT_EQ(lp.configure(d.fc_hz, d.fs_hz), Status::kOk);
    // First order: |den| ~ K ~ 1.6e-3 at worst, rounding ~1e-13 relative; 1e-9 as for LowPass2.
    EXPECT_NEAR(magnitude(lp.coefficients(), d.fc_hz, d.fs_hz), 1.0 / std::sqrt(2.0), 1e-9);
    for (double ratio : {0.1, 3.0}) {
      const double f = ratio * d.fc_hz;
      if (f >= 0.5 * d.fs_hz) continue;
      const double expected = butterworth_magnitude(1, f, d.fc_hz, d.fs_hz);
      EXPECT_NEAR(magnitude(lp.coefficients(), f, d.fs_hz), expected, 1e-9 * expected);
    }
  }
}

TEST(LowPass1Test, StepResponseMatchesTheBilinearClosedForm) {
  LowPass1 lp;
  ASSERT_EQ(lp.configure(0.5, 1000.0), Status::kOk);
  lp.reset(0.0);
  // From y = y1 + b0 (x + x1 - 2 y1) with x = 1 from n = 0 and a zero state: the error
  // e = 1 - y obeys e[0] = 1 - b0, e[n] = (1 - 2 b0) e[n-1], b0 = K / (1 + K).
  const double k = std::tan(kPi * 0.5 / 1000.0);
  const double b0 = k / (1.0 + k);
  for (int n = 0; n < 20000; ++n) {
    ASSERT_EQ(lp.update(1.0), Status::kOk);
    const double expected = 1.0 - (1.0 - b0) * std::pow(1.0 - 2.0 * b0, n);
    // pow vs repeated products: ~n ulps of rounding, i.e. < 1e-11 for n <= 2e4.
    ASSERT_NEAR(lp.value(), expected, 1e-11) << "n " << n;
  }
  EXPECT_NEAR(lp.value(), 1.0, 1e-12);  // e[2e4] = exp(-62.8): DC gain exactly one
}

TEST(LowPass1Test, StepResponseHasNoRoundingDeadBandAtVeryLowCutOff) {
  // 0.005 Hz / 1 kHz: b0 = 1.6e-5, uncompensated dead band e ~ ulp / (4 b0) ~ 3.5e-12.
  // 1.3e6 samples = 41 tau leave exp(-41) ~ 1.6e-18.
  LowPass1 lp;
  ASSERT_EQ(lp.configure(0.005, 1000.0), Status::kOk);
  lp.reset(0.0);
  for (int n = 0; n < 1300000; ++n) ASSERT_EQ(lp.update(1.0), Status::kOk);
  EXPECT_NEAR(lp.value(), 1.0, 4.0 * std::numeric_limits<double>::epsilon());
}

TEST(LowPass1Test, SimulatedSineAtCutOffIsAttenuatedByThreeDecibels) {
  LowPass1 lp;
  ASSERT_EQ(lp.configure(0.5, 1000.0), Status::kOk);
  lp.reset(0.0);
  // tau = 0.32 s: 40 s of settling leaves exp(-125); the tolerance reasoning of LowPass2 holds.
  const double gain = simulated_gain(lp, 0.5, 1000.0, 40.0, 4);
  EXPECT_NEAR(20.0 * std::log10(gain), -10.0 * std::log10(2.0), 1e-6);
}

TEST(LowPass1Test, RejectsBadInputAndKeepsState) {
  LowPass1 lp;
  EXPECT_EQ(lp.update(1.0), Status::kNotInitialized);
  ASSERT_EQ(lp.configure(1.0, 100.0), Status::kOk);
  lp.reset(4.0);
  ASSERT_EQ(lp.update(5.0), Status::kOk);
  const double y = lp.value();
  EXPECT_EQ(lp.configure(50.0, 100.0), Status::kInvalidArgument);
  EXPECT_EQ(lp.configure(std::numeric_limits<double>::infinity(), 100.0),
            Status::kInvalidArgument);
  EXPECT_EQ(lp.update(std::numeric_limits<double>::quiet_NaN()), Status::kNotFinite);
  EXPECT_EQ(lp.value(), y);
  EXPECT_EQ(lp.cutoff_hz(), 1.0);
  LowPass1 twin = lp;
  ASSERT_EQ(lp.update(6.0), Status::kOk);
  ASSERT_EQ(twin.update(6.0), Status::kOk);
  EXPECT_EQ(lp.value(), twin.value());
}

TEST(LowPass1Test, MakesNoHeapAllocationPerSample) {
  LowPass1 lp;
  ASSERT_EQ(lp.configure(0.5, 1000.0), Status::kOk);
  ehsa::core::Rng rng(12);
  ehsa::test::AllocScope scope;
  int refused = 0;
  for (int n = 0; n < 20000; ++n) refused += lp.update(rng.normal()) == Status::kOk ? 0 : 1;
  EXPECT_EQ(scope.stop().allocations, 0u);
  EXPECT_EQ(refused, 0);
}
