#include <gtest/gtest.h>

#include <cmath>

#include "ehsa/prognosis/hazard_zone.hpp"

namespace ehsa::prognosis {
namespace {

using core::Status;

TEST(HazardZoneTest, UniformThresholdIsLinearBetweenBounds) {
  HazardZone h;
  ASSERT_EQ(h.set_uniform(0.8, 1.2), Status::kOk);
  EXPECT_EQ(h.probability(0.7), 0.0);
  EXPECT_NEAR(h.probability(0.9), 0.25, 1e-15);
  EXPECT_NEAR(h.probability(1.0), 0.5, 1e-15);
  EXPECT_EQ(h.probability(1.2), 1.0);
  EXPECT_EQ(h.probability(5.0), 1.0);
}

TEST(HazardZoneTest, CrispThresholdIsAStep) {
  HazardZone h;
  ASSERT_EQ(h.set_uniform(1.0, 1.0), Status::kOk);
  EXPECT_EQ(h.probability(std::nextafter(1.0, 0.0)), 0.0);
  EXPECT_EQ(h.probability(1.0), 1.0);
}

TEST(HazardZoneTest, TruncatedNormalMatchesClosedFormWithinInterpolationBound) {
  const double mean = 1.0, sd = 0.1, lo = 0.8, hi = 1.3;
  HazardZone h;
  ASSERT_EQ(h.set_truncated_normal(mean, sd, lo, hi), Status::kOk);
  auto phi_cdf = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  const double z = phi_cdf((hi - mean) / sd) - phi_cdf((lo - mean) / sd);
  // Linear interpolation error bound documented in the header, plus rounding.
  const double step = (hi - lo) / static_cast<double>(HazardZone::kTableIntervals);
  const double bound = step * step / 8.0 * 0.24197072451914337 / (sd * sd * z) + 1e-14;
  double worst = 0.0;
  for (int j = 0; j <= 1000; ++j) {
    const double x = lo + (hi - lo) * j / 1000.0;
    const double exact = (phi_cdf((x - mean) / sd) - phi_cdf((lo - mean) / sd)) / z;
    worst = std::fmax(worst, std::fabs(h.probability(x) - exact));
  }
  EXPECT_LE(worst, bound);
  EXPECT_GT(worst, 0.0);  // it is an interpolation, not a tautology
}

TEST(HazardZoneTest, NotANumberCountsAsInTheHazardZone) {
  HazardZone h;
  ASSERT_EQ(h.set_uniform(0.0, 1.0), Status::kOk);
  EXPECT_EQ(h.probability(std::nan("")), 1.0);
}

TEST(HazardZoneTest, RejectsInvalidBounds) {
  HazardZone h;
  EXPECT_EQ(h.set_uniform(1.0, 0.5), Status::kInvalidArgument);
  EXPECT_EQ(h.set_uniform(std::nan(""), 1.0), Status::kNotFinite);
  EXPECT_EQ(h.set_truncated_normal(1.0, 0.0, 0.5, 1.5), Status::kInvalidArgument);
  EXPECT_EQ(h.set_truncated_normal(1.0, 0.1, 1.5, 1.5), Status::kInvalidArgument);
  EXPECT_FALSE(h.configured());
}

}  // namespace
}  // namespace ehsa::prognosis
