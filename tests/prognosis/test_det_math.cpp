// The platform-independent exponentials against glibc's exp (correctly rounded since glibc
// 2.28 for double: within 0.5 ulp), so a bound of 4 ulp on ours is a bound of 4.5 ulp on the
// true value; the weights and growth factors need far less.
#include <gtest/gtest.h>

#include <cmath>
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

}  // namespace
}  // namespace ehsa::prognosis
