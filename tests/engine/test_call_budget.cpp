// The prediction budget derived from a cycle budget per call (engine/call_budget.hpp): the
// closed form, the engine's use of it (the smaller of the two budgets, refusal when the filter
// updates alone exceed the cycle budget), and that slicing a prediction by the derived budget
// changes no result bit (the slice size only decides how many calls a prediction takes).
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "engine_fixtures.hpp"
#include "ehsa/engine/call_budget.hpp"

namespace {

using ehsa::core::Status;
using ehsa::engine::CallCostModel;
using ehsa::engine::derive_prediction_budget;
using ehsa::engine::HealthReport;
using ehsa::engine::PhmEngine;
using ehsa::engine::prediction_calls;

constexpr CallCostModel kModel{10000, 200, 100};

TEST(CallBudget, ClosedForm) {
  // A predicting call: (300000 - 10000) / 100 = 2900 particle-steps.
  EXPECT_EQ(derive_prediction_budget(300000, kModel, 1000), 2900u);
  // Floor, not round: 1 cycle short of the next step.
  EXPECT_EQ(derive_prediction_budget(300099, kModel, 1000), 2900u);
  EXPECT_EQ(derive_prediction_budget(300100, kModel, 1000), 2901u);
  // The updating call must fit too: 10 000 + 200 x N <= the call's cycles.
  EXPECT_EQ(derive_prediction_budget(210000, kModel, 1000), 2000u);  // exactly fits
  EXPECT_EQ(derive_prediction_budget(209999, kModel, 1000), 0u);     // one cycle short: refused
  // Two chains of 1000 that may update in the same call: 10 000 + 400 000 cycles.
  EXPECT_EQ(derive_prediction_budget(300000, kModel, 2000), 0u);
  EXPECT_EQ(derive_prediction_budget(410000, kModel, 2000), 4000u);
  // A cost model without a per-step cost: refused.
  EXPECT_EQ(derive_prediction_budget(300000, CallCostModel{10000, 200, 0}, 1000), 0u);
  // Calls to finish a prediction: ceil(N (K + 1) / budget), steps k = 0 .. K.
  EXPECT_EQ(prediction_calls(1000, 400, 900), 446u);
  EXPECT_EQ(prediction_calls(1000, 399, 1000), 400u);
  EXPECT_EQ(prediction_calls(1000, 400, 0), 0u);
}

TEST(CallBudget, EngineUsesTheSmallerBudget) {
  auto e = std::make_unique<PhmEngine>();
  ehsa::engine::EngineConfig c = ehsa::test::synthetic_engine_config(7);
  ASSERT_EQ(c.chains[0].filter.particle_count, 1000u);
  // The reference configuration's own: the M7 cost model at 600 000 cycles per call.
  ASSERT_EQ(e->init(c), Status::kOk);
  EXPECT_EQ(e->prediction_budget_in_use(), (600000u - 9000u) / 390u);
  c.call_cycle_budget = 0;
  ASSERT_EQ(e->init(c), Status::kOk);
  EXPECT_EQ(e->prediction_budget_in_use(), c.prediction_budget);  // no cycle budget: as given
  c.call_cycle_budget = 300000;
  c.call_cost = kModel;
  ASSERT_EQ(e->init(c), Status::kOk);
  EXPECT_EQ(e->prediction_budget_in_use(), 2900u);
  c.prediction_budget = 500;  // the explicit budget is still a cap
  ASSERT_EQ(e->init(c), Status::kOk);
  EXPECT_EQ(e->prediction_budget_in_use(), 500u);
}

TEST(CallBudget, RefusesUpdatesThatDoNotFitAndKeepsTheOldConfiguration) {
  auto e = std::make_unique<PhmEngine>();
  ehsa::engine::EngineConfig c = ehsa::test::synthetic_engine_config(7);
  c.call_cycle_budget = 300000;
  c.call_cost = kModel;
  ASSERT_EQ(e->init(c), Status::kOk);
  ehsa::engine::EngineConfig bad = c;
  bad.call_cycle_budget = 200000;  // the update alone takes 10 000 + 200 000
  EXPECT_EQ(e->init(bad), Status::kInvalidArgument);
  EXPECT_EQ(e->prediction_budget_in_use(), 2900u);
  EXPECT_EQ(e->config().call_cycle_budget, 300000u);
}

// The synthetic history through two engines, one at 20 000 particle-steps per call without a
// cycle budget and one under it (2900 per call, none in a call that updated the filter): every
// report after each prediction has run to completion is bit-identical, no call exceeds the
// derived budget, a call that updated the filter predicted nothing, and a prediction takes no
// more calls than prediction_calls() says.
TEST(CallBudget, DerivedSlicesChangeNoResultBit) {
  ehsa::engine::EngineConfig wide = ehsa::test::synthetic_engine_config(7);
  wide.call_cycle_budget = 0;
  wide.prediction_budget = 20000;
  ehsa::engine::EngineConfig narrow = wide;
  narrow.call_cycle_budget = 300000;
  narrow.call_cost = kModel;
  auto a = std::make_unique<PhmEngine>();
  auto b = std::make_unique<PhmEngine>();
  ASSERT_EQ(a->init(wide), Status::kOk);
  ASSERT_EQ(b->init(narrow), Status::kOk);
  const std::uint32_t budget = b->prediction_budget_in_use();
  ASSERT_EQ(budget, 2900u);
  const std::uint64_t max_calls = prediction_calls(narrow.chains[0].filter.particle_count,
                                                   narrow.chains[0].horizon_steps, budget);
  ehsa::eval::SyntheticHistoryConfig hc;
  hc.seed = 3;
  const std::vector<ehsa::eval::SyntheticPoint> history = ehsa::eval::make_synthetic_history(hc);
  HealthReport ra{}, rb{};
  int predictions = 0;
  for (const auto& pt : history) {
    ASSERT_EQ(a->step_feature(pt.usage_h, pt.feature, ra), Status::kOk);
    ehsa::test::finish_prediction(*a, ra);
    ASSERT_EQ(b->step_feature(pt.usage_h, pt.feature, rb), Status::kOk);
    if (rb.chains[0].feature_new && rb.chains[0].prognosis_active) {
      ASSERT_EQ(rb.prediction_steps, 0u);  // the updating call predicts nothing
    }
    ASSERT_LE(rb.prediction_steps, budget);
    std::uint64_t calls = rb.prediction_steps > 0 ? 1 : 0;
    while (rb.status & ehsa::engine::kHealthPredictionPending) {
      ASSERT_EQ(b->continue_prediction(rb), Status::kOk);
      ASSERT_LE(rb.prediction_steps, budget);
      ASSERT_LE(++calls, max_calls) << "at usage " << pt.usage_h;
    }
    // The per-call fields (feature_new, the pending bit) depend on which call finished the
    // prediction; the results may not.
    ASSERT_TRUE(ehsa::test::chain_results_bit_identical(ra.chains[0], rb.chains[0])) << "at usage " << pt.usage_h;
    if (rb.chains[0].rul_valid && rb.chains[0].rul_reference_usage_h == pt.usage_h) ++predictions;
  }
  EXPECT_GT(predictions, 10);  // the comparison covered prognosis, not only detection
}

}  // namespace
