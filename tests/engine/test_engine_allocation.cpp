// Zero heap allocation after init: >= 10^4 engine steps including BIT feature extraction, the
// input checks (range, jump, stuck-at, gap, a tainted run), particle-filter updates and
// complete RUL predictions, under a global operator new / malloc
// counter and Eigen's run-time malloc guard.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "alloc_counter.hpp"
#include "engine_fixtures.hpp"

using ehsa::core::SensorFrame;
using ehsa::core::Status;
namespace eng = ehsa::engine;

TEST(PhmEngineAllocationTest, StepsUpdatesAndPredictionsAllocateNothing) {
  ehsa::eval::SyntheticHistoryConfig hc;
  hc.seed = 5;
  const auto history = ehsa::eval::make_synthetic_history(hc);
  // Frames for BIT runs, prepared before the counter is armed.
  std::vector<SensorFrame> frames;
  ehsa::core::Rng rng(6);
  std::uint64_t t = 0;
  for (std::uint16_t b = 1; b <= 6; ++b) {
    for (int i = 0; i < 2000; ++i) {
      SensorFrame f = ehsa::test::ehsa_frame();
      f.time_us = (t += 1000);
      f.phase = ehsa::core::Phase::kBit;
      f.window_id = b;
      f.usage_h = b;
      f.value[ehsa::core::kChSpool] = 40e-6 * std::sin(0.003 * i);
      f.value[ehsa::core::kChDp] = 2e11 * f.value[ehsa::core::kChSpool] + 1e4 * rng.normal();
      frames.push_back(f);
    }
  }
  // A 7th run through every input check: out-of-range, spike, stuck dP, NaN, a time gap
  // (tainted, no feature), then a clean 8th run.
  for (std::uint16_t b = 7; b <= 8; ++b) {
    for (int i = 0; i < 2000; ++i) {
      SensorFrame f = ehsa::test::ehsa_frame();
      f.time_us = (t += (b == 7 && i == 1500) ? 30000 : 1000);
      f.phase = ehsa::core::Phase::kBit;
      f.window_id = b;
      f.usage_h = b;
      f.value[ehsa::core::kChSpool] = 40e-6 * std::sin(0.003 * i);
      f.value[ehsa::core::kChDp] = 2e11 * f.value[ehsa::core::kChSpool] + 1e4 * rng.normal();
      if (b == 7 && i == 100) f.value[ehsa::core::kChDp] = 1e9;                          // out of range
      if (b == 7 && i == 200) f.value[ehsa::core::kChSpool] += 3e-4;                      // spike
      if (b == 7 && i > 300 && i < 400) f.value[ehsa::core::kChDp] = frames.back().value[ehsa::core::kChDp];  // stuck
      if (b == 7 && i == 500) f.value[ehsa::core::kChPos] = std::numeric_limits<double>::quiet_NaN();
      frames.push_back(f);
    }
  }
  auto engine = std::make_unique<eng::PhmEngine>();
  // The BIT frames below give dP = 2e11 x_s; fitted as dP on x_s their feature is 2e11, the
  // synthetic history's healthy level, so both kinds of feature form one consistent history.
  auto config = ehsa::test::synthetic_engine_config();
  config.chains[0].pressure_gain.gain.regression = ehsa::features::GainRegression::kPressureOnSpool;
  ASSERT_EQ(engine->init(config), Status::kOk);
  eng::HealthReport r;

  std::size_t steps = 0, pf_updates = 0, predictions = 0;
  ehsa::test::AllocScope scope;
  Eigen::internal::set_is_malloc_allowed(false);
  for (const auto& f : frames) {
    (void)engine->step(f, r);
    ++steps;
  }
  for (const auto& p : history) {
    (void)engine->step_feature(p.usage_h + 10.0, p.feature, r);
    ++steps;
    while (r.status & eng::kHealthPredictionPending) {
      (void)engine->continue_prediction(r);
      ++steps;
    }
    if (r.chains[0].prognosis_active) ++pf_updates;
    if (r.chains[0].rul_valid) ++predictions;
  }
  Eigen::internal::set_is_malloc_allowed(true);
  const auto stats = scope.stop();
  EXPECT_EQ(stats.allocations, 0u) << stats.bytes << " bytes";
  EXPECT_GE(steps, 10000u);
  EXPECT_GE(engine->filter().update_count(), 20u);  // the PF really ran
  EXPECT_GE(predictions, 20u);
  // The input checks really ran (and their tainted run really yielded nothing).
  EXPECT_GE(r.rejected_range, 1u);
  EXPECT_GE(r.rejected_jump, 1u);
  EXPECT_GE(r.rejected_stuck, 1u);
  EXPECT_GE(r.rejected_non_finite, 1u);
  EXPECT_EQ(r.bits_tainted, 1u);
  (void)pf_updates;
}
