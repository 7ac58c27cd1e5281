// Saxena et al. (2008) metrics against the worked example of design/PHM.md and against
// hand-derived closed forms.
//
// The worked example: t_EoL = 100, predictions at t = 20, 40, 60, 80 with point RUL 100, 67,
// 42, 20 (r* = 80, 60, 40, 20). Hand derivation of every quoted figure, which fixes the
// conventions the library implements:
// - RA = 1 - |r* - r| / r*: 1 - 20/80 = 0.75, 1 - 7/60 = 0.883333, 1 - 2/40 = 0.95, 1 - 0 = 1.
// - CRA = mean of the four = 3.583333 / 4 = 0.895833 (t_lambda = t_EoL, lambda = 1).
// - PH, constant band r* +/- 0.1 * 100: 100 is outside [70, 90], 67 inside [50, 70], 42 inside
//   [30, 50], 20 inside [10, 30] -> t_i = 40, PH = 60. Cone r* (1 +/- 0.1): 67 outside [54, 66],
//   42 inside [36, 44], 20 inside [18, 22] -> PH = 40. First-entry and stays-inside agree here.
// - alpha-lambda (0.2, 0.5): t_P = 20, t_lambda = 20 + 0.5 * 80 = 60; 42 is inside [32, 48].
// - Convergence of |error| = 20, 7, 2, 0: the quoted centroid comes out ONLY with Saxena's
//   zero-order-hold strips (M(t_i) held over [t_i, t_{i+1}), the last point gives no strip):
//   area = 20 (20 + 7 + 2) = 580; x_c = (0.5 (40^2 - 20^2) 20 + 0.5 (60^2 - 40^2) 7
//   + 0.5 (80^2 - 60^2) 2) / 580 = 21800 / 580 = 37.586207; y_c = 0.5 * 20 (400 + 49 + 4) / 580
//   = 7.810345; distance from (t_P, 0) = (20, 0): hypot(17.586207, 7.810345) = 19.242566.
//   A trapezoid (piecewise-linear M) gives a different centroid (area 380), so "trapezoid
//   geometry" does not reproduce the worked example; it is offered as a separate option.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "ehsa/eval/prognostic_metrics.hpp"

namespace ehsa::eval {
namespace {

class PrognosticMetricsTest : public ::testing::Test {
 protected:
  static constexpr double kEol = 100.0;
  std::vector<RulPrediction> example_{RulPrediction::point(20, 100), RulPrediction::point(40, 67),
                                      RulPrediction::point(60, 42), RulPrediction::point(80, 20)};
};

// The figures in PHM.md are quoted to 6 significant digits; 5e-7 is half a unit of the last
// quoted digit, the rounding of the quote itself.
constexpr double kQuoteTol = 5e-7;

TEST_F(PrognosticMetricsTest, RelativeAccuracyReproducesWorkedExample) {
  const double expected[] = {0.75, 0.883333, 0.95, 1.0};
  for (std::size_t i = 0; i < example_.size(); ++i)
    EXPECT_NEAR(relative_accuracy(example_[i], kEol), expected[i], kQuoteTol) << i;
}

TEST_F(PrognosticMetricsTest, CumulativeRelativeAccuracyIsRulBasedMeanOverAllFour) {
  EXPECT_NEAR(cumulative_relative_accuracy(example_, kEol, 1.0), 0.895833, kQuoteTol);
  // Time-of-event based RA (1 - |t_EoL - (t + r)| / t_EoL) would give the optimistic
  // (0.8 + 0.93 + 0.98 + 1) / 4 = 0.9275; the RUL-based value must differ from it.
  EXPECT_GT(std::fabs(cumulative_relative_accuracy(example_, kEol, 1.0) - 0.9275), 0.03);
}

TEST_F(PrognosticMetricsTest, CumulativeRelativeAccuracyStopsAtLambda) {
  // lambda = 0.5 -> t_lambda = 60: mean of the first three RA values.
  EXPECT_NEAR(cumulative_relative_accuracy(example_, kEol, 0.5),
              (0.75 + (1.0 - 7.0 / 60.0) + 0.95) / 3.0, 1e-15);
}

TEST_F(PrognosticMetricsTest, PrognosticHorizonConstantBandIsSixty) {
  for (HorizonRule rule : {HorizonRule::kFirstEntry, HorizonRule::kStaysInside}) {
    const HorizonResult r =
        prognostic_horizon(example_, kEol, 0.1, 1.0, HorizonBand::kConstant, rule);
    ASSERT_TRUE(r.found);
    EXPECT_DOUBLE_EQ(r.horizon, 60.0);
    EXPECT_EQ(r.index, 1u);
  }
}

TEST_F(PrognosticMetricsTest, PrognosticHorizonConeBandIsForty) {
  for (HorizonRule rule : {HorizonRule::kFirstEntry, HorizonRule::kStaysInside}) {
    const HorizonResult r = prognostic_horizon(example_, kEol, 0.1, 1.0, HorizonBand::kCone, rule);
    ASSERT_TRUE(r.found);
    EXPECT_DOUBLE_EQ(r.horizon, 40.0);
  }
}

TEST_F(PrognosticMetricsTest, StaysInsideRuleIgnoresAnEarlyExcursionIntoTheBand) {
  // r* = 80, 60, 40, 20; the second prediction enters the band then the third leaves it.
  const std::vector<RulPrediction> p{RulPrediction::point(20, 100), RulPrediction::point(40, 62),
                                     RulPrediction::point(60, 60), RulPrediction::point(80, 21)};
  const HorizonResult first =
      prognostic_horizon(p, kEol, 0.1, 1.0, HorizonBand::kConstant, HorizonRule::kFirstEntry);
  const HorizonResult stays =
      prognostic_horizon(p, kEol, 0.1, 1.0, HorizonBand::kConstant, HorizonRule::kStaysInside);
  ASSERT_TRUE(first.found);
  ASSERT_TRUE(stays.found);
  EXPECT_DOUBLE_EQ(first.horizon, 60.0);
  EXPECT_DOUBLE_EQ(stays.horizon, 20.0);
}

TEST_F(PrognosticMetricsTest, PrognosticHorizonUsesProbabilityMassAgainstBeta) {
  // Samples at t = 40 (band [50, 70]): 3 of 4 inside -> mass 0.75.
  std::vector<RulPrediction> p{RulPrediction::point(20, 100)};
  RulPrediction q;
  q.time = 40;
  q.rul = 60;
  q.distribution = RulDistribution::samples({55, 60, 65, 90});
  p.push_back(q);
  p.push_back(RulPrediction::point(60, 40));
  const HorizonResult lax =
      prognostic_horizon(p, kEol, 0.1, 0.7, HorizonBand::kConstant, HorizonRule::kFirstEntry);
  const HorizonResult strict =
      prognostic_horizon(p, kEol, 0.1, 0.8, HorizonBand::kConstant, HorizonRule::kFirstEntry);
  EXPECT_DOUBLE_EQ(lax.horizon, 60.0);
  EXPECT_DOUBLE_EQ(strict.horizon, 40.0);
}

TEST_F(PrognosticMetricsTest, AlphaLambdaPassesOnWorkedExample) {
  const AlphaLambdaResult r = alpha_lambda(example_, kEol, 0.2, 0.5, 0.5);
  ASSERT_TRUE(r.evaluated);
  EXPECT_DOUBLE_EQ(r.t_lambda, 60.0);
  EXPECT_EQ(r.index, 2u);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(r.probability, 1.0);
}

TEST_F(PrognosticMetricsTest, AlphaLambdaFailsOutsideTheCone) {
  // At t = 60 (r* = 40, cone [32, 48]) a prediction of 50 is outside.
  std::vector<RulPrediction> p = example_;
  p[2] = RulPrediction::point(60, 50);
  const AlphaLambdaResult r = alpha_lambda(p, kEol, 0.2, 0.5, 0.5);
  ASSERT_TRUE(r.evaluated);
  EXPECT_FALSE(r.passed);
}

TEST_F(PrognosticMetricsTest, RelativeAccuracyAtLambdaPicksFirstPredictionAfterTLambda) {
  const RaAtLambdaResult r = relative_accuracy_at_lambda(example_, kEol, 0.5);
  ASSERT_TRUE(r.evaluated);
  EXPECT_NEAR(r.ra, 0.95, 1e-15);
}

TEST_F(PrognosticMetricsTest, ConvergenceReproducesWorkedExampleWithZeroOrderHold) {
  const std::vector<double> t{20, 40, 60, 80};
  const std::vector<double> e = absolute_error_series(example_, kEol);
  ASSERT_EQ(e, (std::vector<double>{20, 7, 2, 0}));
  const ConvergenceResult c = convergence(t, e, ConvergenceGeometry::kZeroOrderHold);
  // Exact fractions derived in the file comment; the quoted figures carry 4 decimals, so the
  // tolerance is half a unit of the 4th decimal.
  EXPECT_NEAR(c.centroid_t, 21800.0 / 580.0, 1e-12);
  EXPECT_NEAR(c.centroid_m, 4530.0 / 580.0, 1e-12);
  EXPECT_NEAR(c.centroid_t, 37.5862, 5e-5);
  EXPECT_NEAR(c.centroid_m, 7.8103, 5e-5);
  EXPECT_NEAR(c.distance, 19.2426, 5e-5);
}

TEST_F(PrognosticMetricsTest, TrapezoidConvergenceMatchesTriangleCentroid) {
  // M falls linearly from 30 at t = 10 to 0 at t = 40: one triangle, centroid at
  // (10 + 30 / 3, 30 / 3) = (20, 10); an extra midpoint must not change it.
  const ConvergenceResult c =
      convergence({10, 25, 40}, {30, 15, 0}, ConvergenceGeometry::kTrapezoid);
  EXPECT_NEAR(c.centroid_t, 20.0, 1e-12);
  EXPECT_NEAR(c.centroid_m, 10.0, 1e-12);
  EXPECT_NEAR(c.distance, std::hypot(10.0, 10.0), 1e-12);
  // And it differs from the worked example's zero-order-hold figure.
  const ConvergenceResult w =
      convergence({20, 40, 60, 80}, {20, 7, 2, 0}, ConvergenceGeometry::kTrapezoid);
  EXPECT_GT(std::fabs(w.distance - 19.2426), 0.1);
}

TEST_F(PrognosticMetricsTest, FasterConvergingErrorHasSmallerDistance) {
  const std::vector<double> t{0, 10, 20, 30, 40};
  const ConvergenceResult fast = convergence(t, {10, 2, 1, 0.5, 0});
  const ConvergenceResult slow = convergence(t, {10, 9, 8, 7, 0});
  EXPECT_LT(fast.distance, slow.distance);
}

TEST(RulDistributionTest, PmfSplitsPartialBinsUniformlyAndKeepsMassBeyond) {
  // Bins [0, 10) 0.2, [10, 20) 0.5, beyond 20: 0.3.
  const RulDistribution d = RulDistribution::pmf({0, 10, 20}, {0.2, 0.5}, 0.3);
  EXPECT_NEAR(d.probability_in(5, 15), 0.1 + 0.25, 1e-15);
  EXPECT_NEAR(d.probability_in(0, 20), 0.7, 1e-15);
  EXPECT_NEAR(d.probability_in(0, INFINITY), 1.0, 1e-15);
}

TEST(RulDistributionTest, StepPmfCentresBinsOnTheGrid) {
  // P(RUL = 0) = 0.1, P(1) = 0.3, P(2) = 0.4 with dt = 2; 0.2 beyond. Bins [-1, 1), [1, 3),
  // [3, 5): [1, 4] holds 0.3 + half of 0.4.
  const RulDistribution d = RulDistribution::from_step_pmf({0.1, 0.3, 0.4}, 2.0, 0.2);
  EXPECT_NEAR(d.probability_in(1.0, 4.0), 0.5, 1e-15);
  EXPECT_NEAR(d.probability_in(-1.0, INFINITY), 1.0, 1e-15);
}

TEST(RulDistributionTest, IntervalFunctionIsCalledWithTheBounds) {
  // Exponential RUL with mean 10: P[a, b] = exp(-a/10) - exp(-b/10).
  const RulDistribution d = RulDistribution::interval_function(
      [](double a, double b) { return std::exp(-a / 10.0) - std::exp(-b / 10.0); });
  EXPECT_NEAR(d.probability_in(0, 10), 1.0 - std::exp(-1.0), 1e-15);
}

TEST(RulDistributionTest, WeightedSamplesAreNormalised) {
  const RulDistribution d = RulDistribution::samples({1, 2, 3}, {1, 1, 2});
  EXPECT_NEAR(d.probability_in(2.5, 3.5), 0.5, 1e-15);
}

TEST(PrognosticMetricsInputTest, RejectsUnorderedOrEmptyInput) {
  EXPECT_THROW((void)cumulative_relative_accuracy({}, 100.0), std::invalid_argument);
  EXPECT_THROW((void)cumulative_relative_accuracy(
                   {RulPrediction::point(40, 60), RulPrediction::point(20, 80)}, 100.0),
               std::invalid_argument);
  EXPECT_THROW((void)convergence({0, 1}, {0, 0}), std::invalid_argument);
  EXPECT_THROW((void)RulDistribution::samples({1}, {-1}), std::invalid_argument);
}

}  // namespace
}  // namespace ehsa::eval
