// Allocation proof for the onboard prognoser: 10^4 updates (every resampling scheme and both
// policies, adaptation on) plus complete and split predictions (Predictor) inside an AllocScope
// make zero heap allocations. The filter and the predictor live in static storage, like on the
// target. (No Eigen is used
// by ehsa::prognosis, so EIGEN_RUNTIME_NO_MALLOC has nothing to guard here.)
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "ehsa/prognosis/growth_model.hpp"
#include "ehsa/prognosis/particle_filter.hpp"
#include "ehsa/prognosis/predictor.hpp"
#include "synthetic.hpp"

namespace ehsa::prognosis {
namespace {

using core::Status;

ParticleFilter<GrowthModel, 1000> g_filter;
Predictor<GrowthModel, 1000, 512> g_predictor;

TEST(ParticleFilterAllocTest, UpdatesAndPredictionMakeNoHeapAllocation) {
  const test::Synthetic syn;
  GrowthModel model;
  ASSERT_EQ(model.configure(test::synthetic_model_config(syn)), Status::kOk);
  PredictionConfig pc;
  ASSERT_EQ(pc.hazard.set_truncated_normal(1.0, 0.05, 0.9, 1.1), Status::kOk);
  pc.dt = syn.dt;
  pc.horizon_steps = 512;
  pc.summary.histogram_bin_width = 5.0;
  pc.summary.histogram_bins = 64;

  const ResamplingScheme schemes[] = {ResamplingScheme::kSystematic, ResamplingScheme::kStratified,
                                      ResamplingScheme::kResidual, ResamplingScheme::kMultinomial};
  std::size_t updates = 0, failures = 0;
  Status predicted = Status::kOk, split = Status::kBudgetExhausted;
  ehsa::test::AllocScope scope;
  for (std::size_t s = 0; s < 4; ++s) {
    FilterConfig fc;
    fc.particle_count = 1000;
    fc.scheme = schemes[s];
    fc.policy = (s % 2 == 0) ? ResamplingPolicy::kEveryStep : ResamplingPolicy::kWhenEssBelow;
    fc.adaptation.enabled = true;
    fc.seed = s + 1;
    if (g_filter.init(model, fc) != Status::kOk) ++failures;
    core::Rng noise(s + 100);
    for (std::size_t k = 1; k <= 2500; ++k) {
      // Cycle through the synthetic life so the measurements stay in range.
      const double y = syn.truth(k % 180) + noise.normal(0.0, syn.sigma);
      if (g_filter.update(y, syn.dt) != Status::kOk) ++failures;
      ++updates;
    }
  }
  predicted = g_predictor.predict(g_filter, pc);
  if (g_predictor.start(g_filter, pc) != Status::kOk) ++failures;
  while (split == Status::kBudgetExhausted) split = g_predictor.continue_prediction(777);
  const ehsa::test::AllocStats stats = scope.stop();

  EXPECT_EQ(stats.allocations, 0u) << stats.bytes << " bytes";
  EXPECT_EQ(updates, 10000u);
  EXPECT_EQ(failures, 0u);
  EXPECT_EQ(predicted, Status::kOk);
  EXPECT_EQ(split, Status::kOk);
  EXPECT_TRUE(g_predictor.done());
  EXPECT_NEAR(g_predictor.rul().mass_within_horizon + g_predictor.rul().mass_beyond_horizon, 1.0,
              1e-12);
}

}  // namespace
}  // namespace ehsa::prognosis
