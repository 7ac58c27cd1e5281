// The isolation stage (detect/isolation.hpp): exact signatures, the fitted sizes, the error rate
// against its closed form, the unexplained flag, refusals, no allocation, fixed results.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "alloc_counter.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/detect/isolation.hpp"
#include "ehsa/detect/statistics.hpp"

namespace {

using ehsa::core::Status;
using ehsa::detect::isolate;
using ehsa::detect::IsolationConfig;
using ehsa::detect::IsolationResult;

// Three features, four hypotheses: no fault, and three faults with distinct signatures (a
// leakage-like, a friction-like and a null-bias-like row, in standardised units per unit fault).
IsolationConfig three_faults() {
  IsolationConfig c;
  c.feature_count = 3;
  c.hypothesis_count = 4;
  const double rows[4][3] = {{0, 0, 0}, {1.0, 0.2, 0.0}, {0.1, 1.0, 0.3}, {0.0, -0.2, 1.0}};
  for (int h = 0; h < 4; ++h) {
    c.prior[h] = 1.0;
    for (int m = 0; m < 3; ++m) c.signature[h][m] = rows[h][m];
  }
  return c;
}

TEST(Isolation, ANoiseFreeFaultIsIsolatedWithItsSize) {
  const IsolationConfig c = three_faults();
  for (std::uint32_t h = 1; h < 4; ++h) {
    double z[3];
    for (int m = 0; m < 3; ++m) z[m] = 6.0 * c.signature[h][m];
    IsolationResult r;
    ASSERT_EQ(isolate(c, z, r), Status::kOk);
    EXPECT_EQ(r.best, h);
    EXPECT_NEAR(r.size[h], 6.0, 1e-12);
    EXPECT_NEAR(r.residual_chi2, 0.0, 1e-20);
    EXPECT_GT(r.confidence, 0.99);
    double sum = 0.0;
    for (std::uint32_t g = 0; g < 4; ++g) sum += r.posterior[g];
    EXPECT_NEAR(sum, 1.0, 1e-15);
  }
}

TEST(Isolation, NoDeviationIsNoFaultAndFaultSizesAreNeverNegative) {
  const IsolationConfig c = three_faults();
  const double zero[3] = {0, 0, 0};
  IsolationResult r;
  ASSERT_EQ(isolate(c, zero, r), Status::kOk);
  EXPECT_EQ(r.best, 0u);  // ties break to the first: the no-fault row
  // A deviation against every fault's direction: each fault's size clamps to 0.
  const double against[3] = {-3.0, -3.0, -3.0};
  ASSERT_EQ(isolate(c, against, r), Status::kOk);
  for (std::uint32_t h = 1; h < 4; ++h) EXPECT_EQ(r.size[h], 0.0) << h;
}

// Two faults with orthogonal unit signatures, equal priors, fault of size a on the first plus
// N(0, 1) noise. With the sizes clamped at zero the second wins only when z2 > max(z1, 0) (both
// negative is a tie, which goes to the first row), so the error probability is
//   P = int_0^inf phi(t) Phi(t - a) dt        (-> Phi(-a / sqrt(2)) as a grows),
// integrated here by Simpson's rule on [0, 12] (error < 1e-9). Over 20 000 seeded draws the error
// count must lie within 4 binomial sd of it.
TEST(Isolation, ErrorRateOfTwoOrthogonalFaultsMatchesTheClosedForm) {
  IsolationConfig c;
  c.feature_count = 2;
  c.hypothesis_count = 2;
  c.signature[0][0] = 1.0;
  c.signature[1][1] = 1.0;
  c.prior[0] = c.prior[1] = 1.0;
  ehsa::core::Rng rng(2026, 13);
  for (double a : {1.0, 2.0, 3.0}) {
    const int n = 20000;
    int wrong = 0;
    for (int k = 0; k < n; ++k) {
      const double z[2] = {a + rng.normal(), rng.normal()};
      IsolationResult r;
      ASSERT_EQ(isolate(c, z, r), Status::kOk);
      wrong += r.best != 0 ? 1 : 0;
    }
    const int steps = 2400;
    const double h = 12.0 / steps;
    double p = 0.0;
    for (int k = 0; k <= steps; ++k) {
      const double t = k * h;
      const double f = std::exp(-0.5 * t * t) / std::sqrt(2.0 * M_PI) * ehsa::detect::normal_cdf(t - a);
      p += (k == 0 || k == steps ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0)) * f;
    }
    p *= h / 3.0;
    const double sd = std::sqrt(n * p * (1.0 - p));
    EXPECT_NEAR(wrong, n * p, 4.0 * sd) << "a = " << a;
  }
}

// A deviation no row explains (two faults at once) leaves a large residual: flagged.
TEST(Isolation, ADeviationNoSignatureExplainsIsFlagged) {
  IsolationConfig c = three_faults();
  c.unexplained_chi2 = 16.27;  // chi-square, 2 degrees of freedom, p = 3e-4
  double z[3];
  for (int m = 0; m < 3; ++m) z[m] = 5.0 * c.signature[1][m] + 5.0 * c.signature[3][m];
  IsolationResult r;
  ASSERT_EQ(isolate(c, z, r), Status::kOk);
  EXPECT_TRUE(r.unexplained);
  for (int m = 0; m < 3; ++m) z[m] = 5.0 * c.signature[3][m];
  ASSERT_EQ(isolate(c, z, r), Status::kOk);
  EXPECT_FALSE(r.unexplained);
}

TEST(Isolation, PriorsShiftTheDecisionAsBayesSays) {
  // One feature, two faults with the same direction and size per unit: only the prior decides,
  // and the posterior equals the prior ratio exactly.
  IsolationConfig c;
  c.feature_count = 1;
  c.hypothesis_count = 2;
  c.signature[0][0] = c.signature[1][0] = 1.0;
  c.prior[0] = 1.0;
  c.prior[1] = 3.0;
  const double z[1] = {4.0};
  IsolationResult r;
  ASSERT_EQ(isolate(c, z, r), Status::kOk);
  EXPECT_EQ(r.best, 1u);
  EXPECT_NEAR(r.posterior[1], 0.75, 1e-15);
}

TEST(Isolation, RefusesBadConfigurationsAndInputsAndLeavesTheResult) {
  const double z[3] = {1, 2, 3};
  IsolationResult r;
  r.best = 7;
  IsolationConfig c = three_faults();
  c.feature_count = 0;
  EXPECT_EQ(isolate(c, z, r), Status::kInvalidArgument);
  c = three_faults();
  c.hypothesis_count = ehsa::detect::kMaxIsolationHypotheses + 1;
  EXPECT_EQ(isolate(c, z, r), Status::kCapacityExceeded);
  c = three_faults();
  c.prior[2] = 0.0;
  EXPECT_EQ(isolate(c, z, r), Status::kInvalidArgument);
  c = three_faults();
  c.signature[1][1] = std::nan("");
  EXPECT_EQ(isolate(c, z, r), Status::kNotFinite);
  c = three_faults();
  c.noise_sd = 0.0;
  EXPECT_EQ(isolate(c, z, r), Status::kInvalidArgument);
  c = three_faults();
  const double bad[3] = {1.0, HUGE_VAL, 0.0};
  EXPECT_EQ(isolate(c, bad, r), Status::kNotFinite);
  const double nan_z[3] = {std::nan(""), 0.0, 0.0};
  EXPECT_EQ(isolate(c, nan_z, r), Status::kNotFinite);
  EXPECT_EQ(isolate(c, nullptr, r), Status::kInvalidArgument);
  EXPECT_EQ(r.best, 7u);  // never written on refusal
}

TEST(Isolation, AllocatesNothingAndGivesTheSameBitsTwice) {
  const IsolationConfig c = three_faults();
  ehsa::core::Rng rng(5, 1);
  double z[3] = {0.3, 2.0, 0.4};
  IsolationResult a, b;
  ASSERT_TRUE(ehsa::test::alloc_counter_self_test());
  ehsa::test::AllocScope scope;
  for (int k = 0; k < 10000; ++k) {
    for (double& v : z) v += 0.01 * rng.normal();
    (void)isolate(c, z, a);
  }
  EXPECT_EQ(scope.stop().allocations, 0u);
  ASSERT_EQ(isolate(c, z, b), Status::kOk);
  EXPECT_EQ(std::memcmp(&a.posterior, &b.posterior, sizeof a.posterior), 0);
}

}  // namespace
