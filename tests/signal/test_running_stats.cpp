#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "alloc_counter.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/signal/running_stats.hpp"

using ehsa::core::Status;
using ehsa::signal::RunningStats;

namespace {

struct TwoPass {
  double mean;
  double variance;  // n - 1
};
// Corrected two-pass algorithm (Chan, Golub & LeVeque 1983): mean first, then the squared
// deviations with the first-order correction for the rounding of the mean.
TwoPass two_pass(const std::vector<double>& x) {
  const double n = static_cast<double>(x.size());
  double sum = 0.0;
  for (double v : x) sum += v;
  double mean = sum / n;
  double ss = 0.0;
  double comp = 0.0;
  for (double v : x) {
    ss += (v - mean) * (v - mean);
    comp += v - mean;
  }
  mean += comp / n;
  return {mean, (ss - comp * comp / n) / (n - 1.0)};
}

}  // namespace

// ------------------------------------------------------------------------------ RunningStats
TEST(RunningStatsTest, MatchesTwoPassOnLargeOffsetWhereNaiveFormulaFails) {
  ehsa::core::Rng rng(21);
  std::vector<double> x;
  RunningStats s;
  for (int i = 0; i < 10000; ++i) {
    x.push_back(1e9 + rng.normal(0.0, 0.01));
    ASSERT_EQ(s.update(x.back()), Status::kOk);
  }
  const TwoPass ref = two_pass(x);
  ASSERT_EQ(s.count(), 10000u);
  // Mean: 1e9 with ulp 1.2e-7; Welford's mean accumulates ~sqrt(n) ulps of rounding, < 1e-4.
  EXPECT_NEAR(s.mean(), ref.mean, 1e-4);
  // Variance 1e-4 from values whose own quantisation is 1.2e-7 (the same doubles feed both
  // algorithms): Welford's relative error is O(n eps kappa) with kappa = mean/sd = 1e11 in the
  // worst case, but the deviations are computed exactly to a few ulps; observed ~1e-7, so 1e-5.
  EXPECT_NEAR(s.variance(), ref.variance, 1e-5 * ref.variance);
  EXPECT_NEAR(s.stddev(), std::sqrt(ref.variance), 1e-5 * std::sqrt(ref.variance));
  // The naive sum(x^2)/n - mean^2 loses everything: sum(x^2) ~ 1e22 has ulp ~ 2e6, so its
  // error exceeds the variance itself by orders of magnitude. This shows the test data is the
  // hard case.
  double sum = 0.0;
  double sum2 = 0.0;
  for (double v : x) {
    sum += v;
    sum2 += v * v;
  }
  const double n = static_cast<double>(x.size());
  const double naive = (sum2 - sum * sum / n) / (n - 1.0);
  EXPECT_GT(std::fabs(naive - ref.variance), 100.0 * ref.variance);
}

TEST(RunningStatsTest, GivesSampleVarianceWithNMinusOneAndExtremes) {
  RunningStats s;
  for (double v : {2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0}) ASSERT_EQ(s.update(v), Status::kOk);
  // Population variance of this textbook set is 4 exactly; sample variance 32/7.
  EXPECT_DOUBLE_EQ(s.mean(), 5.0);
  EXPECT_DOUBLE_EQ(s.population_variance(), 4.0);
  EXPECT_DOUBLE_EQ(s.variance(), 32.0 / 7.0);
  EXPECT_DOUBLE_EQ(s.stddev(), std::sqrt(32.0 / 7.0));
  EXPECT_EQ(s.min(), 2.0);
  EXPECT_EQ(s.max(), 9.0);
}

TEST(RunningStatsTest, VarianceIsZeroBelowTwoSamplesAndResetClears) {
  RunningStats s;
  EXPECT_EQ(s.count(), 0u);
  EXPECT_EQ(s.variance(), 0.0);
  EXPECT_EQ(s.population_variance(), 0.0);
  ASSERT_EQ(s.update(3.0), Status::kOk);
  EXPECT_EQ(s.mean(), 3.0);
  EXPECT_EQ(s.variance(), 0.0);
  ASSERT_EQ(s.update(5.0), Status::kOk);
  EXPECT_EQ(s.variance(), 2.0);
  s.reset();
  EXPECT_EQ(s.count(), 0u);
  EXPECT_EQ(s.mean(), 0.0);
  ASSERT_EQ(s.update(-1.0), Status::kOk);
  EXPECT_EQ(s.mean(), -1.0);
  EXPECT_EQ(s.min(), -1.0);
}

TEST(RunningStatsTest, RefusesNonFiniteSamplesWithoutChange) {
  RunningStats s;
  ASSERT_EQ(s.update(1.0), Status::kOk);
  ASSERT_EQ(s.update(2.0), Status::kOk);
  EXPECT_EQ(s.update(std::numeric_limits<double>::quiet_NaN()), Status::kNotFinite);
  EXPECT_EQ(s.update(std::numeric_limits<double>::infinity()), Status::kNotFinite);
  EXPECT_EQ(s.count(), 2u);
  EXPECT_EQ(s.mean(), 1.5);
  EXPECT_EQ(s.variance(), 0.5);
  EXPECT_EQ(s.max(), 2.0);
}

TEST(RunningStatsTest, MakesNoHeapAllocationPerSample) {
  RunningStats s;
  ehsa::core::Rng rng(22);
  ehsa::test::AllocScope scope;
  int refused = 0;
  for (int n = 0; n < 20000; ++n) refused += s.update(rng.normal()) == Status::kOk ? 0 : 1;
  EXPECT_EQ(scope.stop().allocations, 0u);
  EXPECT_EQ(refused, 0);
  EXPECT_EQ(s.count(), 20000u);
}
