// Reproducer of a fuzz finding (fuzz_engine_step, first run): HealthReport::rul_beyond_horizon,
// documented as a probability, comes out above 1 by 1-3 ulp. It is the sum of the normalised
// particle weights still alive at the horizon (particle_filter.hpp, continue_prediction:
// `beyond += alive_mass_[i]`), and a sum of n weights that add up to 1 can round above 1.
// Found with 32 particles; reproduced here through the public API on the synthetic history
// (seed 2, 32 particles: 1 + 2.2e-16 at 270 h). Proposed fix (src/engine/phm_engine.cpp,
// where the report is published): report the beyond-horizon share of the total mass,
//   report_.rul_beyond_horizon = r.mass_beyond_horizon / (r.mass_within_horizon + r.mass_beyond_horizon);
// which is <= 1 exactly (fl(x + y) >= x for y >= 0, and x / fl(x + y) <= 1 rounds to <= 1)
// and is the same normalisation the quantiles already use (rul_summary.cpp: targets * total).
// This test fails until that is fixed; it is not part of the fuzz label (.ci/fuzz).
#include <gtest/gtest.h>

#include <memory>

#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/eval/synthetic_history.hpp"

TEST(RulBeyondHorizonTest, IsAProbabilityWithFewParticles) {
  auto e = std::make_unique<ehsa::engine::PhmEngine>();
  ehsa::engine::EngineConfig c = ehsa::eval::synthetic_engine_config(2);
  c.filter.particle_count = 32;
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
    if (!r.rul_valid) continue;
    ++predictions;
    // No tolerance: a probability must not exceed 1 at all.
    ASSERT_LE(r.rul_beyond_horizon, 1.0) << "at " << p.usage_h << " h";
    ASSERT_GE(r.rul_beyond_horizon, 0.0) << "at " << p.usage_h << " h";
  }
  EXPECT_GT(predictions, 0) << "no prediction: the test would prove nothing";
}
