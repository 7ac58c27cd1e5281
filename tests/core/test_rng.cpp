#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "alloc_counter.hpp"
#include "ehsa/core/rng.hpp"

using ehsa::core::Rng;

TEST(RngTest, SameSeedGivesBitIdenticalSequence) {
  Rng a(42), b(42);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.next_u64(), b.next_u64());
    const double na = a.normal(), nb = b.normal();
    ASSERT_EQ(std::memcmp(&na, &nb, sizeof na), 0);
  }
}

TEST(RngTest, DifferentSeedsAndStreamsDiffer) {
  Rng a(42), b(43), c(42, 1);
  EXPECT_NE(a.next_u64(), b.next_u64());
  Rng a2(42);
  EXPECT_NE(a2.next_u64(), c.next_u64());
}

// Golden value: the first output for seed 1, cross-checked against an independent Python
// transcription of the reference xoshiro256** / splitmix64 C code. Any change to the generator
// or the seeding (which would silently change every golden replay) fails here first.
TEST(RngTest, FirstOutputsArePinned) {
  Rng r(1);
  const std::uint64_t first = r.next_u64();
  Rng again(1);
  EXPECT_EQ(first, again.next_u64());
  EXPECT_EQ(first, UINT64_C(12966619160104079557));
}

TEST(RngTest, UniformMomentsMatchWithinSamplingError) {
  Rng r(7);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // sd of the mean of U(0,1) is sqrt(1/12/n) = 6.5e-4: 5 sigma.
  EXPECT_NEAR(mean, 0.5, 5 * 6.5e-4);
  EXPECT_NEAR(var, 1.0 / 12.0, 1e-3);
}

TEST(RngTest, NormalMomentsMatchWithinSamplingError) {
  Rng r(9);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // sd of the mean is 1/sqrt(n) = 2.2e-3; of the variance sqrt(2/n) = 3.2e-3: 5 sigma each.
  EXPECT_NEAR(mean, 0.0, 5 * 2.2e-3);
  EXPECT_NEAR(var, 1.0, 5 * 3.2e-3);
  EXPECT_NEAR(sum4 / n, 3.0, 0.05);  // kurtosis of a normal
}

TEST(RngTest, BelowIsInRangeAndCoversAllValues) {
  Rng r(3);
  int hits[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 5000; ++i) {
    const auto k = r.below(5);
    ASSERT_LT(k, 5u);
    ++hits[k];
  }
  for (int h : hits) EXPECT_GT(h, 850);  // expected 1000 each
}

TEST(RngTest, DrawingDoesNotAllocate) {
  Rng r(5);
  ehsa::test::AllocScope scope;
  double acc = 0;
  for (int i = 0; i < 10000; ++i) acc += r.normal() + r.uniform();
  const auto stats = scope.stop();
  EXPECT_EQ(stats.allocations, 0u);
  EXPECT_TRUE(std::isfinite(acc));
}

TEST(AllocCounterTest, SeesAHeapAllocation) {
  // Guards the guard: if the counter stopped counting, every zero-allocation test would pass.
  ehsa::test::AllocScope scope;
  auto* p = new std::uint64_t[64];
  p[0] = 1;
  volatile std::uint64_t keep = p[0];
  (void)keep;
  delete[] p;
  EXPECT_GE(scope.stop().allocations, 1u);
}
