// Loop statistics: nearest-rank percentiles against hand-computed ranks, jitter relative to the
// nominal period, exact maxima beyond the sample capacity.
#include "ehsa/hil/loop_stats.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "alloc_counter.hpp"

namespace {

using ehsa::hil::LoopStats;

TEST(LoopStatsTest, NearestRankPercentilesOfOneToHundred) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);  // unsorted on purpose
  const auto p = ehsa::hil::summarize(v);
  // Nearest rank: p50 is the 50th smallest (ceil(0.5 * 100)), p99 the 99th.
  EXPECT_EQ(p.p50, 50.0);
  EXPECT_EQ(p.p99, 99.0);
  EXPECT_EQ(p.max, 100.0);
  EXPECT_EQ(p.min, 1.0);
  EXPECT_EQ(p.mean, 50.5);
  EXPECT_EQ(p.count, 100u);
}

TEST(LoopStatsTest, PercentileOfASingleSampleIsThatSample) {
  const auto p = ehsa::hil::summarize({7.0});
  EXPECT_EQ(p.p50, 7.0);
  EXPECT_EQ(p.p99, 7.0);
  EXPECT_EQ(ehsa::hil::summarize({}).count, 0u);
}

TEST(LoopStatsTest, JitterIsThePeriodMinusTheNominal) {
  LoopStats s(16, 1e-3);
  s.record(0.0, 1e-6);  // first iteration: no period
  const double periods[] = {1.0e-3, 1.5e-3, 0.5e-3, 1.0e-3};
  for (double p : periods) s.record(p, 2e-6);
  const auto j = s.jitter();
  EXPECT_EQ(j.count, 4u);
  // Binary64 subtraction of values near 1e-3: exact to a few ulp of 1e-3 (1e-18).
  EXPECT_NEAR(j.max, 0.5e-3, 1e-18);
  EXPECT_NEAR(j.min, -0.5e-3, 1e-18);
  EXPECT_NEAR(j.p50, 0.0, 1e-18);
  EXPECT_EQ(s.step().count, 5u);
  EXPECT_EQ(s.step().max, 2e-6);
  EXPECT_EQ(s.iterations(), 5u);
}

TEST(LoopStatsTest, KeepsExactMaximaBeyondTheCapacity) {
  LoopStats s(3, 1e-3);
  for (int i = 0; i < 10; ++i) s.record(1e-3, 1e-6);
  s.record(9e-3, 5e-3);  // beyond the capacity
  EXPECT_EQ(s.period().count, 3u);
  EXPECT_EQ(s.period().max, 9e-3);
  EXPECT_EQ(s.step().max, 5e-3);
  EXPECT_EQ(s.iterations(), 11u);
}

TEST(LoopStatsTest, RecordingWithinTheReservedCapacityAllocatesNothing) {
  LoopStats s(10000, 1e-3);
  ehsa::test::AllocScope scope;
  for (int i = 0; i < 20000; ++i) s.record(1e-3, 1e-6);  // half of them beyond the capacity
  const auto stats = scope.stop();
  EXPECT_EQ(stats.allocations, 0u);
  EXPECT_EQ(s.iterations(), 20000u);
}

}  // namespace
