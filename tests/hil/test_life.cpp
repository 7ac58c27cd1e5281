// The stand-in aircraft life: leakage schedule and failure time against the closed-form growth
// law, truth RUL, validation messages, and the frame stream of LifeSource.
#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/hil/life.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "ehsa/hil/settings.hpp"

namespace {

using ehsa::hil::LifeConfig;

// The built-in config/hil.yaml, bit.yaml and engine.yaml, cut short.
LifeConfig short_life() {
  LifeConfig c = ehsa::hil::load_life_config({});
  c.flights = 10;
  c.healthy_flights = 4;
  c.flight_h = 2.0;
  c.k1_healthy_m3_s_pa = 1e-14;
  c.k1_end_m3_s_pa = 1e-12;
  c.k1_failure_m3_s_pa = 1e-13;
  return c;
}

TEST(LifePlanTest, KeepsLeakageHealthyOverTheBaselineThenGrowsGeometrically) {
  const LifeConfig c = short_life();
  const auto plan = ehsa::hil::make_life(c);
  ASSERT_EQ(plan.size(), 10u);
  for (std::size_t i = 0; i <= 4; ++i) EXPECT_EQ(plan[i].k1_m3_s_pa, 1e-14) << i;
  // 100x over the 5 growth steps (flights 4 -> 9): ratio 100^(1/5) per flight; pow() is
  // faithfully rounded, so a few ulp (1e-15 relative) cover it.
  const double ratio = std::pow(100.0, 0.2);
  for (std::size_t i = 5; i < 10; ++i) {
    EXPECT_NEAR(plan[i].k1_m3_s_pa / plan[i - 1].k1_m3_s_pa, ratio, 1e-12) << i;
  }
  EXPECT_NEAR(plan.back().k1_m3_s_pa, 1e-12, 1e-12 * 1e-14);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(plan[i].usage_h, 2.0 * static_cast<double>(i + 1));  // post-flight BITs
    EXPECT_EQ(plan[i].index, i);
  }
}

TEST(LifePlanTest, FailureTimeIsWhereTheGrowthLawReachesTheFailureLeakage) {
  const LifeConfig c = short_life();
  // k1 = 1e-14 * 100^((i - 4) / 5) = 1e-13 at i = 4 + 2.5 = 6.5 -> usage 6.5 * 2 h = 13 h on
  // the flight-index clock; the BIT of flight i runs at (i + 1) * 2 h, so the truth RUL of
  // flight i is 13 + 2 - usage.
  EXPECT_NEAR(ehsa::hil::failure_usage_h(c), 13.0, 1e-12);
  const auto plan = ehsa::hil::make_life(c);
  for (const auto& f : plan) EXPECT_NEAR(f.true_rul_h, 15.0 - f.usage_h, 1e-12);
  // The first flight at or past failure leakage is the first with a non-positive truth RUL.
  for (const auto& f : plan) {
    EXPECT_EQ(f.true_rul_h <= 0.0, f.k1_m3_s_pa >= 1e-13) << f.index;
  }
}

TEST(LifePlanTest, ValidationNamesTheOffendingField) {
  auto expect_field = [](LifeConfig c, const char* field) {
    try {
      ehsa::hil::validate(c);
      FAIL() << "accepted a bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  LifeConfig c = short_life();
  c.flights = 1;
  expect_field(c, "life.flights");
  c = short_life();
  c.healthy_flights = 10;
  expect_field(c, "life.healthy_flights");
  c = short_life();
  c.idle_s = NAN;
  expect_field(c, "life.idle_s");
  c = short_life();
  c.k1_failure_m3_s_pa = 1e-14;
  expect_field(c, "life.k1_failure_m3_s_pa");
  c = short_life();
  c.k1_end_m3_s_pa = 1e-15;
  expect_field(c, "life.k1_end_m3_s_pa");
}

class LifeSourceTest : public ::testing::Test {
 protected:
  static LifeConfig tiny() {
    LifeConfig c = short_life();
    c.flights = 2;
    c.healthy_flights = 1;
    // A BIT cut short (the stream, not the feature, is under test): 50 + 40 + 30 = 120 ms.
    c.bit.approach_s = 0.05;
    c.bit.dwell_s = 0.0;
    c.bit.dp_levels_pa = {12e6, 8e6};
    c.bit.level_s = 0.02;
    c.bit.return_s = 0.03;
    c.idle_s = 0.01;
    return c;
  }
};

TEST_F(LifeSourceTest, StreamsEachFlightAsBitFramesThenIdleFramesWithItsUsageAndId) {
  ehsa::hil::LifeSource src(ehsa::plant::EhsaParams{}, tiny());
  ASSERT_EQ(src.frames_per_flight(), 130u);  // 120 BIT + 10 idle at 1 ms
  ehsa::core::SensorFrame f;
  std::uint64_t n = 0, prev_time = 0;
  while (src.next(f)) {
    const std::uint64_t flight = n / 130, in_flight = n % 130;
    EXPECT_EQ(f.phase, in_flight < 120 ? ehsa::core::Phase::kBit : ehsa::core::Phase::kIdle) << n;
    EXPECT_EQ(f.window_id, flight + 1) << n;
    EXPECT_EQ(f.usage_h, src.plan()[flight].usage_h) << n;
    if (n > 0) {
      EXPECT_GT(f.time_us, prev_time);  // one plant clock across flights
    }
    prev_time = f.time_us;
    ++n;
  }
  EXPECT_EQ(n, src.total_frames());
  EXPECT_EQ(&src.flight_at(4.0), &src.plan()[1]);
  EXPECT_EQ(&src.flight_at(1e9), &src.plan().back());
}

TEST_F(LifeSourceTest, IsBitReproducibleForASeedAndChangesWithIt) {
  auto first_dp = [](std::uint64_t seed) {
    LifeConfig c = tiny();
    c.seed = seed;
    ehsa::hil::LifeSource src(ehsa::plant::EhsaParams{}, c);
    ehsa::core::SensorFrame f;
    double sum = 0.0;
    while (src.next(f)) sum += f.value[ehsa::core::kChDp];
    return sum;
  };
  const double a = first_dp(3), b = first_dp(3), c = first_dp(4);
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
  EXPECT_NE(a, c);  // sensor noise is seeded
}

}  // namespace
