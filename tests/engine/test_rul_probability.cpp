// Regression test for a fuzz finding (tests/fuzz, fuzz_engine_step): HealthReport::rul_beyond_horizon,
// documented as a probability, came out 1-3 ulp above 1 with few particles (a sum of normalised
// weights). Fixed in src/engine/phm_engine.cpp by normalising with the total mass.
#include <gtest/gtest.h>

#include <memory>

#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/eval/synthetic_history.hpp"

TEST(RulBeyondHorizonTest, IsAProbabilityWithFewParticles) {
  auto e = std::make_unique<ehsa::engine::PhmEngine>();
  ehsa::engine::EngineConfig c = ehsa::eval::synthetic_engine_config(2);
  c.chains[0].filter.particle_count = 32;
  ASSERT_EQ(e->init(c), ehsa::core::Status::kOk);
  ehsa::eval::SyntheticHistoryConfig hc;
  hc.seed = 2;
  ehsa::engine::HealthReport r;
  int predictions = 0;
  for (const auto& p : ehsa::eval::make_synthetic_history(hc)) {
    (void)e->step_feature(p.usage_h, p.feature, r);
    for (int i = 0; i < 10000 && (r.status & ehsa::engine::kHealthPredictionPending); ++i) {
      (void)e->continue_prediction(r);
    }
    if (!r.chains[0].rul_valid) continue;
    ++predictions;
    // No tolerance: a probability must not exceed 1 at all.
    ASSERT_LE(r.chains[0].rul_beyond_horizon, 1.0) << "at " << p.usage_h << " h";
    ASSERT_GE(r.chains[0].rul_beyond_horizon, 0.0) << "at " << p.usage_h << " h";
  }
  EXPECT_GT(predictions, 0) << "no prediction: the test would prove nothing";
}
