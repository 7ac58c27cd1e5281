// The platform-independent exponentials and logarithm against glibc's exp and log (correctly
// rounded since glibc 2.28 for double: within 0.5 ulp), so a bound of 4 ulp on ours is a bound
// of 4.5 ulp on the true value; the weights, growth factors and the ziggurat's tail need far
// less. The two-lane forms (lanes.hpp) must give each lane the scalar function's bits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "ehsa/core/rng.hpp"
#include "ehsa/prognosis/det_math.hpp"

namespace ehsa::prognosis {
namespace {

constexpr double kUlp = 0x1.0p-52;  // relative spacing of doubles in [1, 2)

TEST(DetMathTest, ExpSmallIsWithinFourUlpAroundZero) {
  for (int i = -3000; i <= 3000; ++i) {
    const double z = i * 1e-4;  // [-0.3, 0.3]: the polynomial range and the reduced path
    const double ref = std::exp(z);
    ASSERT_LE(std::fabs(exp_small(z) - ref), 4.0 * kUlp * ref) << z;
  }
}

TEST(DetMathTest, ExpDetIsWithinFourUlpOverTheNormalRange) {
  core::Rng rng(3);
  for (int i = 0; i < 200000; ++i) {
    const double t = rng.uniform(-708.0, 708.0);
    const double ref = std::exp(t);
    ASSERT_LE(std::fabs(exp_det(t) - ref), 4.0 * kUlp * ref) << t;
  }
  // Reduction boundaries: k ln 2 and (k + 1/2) ln 2.
  for (int k = -1000; k <= 1000; ++k) {
    for (double off : {0.0, 0.5, -0.5}) {
      const double t = (k + off) * 0.69314718055994530942;
      if (std::fabs(t) > 708.0) continue;
      const double ref = std::exp(t);
      ASSERT_LE(std::fabs(exp_det(t) - ref), 4.0 * kUlp * ref) << t;
    }
  }
}

TEST(DetMathTest, ExpDetHandlesTheEdgesLikeLibm) {
  EXPECT_EQ(exp_det(0.0), 1.0);
  EXPECT_EQ(exp_det(-800.0), 0.0);
  EXPECT_EQ(exp_det(-std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_TRUE(std::isinf(exp_det(800.0)));
  EXPECT_TRUE(std::isnan(exp_det(std::nan(""))));
  EXPECT_EQ(exp_det(-740.0), std::exp(-740.0));  // subnormal result: deferred to libm
}

TEST(DetMathTest, ExpInRangeIsExpDetWithoutTheRangeCheck) {
  core::Rng rng(3);
  for (int k = 0; k < 100000; ++k) {
    const double t = -708.0 + 1416.0 * rng.uniform();
    ASSERT_EQ(exp_in_range(t), exp_det(t)) << t;
  }
  EXPECT_EQ(exp_in_range(-708.0), exp_det(-708.0));
  EXPECT_EQ(exp_in_range(708.0), exp_det(708.0));
  EXPECT_EQ(exp_in_range(0.0), 1.0);
}

// The documented order: lane i mod 4, then (s0 + s1) + (s2 + s3). Values chosen so that the
// order shows: 1 + 2^-53 rounds back to 1 in a serial sum, but the lanes add the small
// values first among themselves.
TEST(DetMathTest, OrderedSumsFollowTheDocumentedLaneOrder) {
  const double e = 0x1.0p-53;
  const double v[7] = {1.0, e, e, e, 0.5, e, e};
  const double s0 = 1.0 + 0.5, s1 = e + e, s2 = e + e, s3 = e;
  EXPECT_EQ(sum_ordered(v, 7), (s0 + s1) + (s2 + s3));
  double serial = 0.0;
  for (double x : v) serial += x;
  EXPECT_NE(sum_ordered(v, 7), serial);  // the premise: the order matters for these values
  const double q0 = 1.0 + 0.25, q1 = e * e + e * e, q2 = e * e + e * e, q3 = e * e;
  EXPECT_EQ(sum_squares_ordered(v, 7), (q0 + q1) + (q2 + q3));
  for (std::size_t n = 0; n <= 7; ++n) {  // every tail length against a direct lane sum
    double lane[4] = {0.0, 0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < n; ++i) lane[i % 4] += v[i];
    EXPECT_EQ(sum_ordered(v, n), (lane[0] + lane[1]) + (lane[2] + lane[3])) << n;
  }
}

// log_positive (the ziggurat's tail and the multinomial walk's spacings): relative error
// within 4 ulp of glibc's log, over mantissas in every binade from 2^-60 to 2^40, next to 1
// (where ln v -> 0 and only a relative bound means anything) and on the generator's open
// uniforms (0, 1), its actual inputs. 4 ulp: what the measured maximum (3.x on a
// million draws) rounds up to; the atanh series' truncation is below 1e-20.
TEST(DetMathTest, LogPositiveIsWithinFourUlpOfLibm) {
  core::Rng rng(29);
  const auto check = [](double v) {
    const double ref = std::log(v);
    return std::fabs(log_positive(v) - ref) <= 4.0 * kUlp * std::fabs(ref);
  };
  for (int e = -60; e <= 40; ++e)
    for (int i = 0; i < 4000; ++i) {
      const double v = std::ldexp(1.0 + rng.uniform(), e);
      ASSERT_TRUE(check(v)) << v;
    }
  for (int i = 1; i <= 20000; ++i) {
    const double d = i * 1e-8;
    ASSERT_TRUE(check(1.0 + d)) << 1.0 + d;
    ASSERT_TRUE(check(1.0 - d)) << 1.0 - d;
  }
  for (int i = 0; i < 200000; ++i) {
    const double u = rng.uniform_open();
    ASSERT_TRUE(check(u)) << u;
  }
  EXPECT_EQ(log_positive(1.0), 0.0);
  EXPECT_EQ(log_positive(2.0), std::log(2.0));
}

std::uint64_t bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

// The particle loops call the two-lane forms; the tests above check the scalar ones. Each lane
// must be the scalar function to the bit (the same operations in the same order), on random
// arguments over the ranges the loops use.
TEST(DetMathTest, TwoLaneFormsGiveEachLaneTheScalarBits) {
  core::Rng rng(31);
  for (int i = 0; i < 100000; ++i) {
    const double t0 = rng.uniform(-708.0, 708.0), t1 = rng.uniform(-708.0, 708.0);
    const lanes::V2d e = exp_in_range_t(lanes::V2d{t0, t1});
    ASSERT_EQ(bits(e[0]), bits(exp_in_range(t0))) << t0;
    ASSERT_EQ(bits(e[1]), bits(exp_in_range(t1))) << t1;
    const double r0 = rng.uniform(-0.35, 0.35), r1 = rng.uniform(-0.35, 0.35);
    const lanes::V2d p = exp_reduced_t(lanes::V2d{r0, r1});
    ASSERT_EQ(bits(p[0]), bits(exp_reduced(r0))) << r0;
    ASSERT_EQ(bits(p[1]), bits(exp_reduced(r1))) << r1;
    const double v0 = std::ldexp(1.0 + rng.uniform(), static_cast<int>(rng.below(120)) - 60);
    const double v1 = rng.uniform_open();
    const lanes::V2d l = log_positive_t<lanes::V2d, lanes::V2u>(lanes::V2d{v0, v1});
    ASSERT_EQ(bits(l[0]), bits(log_positive(v0))) << v0;
    ASSERT_EQ(bits(l[1]), bits(log_positive(v1))) << v1;
  }
}

}  // namespace
}  // namespace ehsa::prognosis
