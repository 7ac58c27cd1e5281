// Predictor (include/ehsa/prognosis/predictor.hpp): the long-term failure prediction from a
// particle filter's posterior, in slices. A split prediction is bit-identical to an unsplit one
// and reports the (particle, step) pairs it visited; the random stream is keyed to the filter's
// update count, so a prediction started later from an unchanged filter (or after the shared
// predictor served another filter) gives the same bits; the filter may update while a split
// prediction is in progress; start() refuses what the header says it refuses.
// (The first-passage formula and the RUL statistics are in test_particle_filter.cpp.)
#include "ehsa/prognosis/predictor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ehsa/core/rng.hpp"
#include "ehsa/prognosis/growth_model.hpp"
#include "ehsa/prognosis/particle_filter.hpp"
#include "synthetic.hpp"

namespace ehsa::prognosis {
namespace {

using core::Status;
using State = GrowthModel::State;
using Filter = ParticleFilter<GrowthModel, 1000>;
using GrowthPredictor = Predictor<GrowthModel, 1000, 512>;

// A filter of the synthetic case after `updates` updates (measurement noise seed 1234).
std::unique_ptr<Filter> synthetic_filter(std::uint64_t seed, std::size_t updates,
                                         std::size_t particles = 500) {
  const test::Synthetic syn;
  auto pf = std::make_unique<Filter>();
  GrowthModel model;
  EXPECT_EQ(model.configure(test::synthetic_model_config(syn)), Status::kOk);
  FilterConfig fc;
  fc.particle_count = particles;
  fc.seed = seed;
  EXPECT_EQ(pf->init(model, fc), Status::kOk);
  core::Rng noise(1234);
  for (std::size_t k = 1; k <= updates; ++k)
    EXPECT_EQ(pf->update(syn.truth(k) + noise.normal(0.0, syn.sigma), syn.dt), Status::kOk);
  return pf;
}

PredictionConfig synthetic_prediction(std::size_t horizon = 400) {
  const test::Synthetic syn;
  PredictionConfig pc;
  EXPECT_EQ(pc.hazard.set_uniform(syn.threshold, syn.threshold), Status::kOk);
  pc.dt = syn.dt;
  pc.horizon_steps = horizon;
  pc.summary.histogram_bin_width = 5.0;
  pc.summary.histogram_bins = 32;
  return pc;
}

// Field-by-field bit comparison of two RUL summaries (the struct has no padding today, but
// memcmp of a struct would silently compare padding if it ever had some).
void expect_same_summary(const RulSummary& a, const RulSummary& b, const std::string& what) {
  const auto bits = [](double v) {
    std::uint64_t u = 0;
    std::memcpy(&u, &v, sizeof u);
    return u;
  };
  EXPECT_EQ(bits(a.mean), bits(b.mean)) << what;
  EXPECT_EQ(bits(a.median), bits(b.median)) << what;
  EXPECT_EQ(bits(a.interval_lower), bits(b.interval_lower)) << what;
  EXPECT_EQ(bits(a.interval_upper), bits(b.interval_upper)) << what;
  EXPECT_EQ(bits(a.mass_beyond_horizon), bits(b.mass_beyond_horizon)) << what;
  EXPECT_EQ(bits(a.mass_within_horizon), bits(b.mass_within_horizon)) << what;
  EXPECT_EQ(bits(a.horizon), bits(b.horizon)) << what;
  EXPECT_EQ(bits(a.histogram_bin_width), bits(b.histogram_bin_width)) << what;
  EXPECT_EQ(a.histogram_bins, b.histogram_bins) << what;
  for (std::size_t i = 0; i < RulSummary::kMaxHistogramBins; ++i)
    EXPECT_EQ(bits(a.histogram[i]), bits(b.histogram[i])) << what << " bin " << i;
  EXPECT_EQ(bits(a.histogram_overflow), bits(b.histogram_overflow)) << what;
}

void expect_same_prediction(const GrowthPredictor& a, const GrowthPredictor& b,
                            const std::string& what) {
  ASSERT_TRUE(a.done()) << what;
  ASSERT_TRUE(b.done()) << what;
  ASSERT_EQ(a.pmf_size(), b.pmf_size()) << what;
  EXPECT_EQ(std::memcmp(a.pmf_data(), b.pmf_data(), a.pmf_size() * sizeof(double)), 0) << what;
  expect_same_summary(a.rul(), b.rul(), what);
}

// Runs a started prediction to the end in slices of budget(call index); checks `used` on every
// call and returns the total of the pairs visited.
template <typename BudgetFn>
std::size_t run_split(GrowthPredictor& p, BudgetFn budget_of, std::size_t* calls_out = nullptr) {
  std::size_t total = 0, calls = 0;
  Status s = Status::kBudgetExhausted;
  while (s == Status::kBudgetExhausted) {
    const std::size_t budget = budget_of(calls);
    std::size_t used = 12345678;
    s = p.continue_prediction(budget, &used);
    ++calls;
    EXPECT_LE(used, budget) << "call " << calls;
    // A slice that did not finish the prediction spent its whole budget.
    if (s == Status::kBudgetExhausted) {
      EXPECT_EQ(used, budget) << "call " << calls;
    }
    if (s == Status::kOk) {
      EXPECT_GT(used, 0u) << "call " << calls;
    }
    EXPECT_EQ(p.active(), s == Status::kBudgetExhausted);
    EXPECT_EQ(p.done(), s == Status::kOk);
    total += used;
    if (calls > 10000000u) {
      ADD_FAILURE() << "prediction does not end";
      break;
    }
  }
  EXPECT_EQ(s, Status::kOk);
  if (calls_out != nullptr) *calls_out = calls;
  return total;
}

TEST(PredictorTest, SplitPredictionIsBitIdenticalToUnsplitAndReportsTheWorkDone) {
  const auto pf = synthetic_filter(3, 90);
  const PredictionConfig pc = synthetic_prediction();
  auto whole = std::make_unique<GrowthPredictor>();
  ASSERT_EQ(whole->start(*pf, pc), Status::kOk);
  std::size_t whole_used = 0;
  ASSERT_EQ(whole->continue_prediction(std::numeric_limits<std::size_t>::max(), &whole_used),
            Status::kOk);
  // Step 0 visits every particle with weight; later steps only the live ones (failed
  // particles are compacted out), until all have failed or the horizon is reached.
  const std::size_t n = pf->size();
  std::size_t weighted = 0;
  for (std::size_t i = 0; i < n; ++i) weighted += pf->weight(i) > 0.0 ? 1 : 0;
  ASSERT_GT(weighted, 0u);
  EXPECT_GT(whole_used, weighted);
  EXPECT_LT(whole_used, weighted * (pc.horizon_steps + 1));  // some fail within the horizon
  auto via_predict = std::make_unique<GrowthPredictor>();
  ASSERT_EQ(via_predict->predict(*pf, pc), Status::kOk);
  expect_same_prediction(*via_predict, *whole, "predict() vs start() + one slice");

  auto split = std::make_unique<GrowthPredictor>();
  // Constant budgets around the particle count (a slice ending exactly at, just before and
  // just after a step boundary) and far below it.
  for (std::size_t budget : {1u, 2u, 3u, 7u, 64u, 499u, 500u, 501u, 999u, 1000u, 1001u, 12345u}) {
    ASSERT_EQ(split->start(*pf, pc), Status::kOk);
    EXPECT_TRUE(split->active());
    EXPECT_FALSE(split->done());
    std::size_t calls = 0;
    const std::size_t total = run_split(*split, [budget](std::size_t) { return budget; }, &calls);
    EXPECT_EQ(total, whole_used) << budget;
    EXPECT_EQ(calls, (whole_used + budget - 1) / budget) << budget;
    expect_same_prediction(*split, *whole, "budget " + std::to_string(budget));
  }
  // Many small budgets of varying size (1 .. 40): no slice boundary is special.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    core::Rng r(seed);
    ASSERT_EQ(split->start(*pf, pc), Status::kOk);
    std::size_t calls = 0;
    const std::size_t total = run_split(
        *split, [&r](std::size_t) { return static_cast<std::size_t>(1 + r.below(40)); }, &calls);
    EXPECT_EQ(total, whole_used) << seed;
    EXPECT_GT(calls, whole_used / 40) << seed;
    expect_same_prediction(*split, *whole, "random budgets, seed " + std::to_string(seed));
  }
  // Once done: further calls report kOk and no work.
  std::size_t used = 99;
  EXPECT_EQ(split->continue_prediction(10, &used), Status::kOk);
  EXPECT_EQ(used, 0u);
  expect_same_prediction(*split, *whole, "after an extra call");
}

TEST(PredictorTest, SplitPredictionWhereEveryParticleFailsEarlyStopsAndCountsOnlyVisitedPairs) {
  // Noiseless linear particles with a crisp threshold fail at k = 2, 4, 6: the prediction ends
  // after step 6 (every particle failed), well before the horizon of 100.
  auto pf = std::make_unique<Filter>();
  GrowthModelConfig mc;
  mc.form = GrowthForm::kLinear;
  mc.measurement_sd = 0.1;
  GrowthModel model;
  ASSERT_EQ(model.configure(mc), Status::kOk);
  FilterConfig fc;
  fc.particle_count = 3;
  ASSERT_EQ(pf->init(model, fc), Status::kOk);
  const State xs[3] = {{0.0, 1.0}, {-1.0, 1.0}, {-2.0, 1.0}};
  const double lw[3] = {std::log(0.2), std::log(0.3), std::log(0.5)};
  ASSERT_EQ(pf->set_particles(xs, lw, 3), Status::kOk);
  PredictionConfig pc;
  ASSERT_EQ(pc.hazard.set_uniform(1.0, 1.0), Status::kOk);
  pc.dt = 0.5;
  pc.horizon_steps = 100;
  pc.summary.histogram_bin_width = 1.0;
  pc.summary.histogram_bins = 8;
  auto whole = std::make_unique<GrowthPredictor>();
  ASSERT_EQ(whole->start(*pf, pc), Status::kOk);
  std::size_t whole_used = 0;
  ASSERT_EQ(whole->continue_prediction(1000000, &whole_used), Status::kOk);
  // Live (particle, step) pairs: three particles at steps 0..2, two at 3..4 (the first
  // failed at step 2), one at 5..6.
  EXPECT_EQ(whole_used, 3u * 3u + 2u * 2u + 1u * 2u);
  EXPECT_NEAR(whole->pmf(2), 0.2, 1e-15);
  EXPECT_NEAR(whole->pmf(4), 0.3, 1e-15);
  EXPECT_NEAR(whole->pmf(6), 0.5, 1e-15);
  for (std::size_t k = 7; k < whole->pmf_size(); ++k) EXPECT_EQ(whole->pmf(k), 0.0) << k;
  EXPECT_EQ(whole->rul().mass_beyond_horizon, 0.0);
  auto split = std::make_unique<GrowthPredictor>();
  for (std::size_t budget : {1u, 2u, 3u, 4u, 5u, 20u, 21u, 22u}) {
    ASSERT_EQ(split->start(*pf, pc), Status::kOk);
    EXPECT_EQ(run_split(*split, [budget](std::size_t) { return budget; }), whole_used) << budget;
    expect_same_prediction(*split, *whole, "budget " + std::to_string(budget));
  }
}

TEST(PredictorTest, PredictionStartedLaterFromAnUnchangedFilterIsBitIdentical) {
  const auto pf = synthetic_filter(11, 70);
  const auto other = synthetic_filter(12, 40, 800);
  const PredictionConfig pc = synthetic_prediction();
  auto first = std::make_unique<GrowthPredictor>();
  ASSERT_EQ(first->predict(*pf, pc), Status::kOk);  // right after the 70th update

  // The shared predictor serves another filter, abandons a half-done prediction of this one,
  // runs one with another horizon, then comes back to this filter: same bits.
  auto shared = std::make_unique<GrowthPredictor>();
  ASSERT_EQ(shared->predict(*other, pc), Status::kOk);
  ASSERT_EQ(shared->start(*pf, pc), Status::kOk);
  ASSERT_EQ(shared->continue_prediction(1234), Status::kBudgetExhausted);
  shared->cancel();
  EXPECT_FALSE(shared->active());
  ASSERT_EQ(shared->predict(*pf, synthetic_prediction(37)), Status::kOk);
  ASSERT_EQ(shared->start(*other, pc), Status::kOk);
  ASSERT_EQ(shared->continue_prediction(777), Status::kBudgetExhausted);
  ASSERT_EQ(shared->predict(*pf, pc), Status::kOk);
  expect_same_prediction(*shared, *first, "later, shared predictor");
  // And again on the first predictor (its own previous result is not an input either).
  ASSERT_EQ(first->predict(*pf, pc), Status::kOk);
  expect_same_prediction(*shared, *first, "repeated");

  // A filter with the same seed and inputs that ran predictions between its updates: the
  // same particle set and the same prediction (predictions never touch the filter's stream).
  const test::Synthetic syn;
  auto twin = std::make_unique<Filter>();
  GrowthModel model;
  ASSERT_EQ(model.configure(test::synthetic_model_config(syn)), Status::kOk);
  FilterConfig fc;
  fc.particle_count = 500;
  fc.seed = 11;
  ASSERT_EQ(twin->init(model, fc), Status::kOk);
  core::Rng noise(1234);
  auto scratch = std::make_unique<GrowthPredictor>();
  for (std::size_t k = 1; k <= 70; ++k) {
    ASSERT_EQ(twin->update(syn.truth(k) + noise.normal(0.0, syn.sigma), syn.dt), Status::kOk);
    if (k % 9 == 0) {
      ASSERT_EQ(scratch->predict(*twin, synthetic_prediction(50)), Status::kOk);
    }
  }
  ASSERT_EQ(twin->update_count(), pf->update_count());
  for (std::size_t i = 0; i < pf->size(); ++i) {
    const State p = twin->particle(i), q = pf->particle(i);
    ASSERT_EQ(std::memcmp(&p, &q, sizeof(State)), 0) << i;
    ASSERT_EQ(twin->weight(i), pf->weight(i)) << i;
  }
  ASSERT_EQ(scratch->predict(*twin, pc), Status::kOk);
  expect_same_prediction(*scratch, *first, "twin filter");

  // The stream is keyed to the update count: the same particle set and weights (set_particles
  // keeps the update count) after 69 and after 70 updates draw other process noise.
  std::vector<State> xs(pf->size());
  std::vector<double> lw(pf->size());
  for (std::size_t i = 0; i < pf->size(); ++i) {
    xs[i] = pf->particle(i);
    lw[i] = pf->log_weight(i);
  }
  auto at69 = synthetic_filter(11, 69);
  auto at70 = synthetic_filter(11, 70);
  ASSERT_EQ(at69->set_particles(xs.data(), lw.data(), xs.size()), Status::kOk);
  ASSERT_EQ(at70->set_particles(xs.data(), lw.data(), xs.size()), Status::kOk);
  ASSERT_EQ(at69->update_count(), 69u);
  ASSERT_EQ(at70->update_count(), 70u);
  for (std::size_t i = 0; i < pf->size(); ++i) ASSERT_EQ(at69->weight(i), at70->weight(i));
  auto p69 = std::make_unique<GrowthPredictor>();
  auto p70 = std::make_unique<GrowthPredictor>();
  ASSERT_EQ(p69->predict(*at69, pc), Status::kOk);
  ASSERT_EQ(p70->predict(*at70, pc), Status::kOk);
  ASSERT_EQ(p69->pmf_size(), p70->pmf_size());
  EXPECT_NE(std::memcmp(p69->pmf_data(), p70->pmf_data(), p69->pmf_size() * sizeof(double)), 0);
  // ... and at70 predicts like the filter it was copied from when the weights came out the same.
  bool same_weights = true;
  for (std::size_t i = 0; i < pf->size(); ++i) same_weights &= at70->weight(i) == pf->weight(i);
  if (same_weights) {
    expect_same_prediction(*p70, *first, "copied particle set, same count");
  }
}

TEST(PredictorTest, FilterUpdatesDuringASplitPredictionDoNotChangeIt) {
  // The predictor copies the particles, weights and model at start(): the filter may go on
  // updating (adaptation on, so even the noise scale moves) between the slices.
  const test::Synthetic syn;
  auto pf = std::make_unique<Filter>();
  GrowthModel model;
  ASSERT_EQ(model.configure(test::synthetic_model_config(syn)), Status::kOk);
  FilterConfig fc;
  fc.particle_count = 400;
  fc.seed = 5;
  fc.adaptation.enabled = true;
  ASSERT_EQ(pf->init(model, fc), Status::kOk);
  core::Rng noise(77);
  std::size_t k = 1;
  for (; k <= 50; ++k)
    ASSERT_EQ(pf->update(syn.truth(k) + noise.normal(0.0, syn.sigma), syn.dt), Status::kOk);
  const PredictionConfig pc = synthetic_prediction();
  auto ref = std::make_unique<GrowthPredictor>();
  ASSERT_EQ(ref->predict(*pf, pc), Status::kOk);
  auto split = std::make_unique<GrowthPredictor>();
  ASSERT_EQ(split->start(*pf, pc), Status::kOk);
  const double scale_at_start = pf->noise_scale();
  Status s = Status::kBudgetExhausted;
  while (s == Status::kBudgetExhausted) {
    s = split->continue_prediction(997);
    // Measurements 3x the truth: large innovations, so the adaptation changes the scale.
    ASSERT_EQ(pf->update(3.0 * syn.truth(k % 60), syn.dt), Status::kOk);
    ++k;
  }
  ASSERT_EQ(s, Status::kOk);
  EXPECT_NE(pf->noise_scale(), scale_at_start);
  expect_same_prediction(*split, *ref, "updates between slices");
}

TEST(PredictorTest, StartRefusesAnUninitialisedFilterAndBadConfigs) {
  auto pf = std::make_unique<Filter>();
  auto p = std::make_unique<GrowthPredictor>();
  PredictionConfig good = synthetic_prediction(10);
  std::size_t used = 5;
  // Nothing started yet.
  EXPECT_EQ(p->continue_prediction(10, &used), Status::kNotReady);
  EXPECT_EQ(used, 0u);
  EXPECT_FALSE(p->active());
  EXPECT_FALSE(p->done());
  EXPECT_EQ(p->start(*pf, good), Status::kNotInitialized);
  EXPECT_EQ(p->predict(*pf, good), Status::kNotInitialized);
  EXPECT_FALSE(p->active());

  GrowthModel model;
  ASSERT_EQ(model.configure(test::synthetic_model_config(test::Synthetic{})), Status::kOk);
  FilterConfig fc;
  fc.particle_count = 20;
  ASSERT_EQ(pf->init(model, fc), Status::kOk);

  struct Case {
    const char* what;
    PredictionConfig config;
    Status expected;
  };
  std::vector<Case> cases;
  const auto with = [&](const char* what, Status expected, auto edit) {
    PredictionConfig c = good;
    edit(c);
    cases.push_back(Case{what, c, expected});
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  with("no hazard zone", Status::kInvalidArgument, [](PredictionConfig& c) { c.hazard = {}; });
  with("dt 0", Status::kInvalidArgument, [](PredictionConfig& c) { c.dt = 0.0; });
  with("dt negative", Status::kInvalidArgument, [](PredictionConfig& c) { c.dt = -0.5; });
  with("dt NaN", Status::kInvalidArgument, [&](PredictionConfig& c) { c.dt = nan; });
  with("dt inf", Status::kInvalidArgument, [&](PredictionConfig& c) { c.dt = inf; });
  with("horizon 0", Status::kInvalidArgument, [](PredictionConfig& c) { c.horizon_steps = 0; });
  with("horizon above capacity", Status::kCapacityExceeded, [](PredictionConfig& c) {
    c.horizon_steps = GrowthPredictor::kHorizonCapacity + 1;
  });
  with("histogram bins 0", Status::kInvalidArgument,
       [](PredictionConfig& c) { c.summary.histogram_bins = 0; });
  with("histogram bins above capacity", Status::kCapacityExceeded, [](PredictionConfig& c) {
    c.summary.histogram_bins = RulSummary::kMaxHistogramBins + 1;
  });
  with("bin width 0", Status::kInvalidArgument,
       [](PredictionConfig& c) { c.summary.histogram_bin_width = 0.0; });
  with("bin width NaN", Status::kNotFinite,
       [&](PredictionConfig& c) { c.summary.histogram_bin_width = nan; });
  with("interval quantiles reversed", Status::kInvalidArgument, [](PredictionConfig& c) {
    c.summary.interval_lower_quantile = 0.9;
    c.summary.interval_upper_quantile = 0.1;
  });
  with("interval quantile NaN", Status::kNotFinite,
       [&](PredictionConfig& c) { c.summary.interval_upper_quantile = nan; });

  // Refused before any prediction: nothing starts.
  for (const Case& c : cases) {
    EXPECT_EQ(p->start(*pf, c.config), c.expected) << c.what;
    EXPECT_EQ(p->predict(*pf, c.config), c.expected) << c.what;
    EXPECT_FALSE(p->active()) << c.what;
    EXPECT_FALSE(p->done()) << c.what;
    EXPECT_EQ(p->continue_prediction(10), Status::kNotReady) << c.what;
  }
  // The largest horizon is accepted.
  PredictionConfig longest = good;
  longest.horizon_steps = GrowthPredictor::kHorizonCapacity;
  ASSERT_EQ(p->predict(*pf, longest), Status::kOk);
  EXPECT_EQ(p->pmf_size(), GrowthPredictor::kHorizonCapacity + 1);

  // Refused after a completed prediction: the completed result is left as it was.
  ASSERT_EQ(p->predict(*pf, good), Status::kOk);
  auto copy = std::make_unique<GrowthPredictor>();
  ASSERT_EQ(copy->predict(*pf, good), Status::kOk);
  for (const Case& c : cases) {
    EXPECT_EQ(p->start(*pf, c.config), c.expected) << c.what;
    EXPECT_TRUE(p->done()) << c.what;
    EXPECT_FALSE(p->active()) << c.what;
    EXPECT_EQ(p->continue_prediction(10), Status::kOk) << c.what;
  }
  expect_same_prediction(*p, *copy, "after refused starts");
  EXPECT_EQ(p->dt(), good.dt);

  // A zero budget is refused while a prediction is in progress (and costs nothing).
  ASSERT_EQ(p->start(*pf, good), Status::kOk);
  used = 5;
  EXPECT_EQ(p->continue_prediction(0, &used), Status::kInvalidArgument);
  EXPECT_EQ(used, 0u);
  EXPECT_TRUE(p->active());
  p->cancel();
  EXPECT_FALSE(p->active());
  EXPECT_EQ(p->continue_prediction(10), Status::kNotReady);

  // A filter with more particles than the predictor's capacity.
  auto small = std::make_unique<Predictor<GrowthModel, 8, 16>>();
  EXPECT_EQ(small->start(*pf, good), Status::kCapacityExceeded);
  EXPECT_FALSE(small->active());
  FilterConfig fc8 = fc;
  fc8.particle_count = 8;
  ASSERT_EQ(pf->init(model, fc8), Status::kOk);
  EXPECT_EQ(small->predict(*pf, good), Status::kOk);
  PredictionConfig too_long = good;
  too_long.horizon_steps = 17;
  EXPECT_EQ(small->start(*pf, too_long), Status::kCapacityExceeded);
}

TEST(PredictorTest, ReportsItsSize) {
  constexpr std::size_t kPredictorBytes = sizeof(Predictor<GrowthModel, 1000, 512>);
  constexpr std::size_t kFilterBytes = sizeof(ParticleFilter<GrowthModel, 1000>);
  ::testing::Test::RecordProperty("sizeof_Predictor_GrowthModel_1000_512",
                                  std::to_string(kPredictorBytes));
  ::testing::Test::RecordProperty("sizeof_ParticleFilter_GrowthModel_1000",
                                  std::to_string(kFilterBytes));
  std::printf("sizeof(Predictor<GrowthModel, 1000, 512>) = %zu bytes\n", kPredictorBytes);
  std::printf("sizeof(ParticleFilter<GrowthModel, 1000>) = %zu bytes\n", kFilterBytes);
  // The particle copy, the alive masses and the pmf are the bulk of it.
  EXPECT_GE(kPredictorBytes, 1000 * (sizeof(State) + sizeof(double)) + 513 * sizeof(double));
  // Issue 15: one chain's filter and the (shared) predictor within 64 KiB at N = 1000 and a
  // 512-step horizon (95,360 B before: two particle buffers, a scratch array, 8-byte indices).
  std::printf("filter + predictor = %zu bytes (limit 65536)\n", kPredictorBytes + kFilterBytes);
  EXPECT_LE(kPredictorBytes + kFilterBytes, 65536u);
}

}  // namespace
}  // namespace ehsa::prognosis
