#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

#include "alloc_counter.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/signal/derivative.hpp"

using ehsa::core::Status;
using ehsa::signal::Derivative;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kFs = 1000.0;
}  // namespace

TEST(DerivativeTest, RampGivesItsExactSlopeAfterSettling) {
  Derivative d;
  ASSERT_EQ(d.configure(20.0, kFs), Status::kOk);
  // An LVDT-like ramp: 0.05 m offset, 0.012 m/s. tau = 8 ms, so 1 s is 125 time constants.
  const double x0 = 0.05;
  const double v = 0.012;
  d.reset(x0, 0.0);
  for (int n = 1; n <= 1000; ++n) {
    ASSERT_EQ(d.update(x0 + v * static_cast<double>(n) / kFs), Status::kOk);
  }
  // The slope is an exact fixed point; what remains is the rounding of x - x1 (ulp(0.062) /
  // 1.2e-5 ~ 6e-13 relative, times 1/beta ~ 8 for the smoothing): 1e-10 relative is safe.
  EXPECT_NEAR(d.value(), v, 1e-10 * v);
}

TEST(DerivativeTest, ResetWithSlopeHasNoTransientOnARamp) {
  Derivative d;
  ASSERT_EQ(d.configure(5.0, kFs), Status::kOk);
  const double v = -0.3;
  d.reset(1.0, v);
  for (int n = 1; n <= 200; ++n) {
    ASSERT_EQ(d.update(1.0 + v * static_cast<double>(n) / kFs), Status::kOk);
    // Rounding of the backward difference only (ulp(1) * kFs ~ 2e-13 absolute).
    ASSERT_NEAR(d.value(), v, 1e-11) << "n " << n;
  }
}

TEST(DerivativeTest, SineResponseEqualsTheBilinearTransferFunction) {
  // Steady state of the response to A sin(w t) is A |H(e^{jwT})| sin(w t + arg H), with
  // H(e^{jwT}) = jW / (1 + jW tau), W = 2 f_s tan(w T / 2) (the bilinear frequency map).
  Derivative d;
  ASSERT_EQ(d.configure(20.0, kFs), Status::kOk);
  const double a = 0.01;
  const double w = 2.0 * kPi * 1.5;
  const double big_w = 2.0 * kFs * std::tan(0.5 * w / kFs);
  const std::complex<double> jw(0.0, big_w);
  const std::complex<double> h = jw / (1.0 + jw * d.tau_s());
  d.reset(0.0, a * w);  // close to the steady state, the rest decays in a few tau
  double max_err = 0.0;
  for (int n = 1; n <= 3000; ++n) {
    const double t = static_cast<double>(n) / kFs;
    ASSERT_EQ(d.update(a * std::sin(w * t)), Status::kOk);
    if (n > 1000) {  // 1 s = 125 tau: transient below 1e-50
      const double expected = a * std::abs(h) * std::sin(w * t + std::arg(h));
      max_err = std::max(max_err, std::fabs(d.value() - expected));
    }
  }
  // Difference rounding: ulp(0.01) * f_s / beta ~ 2e-15 * 8: 1e-12 absolute (amplitude 0.094).
  EXPECT_LT(max_err, 1e-12);
}

TEST(DerivativeTest, TracksTheAnalyticDerivativeOfASineWithinItsBandwidthError) {
  Derivative d;
  const double fb = 20.0;
  ASSERT_EQ(d.configure(fb, kFs), Status::kOk);
  const double a = 0.01;
  const double w = 2.0 * kPi * 1.0;
  d.reset(0.0, a * w);
  double max_err = 0.0;
  for (int n = 1; n <= 3000; ++n) {
    const double t = static_cast<double>(n) / kFs;
    ASSERT_EQ(d.update(a * std::sin(w * t)), Status::kOk);
    if (n > 1000) max_err = std::max(max_err, std::fabs(d.value() - a * w * std::cos(w * t)));
  }
  // Against the ideal derivative j w, the smoothing pole costs |1/(1 + j w tau) - 1| =
  // w tau / sqrt(1 + (w tau)^2) (here 0.05) and the bilinear warping (w T)^2 / 12 ~ 3e-6.
  const double wt = w * d.tau_s();
  const double bound = a * w * (wt / std::sqrt(1.0 + wt * wt) + 1e-5);
  EXPECT_LT(max_err, bound);
  // And the bound is tight: a derivative without smoothing lag would fail this (not vacuous).
  EXPECT_GT(max_err, 0.9 * a * w * wt / std::sqrt(1.0 + wt * wt));
}

TEST(DerivativeTest, BandwidthIsTheMinusThreeDecibelPointOfTheSmoothingPole) {
  // |H| / W = 1 / sqrt(1 + (W tau)^2) equals 1/sqrt(2) at f_b because tau was prewarped.
  Derivative d;
  ASSERT_EQ(d.configure(50.0, kFs), Status::kOk);
  const double big_w = 2.0 * kFs * std::tan(kPi * 50.0 / kFs);
  EXPECT_NEAR(big_w * d.tau_s(), 1.0, 1e-14);  // pure rounding of tan and two divisions
  EXPECT_DOUBLE_EQ(d.bandwidth_hz(), 50.0);
}

TEST(DerivativeTest, RejectsBadConfigurationAndNonFiniteSamples) {
  Derivative d;
  EXPECT_EQ(d.update(1.0), Status::kNotInitialized);
  EXPECT_EQ(d.configure(0.0, kFs), Status::kInvalidArgument);
  EXPECT_EQ(d.configure(500.0, kFs), Status::kInvalidArgument);
  EXPECT_EQ(d.configure(std::numeric_limits<double>::quiet_NaN(), kFs), Status::kInvalidArgument);
  EXPECT_FALSE(d.configured());
  ASSERT_EQ(d.configure(10.0, kFs), Status::kOk);
  d.reset(0.0, 0.0);
  ASSERT_EQ(d.update(0.001), Status::kOk);
  Derivative twin = d;
  EXPECT_EQ(d.update(std::numeric_limits<double>::infinity()), Status::kNotFinite);
  EXPECT_EQ(d.configure(-3.0, kFs), Status::kInvalidArgument);
  EXPECT_EQ(d.bandwidth_hz(), 10.0);
  ASSERT_EQ(d.update(0.002), Status::kOk);
  ASSERT_EQ(twin.update(0.002), Status::kOk);
  EXPECT_EQ(d.value(), twin.value());
}

TEST(DerivativeTest, MakesNoHeapAllocationPerSample) {
  Derivative d;
  ASSERT_EQ(d.configure(10.0, kFs), Status::kOk);
  ehsa::core::Rng rng(13);
  ehsa::test::AllocScope scope;
  int refused = 0;
  for (int n = 0; n < 20000; ++n) refused += d.update(rng.normal()) == Status::kOk ? 0 : 1;
  EXPECT_EQ(scope.stop().allocations, 0u);
  EXPECT_EQ(refused, 0);
}
