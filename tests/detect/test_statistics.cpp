#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ehsa/core/rng.hpp"
#include "ehsa/detect/statistics.hpp"

using ehsa::detect::binomial_cdf;
using ehsa::detect::empirical_quantile_sorted;
using ehsa::detect::normal_cdf;
using ehsa::detect::normal_quantile;

namespace {

// Independent reference: direct sum of pmf terms from std::lgamma (test code only; lgamma is
// not used by the library because glibc's writes the global signgam).
double reference_cdf(long k, long n, double p) {
  if (k < 0) return 0.0;
  if (k >= n) return 1.0;
  const double ln = std::lgamma(static_cast<double>(n) + 1.0);
  double sum = 0.0;
  for (long i = 0; i <= k; ++i) {
    const double di = static_cast<double>(i);
    const double log_pmf = ln - std::lgamma(di + 1.0) -
                           std::lgamma(static_cast<double>(n - i) + 1.0) + di * std::log(p) +
                           static_cast<double>(n - i) * std::log1p(-p);
    sum += std::exp(log_pmf);
  }
  return sum;
}

}  // namespace

TEST(BinomialCdfTest, MatchesDirectLgammaSumOverAllCounts) {
  for (long n : {1L, 2L, 5L, 20L, 100L, 256L}) {
    for (double p : {1e-4, 0.025, 0.05, 0.3, 0.5, 0.77, 0.95, 0.9999}) {
      for (long k = -1; k <= n; ++k) {
        const double ref = reference_cdf(k, n, p);
        const double got = binomial_cdf(k, n, p);
        // The reference's lgamma terms (~1e3 for n = 256) each carry ~1e-16 relative error,
        // i.e. ~1e-13 absolute in the exponent; ours sums n log-ratios (~n ulp). Relative
        // 1e-10 covers both with margin. Values below ~1e-290 are compared absolutely: there the
        // reference's own exp() loses bits to subnormals.
        ASSERT_NEAR(got, ref, 1e-10 * ref + 1e-290) << "k " << k << " n " << n << " p " << p;
      }
    }
  }
}

TEST(BinomialCdfTest, ReproducesClosedFormValues) {
  // P(K <= 0) = (1 - p)^n and P(K <= n - 1) = 1 - p^n.
  EXPECT_NEAR(binomial_cdf(0, 20, 0.05), std::pow(0.95, 20), 1e-15);
  EXPECT_NEAR(binomial_cdf(19, 20, 0.05), 1.0 - std::pow(0.05, 20), 1e-15);
  EXPECT_NEAR(binomial_cdf(255, 256, 0.5), 1.0 - std::pow(0.5, 256), 1e-15);
  // Symmetry at p = 1/2 with n odd: P(K <= (n - 1)/2) = 1/2 exactly.
  for (long n : {1L, 21L, 255L}) EXPECT_NEAR(binomial_cdf((n - 1) / 2, n, 0.5), 0.5, 1e-13);
  // Complement symmetry: P(K <= k | n, p) = 1 - P(K <= n - k - 1 | n, 1 - p).
  for (long k = 0; k < 40; ++k) {
    EXPECT_NEAR(binomial_cdf(k, 40, 0.13), 1.0 - binomial_cdf(40 - k - 1, 40, 0.87), 1e-14);
  }
  // Hand computation for the detector's default (M = 20, p0 = 0.05):
  // P(K <= 3) = sum_{i<=3} C(20,i) 0.05^i 0.95^(20-i), C(20,i) = 1, 20, 190, 1140.
  const double q = 0.95;
  const double p = 0.05;
  const double by_hand = std::pow(q, 20) + 20 * p * std::pow(q, 19) +
                         190 * p * p * std::pow(q, 18) + 1140 * p * p * p * std::pow(q, 17);
  EXPECT_NEAR(binomial_cdf(3, 20, 0.05), by_hand, 1e-15);
}

TEST(BinomialCdfTest, StaysFiniteMonotoneAndBoundedAtExtremes) {
  for (double p : {1e-12, 0.5, 1.0 - 1e-12}) {
    double prev = 0.0;
    for (long k = 0; k <= 256; ++k) {
      const double c = binomial_cdf(k, 256, p);
      ASSERT_TRUE(std::isfinite(c));
      ASSERT_GE(c, prev) << "k " << k << " p " << p;
      ASSERT_LE(c, 1.0);
      prev = c;
    }
  }
  // p^n = 1e-3072 underflows any direct product; the log domain still gives the upper tail.
  EXPECT_EQ(binomial_cdf(0, 256, 1.0 - 1e-12), 0.0);
  EXPECT_TRUE(std::isnan(binomial_cdf(1, 10, 1.5)));
  EXPECT_TRUE(std::isnan(binomial_cdf(1, 10, std::numeric_limits<double>::quiet_NaN())));
  EXPECT_EQ(binomial_cdf(3, 10, 0.0), 1.0);
  EXPECT_EQ(binomial_cdf(3, 10, 1.0), 0.0);
}

TEST(NormalQuantileTest, InvertsTheNormalCdfToRoundingAccuracy) {
  for (double p : {1e-12, 1e-6, 0.001, 0.02425, 0.025, 0.05, 0.3, 0.5, 0.7, 0.95, 0.975, 0.999}) {
    const double x = normal_quantile(p);
    // One Halley step from Acklam's 1.15e-9 leaves ~1e-16 relative in p; the check is done in
    // the smaller tail, where erfc keeps relative precision.
    const double back = p < 0.5 ? normal_cdf(x) : 1.0 - normal_cdf(x);
    const double target = p < 0.5 ? p : 1.0 - p;
    EXPECT_NEAR(back, target, 1e-13 * target) << "p " << p;
  }
  // Published values of z_0.95, z_0.975 (Abramowitz & Stegun table 26.5).
  EXPECT_NEAR(normal_quantile(0.95), 1.6448536269514722, 1e-14);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_EQ(normal_quantile(0.5), 0.0);
  EXPECT_TRUE(std::isnan(normal_quantile(0.0)));
  EXPECT_TRUE(std::isnan(normal_quantile(1.0)));
}

TEST(EmpiricalQuantileTest, InterpolatesBetweenOrderStatisticsAtRankNPlusOneQ) {
  ehsa::core::Rng rng(31);
  std::vector<double> x(100);
  for (double& v : x) v = rng.normal(3.0, 2.0);
  std::sort(x.begin(), x.end());
  // (100 + 1) * 0.95 = 95.95: 95 % of the way from x_(95) to x_(96) (1-based).
  const double expected = x[94] + 0.95 * (x[95] - x[94]);
  EXPECT_NEAR(empirical_quantile_sorted(x.data(), x.size(), 0.95), expected, 1e-15);
  // Clamping at the ends, and an exact order statistic where (n + 1) q is an integer.
  EXPECT_EQ(empirical_quantile_sorted(x.data(), x.size(), 0.001), x.front());
  EXPECT_EQ(empirical_quantile_sorted(x.data(), x.size(), 0.999), x.back());
  const double five[] = {1.0, 2.0, 4.0, 8.0, 16.0};
  EXPECT_EQ(empirical_quantile_sorted(five, 5, 0.5), 4.0);  // h = 3
  EXPECT_EQ(empirical_quantile_sorted(five, 5, 0.75), 12.0);  // h = 4.5
  EXPECT_TRUE(std::isnan(empirical_quantile_sorted(five, 0, 0.5)));
}
