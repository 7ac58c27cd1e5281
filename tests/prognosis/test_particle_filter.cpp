// SIR particle filter: the weight-update traps of PHM.md, bad input, determinism, the
// first-passage prediction (Predictor, predictor.hpp) against an independent computation, and
// the synthetic exponential degradation scored with the Saxena alpha-lambda metric
// (ehsa::eval). The predictor's own contract (slicing, stream keying, errors) is in
// test_predictor.cpp.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ehsa/eval/prognostic_metrics.hpp"
#include "ehsa/prognosis/growth_model.hpp"
#include "ehsa/prognosis/particle_filter.hpp"
#include "ehsa/prognosis/predictor.hpp"
#include "synthetic.hpp"

namespace ehsa::prognosis {
namespace {

using core::Status;
using State = GrowthModel::State;
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// Test model whose log-likelihood is read from the particle: state = {x, code}; code 1 means
// "impossible" (-inf), otherwise log p = -1e4 - x * y, i.e. likelihoods around exp(-1e4) that
// underflow to exactly 0 in the linear domain.
struct TableModel {
  using State = std::array<double, 2>;
  static constexpr std::size_t kStateDim = 2;
  bool configured() const noexcept { return true; }
  State sample_initial(core::Rng& rng) const noexcept { return State{rng.uniform(), 0.0}; }
  State transition(const State& s, double, core::Rng&) const noexcept { return s; }
  double log_likelihood(const State& s, double y) const noexcept {
    return s[1] > 0.5 ? kNegInf : -1e4 - s[0] * y;
  }
  double predicted_measurement(const State& s) const noexcept { return s[0]; }
  double measurement_variance(double) const noexcept { return 1.0; }
  double indicator(const State& s) const noexcept { return s[0]; }
  core::Status set_noise_scale(double) noexcept { return core::Status::kOk; }
  double noise_scale() const noexcept { return 1.0; }
};

using GrowthFilter = ParticleFilter<GrowthModel, 2000>;
using GrowthPredictor = Predictor<GrowthModel, 2000, 512>;

GrowthModel make_model(const GrowthModelConfig& c) {
  GrowthModel m;
  EXPECT_EQ(m.configure(c), Status::kOk);
  return m;
}

// A noiseless linear model: x' = x + a dt exactly, so tests can compute trajectories by hand.
GrowthModelConfig noiseless_linear(double measurement_sd) {
  GrowthModelConfig c;
  c.form = GrowthForm::kLinear;
  c.measurement_sd = measurement_sd;
  return c;
}

class ParticleFilterTest : public ::testing::Test {
 protected:
  // Heap-held: the filter and the predictor hold every buffer inline (about 128 kB and
  // 55 kB at this capacity).
  std::unique_ptr<GrowthFilter> pf_ = std::make_unique<GrowthFilter>();
  std::unique_ptr<GrowthPredictor> pred_ = std::make_unique<GrowthPredictor>();
};

TEST_F(ParticleFilterTest, MultipliesWeightsWhenNotResampling) {
  const double r = 0.5;
  FilterConfig fc;
  fc.particle_count = 5;
  fc.policy = ResamplingPolicy::kWhenEssBelow;
  fc.ess_threshold = 0.0;  // never resample
  ASSERT_EQ(pf_->init(make_model(noiseless_linear(r)), fc), Status::kOk);
  const State xs[5] = {{0.0, 0.0}, {0.5, 0.0}, {1.0, 0.0}, {1.5, 0.0}, {2.0, 0.0}};
  const double w0[5] = {0.1, 0.2, 0.3, 0.25, 0.15};
  double lw0[5];
  for (int i = 0; i < 5; ++i) lw0[i] = std::log(w0[i]);
  ASSERT_EQ(pf_->set_particles(xs, lw0, 5), Status::kOk);

  const double y1 = 1.2, y2 = 0.8;
  ASSERT_EQ(pf_->update(y1, 1.0), Status::kOk);
  ASSERT_FALSE(pf_->resampled_last());
  ASSERT_EQ(pf_->update(y2, 1.0), Status::kOk);
  ASSERT_FALSE(pf_->resampled_last());

  // Independent: w_i ∝ w0_i L(y1 | x_i) L(y2 | x_i), normalised in the linear domain.
  double expected[5], total = 0.0, overwritten[5], total_ow = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double l1 = std::exp(-0.5 * std::pow((y1 - xs[i][0]) / r, 2));
    const double l2 = std::exp(-0.5 * std::pow((y2 - xs[i][0]) / r, 2));
    total += (expected[i] = w0[i] * l1 * l2);
    total_ow += (overwritten[i] = l2);
  }
  for (std::size_t i = 0; i < 5; ++i) {
    // Two updates of rounding in exp/log: 1e-13 relative is far below the differences
    // between the multiplied and the overwritten answers (> 1e-2).
    EXPECT_NEAR(pf_->weight(i), expected[i] / total, 1e-13) << i;
    EXPECT_GT(std::fabs(pf_->weight(i) - overwritten[i] / total_ow), 1e-3) << i;
    EXPECT_EQ(pf_->particle(i)[0], xs[i][0]);  // linear model with a = 0 and no noise
  }
}

TEST_F(ParticleFilterTest, ResamplesEveryStepByDefault) {
  FilterConfig fc;
  fc.particle_count = 100;
  GrowthModelConfig mc = noiseless_linear(0.1);
  mc.x0_sd = 1.0;
  ASSERT_EQ(pf_->init(make_model(mc), fc), Status::kOk);
  ASSERT_EQ(pf_->update(0.3, 1.0), Status::kOk);
  EXPECT_TRUE(pf_->resampled_last());
  for (std::size_t i = 0; i < 100; ++i) EXPECT_EQ(pf_->weight(i), 0.01);
  EXPECT_DOUBLE_EQ(pf_->ess(), 100.0);
}

TEST_F(ParticleFilterTest, ResamplesOnlyWhenEssFallsBelowThreshold) {
  FilterConfig fc;
  fc.particle_count = 4;
  fc.policy = ResamplingPolicy::kWhenEssBelow;
  fc.ess_threshold = 0.5;
  ASSERT_EQ(pf_->init(make_model(noiseless_linear(1.0)), fc), Status::kOk);
  const State xs[4] = {{0.0, 0.0}, {0.1, 0.0}, {0.2, 0.0}, {3.0, 0.0}};
  const double lw[4] = {0.0, 0.0, 0.0, 0.0};
  ASSERT_EQ(pf_->set_particles(xs, lw, 4), Status::kOk);
  // y = 0.1, r = 1: three near-equal weights and one ~exp(-4.2) -> ESS about 3.05 > 2.
  ASSERT_EQ(pf_->update(0.1, 1.0), Status::kOk);
  EXPECT_FALSE(pf_->resampled_last());
  double s2 = 0.0;
  for (std::size_t i = 0; i < 4; ++i) s2 += pf_->weight(i) * pf_->weight(i);
  EXPECT_NEAR(pf_->ess(), 1.0 / s2, 1e-12);
  EXPECT_GT(pf_->ess(), 2.0);
  // y = 5 moves the mass to the fourth particle (log-likelihood -2 against about -11.5,
  // which outweighs its prior log-weight of about -4.2): ESS < 2 -> resample.
  ASSERT_EQ(pf_->update(5.0, 1.0), Status::kOk);
  EXPECT_TRUE(pf_->resampled_last());
  EXPECT_DOUBLE_EQ(pf_->ess(), 4.0);
}

TEST(ParticleFilterLogDomainTest, NormalisesWeightsWhenEveryLikelihoodUnderflows) {
  auto pf = std::make_unique<ParticleFilter<TableModel, 8>>();
  FilterConfig fc;
  fc.particle_count = 8;
  fc.policy = ResamplingPolicy::kWhenEssBelow;
  fc.ess_threshold = 0.0;
  ASSERT_EQ(pf->init(TableModel{}, fc), Status::kOk);
  std::array<double, 2> xs[8];
  double lw[8];
  for (int i = 0; i < 8; ++i) {
    xs[i] = {0.1 * i, 0.0};
    lw[i] = 0.0;
  }
  ASSERT_EQ(pf->set_particles(xs, lw, 8), Status::kOk);
  ASSERT_EQ(std::exp(-1e4), 0.0);  // the premise: linear-domain likelihoods are all zero
  ASSERT_EQ(pf->update(2.0, 1.0), Status::kOk);
  double sum = 0.0;
  for (std::size_t i = 0; i < 8; ++i) {
    ASSERT_TRUE(std::isfinite(pf->weight(i)));
    sum += pf->weight(i);
    // Closed form: w_i / w_0 = exp(-(x_i - x_0) y) = exp(-0.2 i). Log-weights near -1e4
    // carry an absolute rounding of 1e4 * 2.2e-16 = 2.2e-12 each, so 1e-11 on the ratio.
    EXPECT_NEAR(pf->weight(i) / pf->weight(0), std::exp(-0.2 * static_cast<double>(i)), 1e-11);
  }
  EXPECT_NEAR(sum, 1.0, 1e-15);
}

// The linear weights are floored: below exp(-708) of the largest they are exactly 0 (so the
// vectorised exponential never needs libm), while the log-weights keep their exact value and
// the ESS is computed from the linear ones.
TEST(ParticleFilterLogDomainTest, WeightsBelowTheFloorAreZeroButTheirLogWeightsStayExact) {
  auto pf = std::make_unique<ParticleFilter<TableModel, 8>>();
  FilterConfig fc;
  fc.particle_count = 5;
  fc.policy = ResamplingPolicy::kWhenEssBelow;
  fc.ess_threshold = 0.0;
  ASSERT_EQ(pf->init(TableModel{}, fc), Status::kOk);
  std::array<double, 2> xs[5];
  for (int i = 0; i < 5; ++i) xs[i] = {0.0, 0.0};
  const double lw[5] = {0.0, -707.0, -709.0, kNegInf, -10.0};
  ASSERT_EQ(pf->set_particles(xs, lw, 5), Status::kOk);
  const double sum = 1.0 + std::exp(-707.0) + std::exp(-10.0);  // the kept weights
  EXPECT_DOUBLE_EQ(pf->weight(0), 1.0 / sum);
  EXPECT_GT(pf->weight(1), 0.0);  // just above the floor: kept
  EXPECT_DOUBLE_EQ(pf->weight(1) * sum, std::exp(-707.0));
  EXPECT_EQ(pf->weight(2), 0.0);  // just below: floored
  EXPECT_EQ(pf->weight(3), 0.0);
  EXPECT_DOUBLE_EQ(pf->weight(4), std::exp(-10.0) / sum);
  EXPECT_DOUBLE_EQ(pf->log_weight(2), -709.0 - std::log(sum));
  EXPECT_EQ(pf->log_weight(3), kNegInf);
  const double w0 = 1.0 / sum, w4 = std::exp(-10.0) / sum;
  EXPECT_DOUBLE_EQ(pf->ess(), 1.0 / (w0 * w0 + w4 * w4));
}

TEST(ParticleFilterLogDomainTest, ReportsDegenerateOnlyWhenEveryLogWeightIsMinusInfinity) {
  auto pf = std::make_unique<ParticleFilter<TableModel, 4>>();
  FilterConfig fc;
  fc.particle_count = 4;
  ASSERT_EQ(pf->init(TableModel{}, fc), Status::kOk);
  // One possible particle among impossible ones: a proper (one-hot) weight set.
  std::array<double, 2> xs[4] = {{0.0, 1.0}, {0.5, 1.0}, {0.7, 0.0}, {0.9, 1.0}};
  const double lw[4] = {0.0, 0.0, 0.0, 0.0};
  ASSERT_EQ(pf->set_particles(xs, lw, 4), Status::kOk);
  ASSERT_EQ(pf->update(1.0, 1.0), Status::kOk);  // resampled: all copies of particle 2
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(pf->particle(i)[0], 0.7);

  // Every particle impossible: kDegenerate and the previous set is kept.
  std::array<double, 2> bad[4] = {{0.1, 1.0}, {0.2, 1.0}, {0.3, 1.0}, {0.4, 1.0}};
  const double lw2[4] = {std::log(0.1), std::log(0.2), std::log(0.3), std::log(0.4)};
  ASSERT_EQ(pf->set_particles(bad, lw2, 4), Status::kOk);
  EXPECT_EQ(pf->update(1.0, 1.0), Status::kDegenerate);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(pf->particle(i)[0], bad[i][0]);
    EXPECT_NEAR(pf->weight(i), 0.1 * static_cast<double>(i + 1), 1e-15);
  }
  EXPECT_EQ(pf->degenerate_count(), 1u);
}

TEST_F(ParticleFilterTest, RejectsBadInputAndLeavesStateUnchanged) {
  EXPECT_EQ(pf_->update(1.0, 1.0), Status::kNotInitialized);
  FilterConfig fc;
  fc.particle_count = 50;
  GrowthModelConfig mc = noiseless_linear(0.1);
  mc.x0_sd = 1.0;
  mc.a0_sd = 0.1;
  ASSERT_EQ(pf_->init(make_model(mc), fc), Status::kOk);
  ASSERT_EQ(pf_->update(0.2, 1.0), Status::kOk);
  std::vector<State> before(50);
  std::vector<double> wb(50);
  for (std::size_t i = 0; i < 50; ++i) {
    before[i] = pf_->particle(i);
    wb[i] = pf_->weight(i);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(pf_->update(nan, 1.0), Status::kNotFinite);
  EXPECT_EQ(pf_->update(inf, 1.0), Status::kNotFinite);
  EXPECT_EQ(pf_->update(-inf, 1.0), Status::kNotFinite);
  EXPECT_EQ(pf_->update(0.2, 0.0), Status::kInvalidArgument);
  EXPECT_EQ(pf_->update(0.2, -1.0), Status::kInvalidArgument);
  EXPECT_EQ(pf_->update(0.2, nan), Status::kNotFinite);
  FilterConfig too_many = fc;
  too_many.particle_count = GrowthFilter::kCapacity + 1;
  EXPECT_EQ(pf_->init(make_model(mc), too_many), Status::kCapacityExceeded);
  FilterConfig zero = fc;
  zero.particle_count = 0;
  EXPECT_EQ(pf_->init(make_model(mc), zero), Status::kInvalidArgument);
  ASSERT_EQ(pf_->size(), 50u);
  for (std::size_t i = 0; i < 50; ++i) {
    const State now = pf_->particle(i);
    EXPECT_EQ(std::memcmp(&before[i], &now, sizeof(State)), 0);
    EXPECT_EQ(wb[i], pf_->weight(i));
  }
  EXPECT_EQ(pf_->update_count(), 1u);
  GrowthModel unconfigured;
  EXPECT_EQ(pf_->init(unconfigured, fc), Status::kNotInitialized);
}

// Runs the synthetic case for `steps` updates then predicts; returns the pmf.
std::vector<double> run_synthetic(GrowthFilter& pf, GrowthPredictor& pred, std::uint64_t seed,
                                  std::size_t steps) {
  const test::Synthetic syn;
  FilterConfig fc;
  fc.particle_count = 500;
  fc.seed = seed;
  EXPECT_EQ(pf.init(make_model(test::synthetic_model_config(syn)), fc), Status::kOk);
  core::Rng noise(1234);  // the measurement noise is the same for every filter seed
  for (std::size_t k = 1; k <= steps; ++k)
    EXPECT_EQ(pf.update(syn.truth(k) + noise.normal(0.0, syn.sigma), syn.dt), Status::kOk);
  PredictionConfig pc;
  EXPECT_EQ(pc.hazard.set_uniform(syn.threshold, syn.threshold), Status::kOk);
  pc.dt = syn.dt;
  pc.horizon_steps = 400;
  pc.summary.histogram_bin_width = 5.0;
  pc.summary.histogram_bins = 32;
  EXPECT_EQ(pred.predict(pf, pc), Status::kOk);
  return std::vector<double>(pred.pmf_data(), pred.pmf_data() + pred.pmf_size());
}

TEST_F(ParticleFilterTest, SameSeedIsBitIdenticalAndDifferentSeedDiffers) {
  auto other = std::make_unique<GrowthFilter>();
  auto other_pred = std::make_unique<GrowthPredictor>();
  const std::vector<double> a = run_synthetic(*pf_, *pred_, 7, 60);
  const std::vector<double> b = run_synthetic(*other, *other_pred, 7, 60);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  for (std::size_t i = 0; i < pf_->size(); ++i) {
    const State p = pf_->particle(i), q = other->particle(i);
    ASSERT_EQ(std::memcmp(&p, &q, sizeof(State)), 0);
    ASSERT_EQ(std::memcmp(&pred_->rul().mean, &other_pred->rul().mean, sizeof(double)), 0);
  }
  const std::vector<double> c = run_synthetic(*other, *other_pred, 8, 60);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(pf_->particle(0)[0], other->particle(0)[0]);
}

TEST_F(ParticleFilterTest, SplitPredictionIsBitIdenticalToUnsplit) {
  const std::vector<double> whole = run_synthetic(*pf_, *pred_, 3, 90);
  const RulSummary ref = pred_->rul();
  PredictionConfig pc;
  ASSERT_EQ(pc.hazard.set_uniform(1.0, 1.0), Status::kOk);
  pc.dt = 0.5;
  pc.horizon_steps = 400;
  pc.summary.histogram_bin_width = 5.0;
  pc.summary.histogram_bins = 32;
  for (std::size_t budget : {1u, 7u, 499u, 500u, 501u, 12345u}) {
    ASSERT_EQ(pred_->start(*pf_, pc), Status::kOk);
    Status s = Status::kBudgetExhausted;
    std::size_t calls = 0;
    while (s == Status::kBudgetExhausted) {
      s = pred_->continue_prediction(budget);
      ++calls;
    }
    ASSERT_EQ(s, Status::kOk) << budget;
    if (budget < 500) {
      EXPECT_GT(calls, 1u);
    }
    ASSERT_EQ(pred_->pmf_size(), whole.size());
    EXPECT_EQ(std::memcmp(pred_->pmf_data(), whole.data(), whole.size() * sizeof(double)), 0)
        << budget;
    EXPECT_EQ(std::memcmp(&pred_->rul(), &ref, sizeof(RulSummary)), 0) << budget;
  }
}

TEST_F(ParticleFilterTest, PredictionMatchesFirstPassageFormulaForKnownTrajectories) {
  // Noiseless linear model: x_i(k) = x_i + a_i k dt, threshold uniform on [1, 2].
  // Independent computation of P(T = k) = sum_i w_i h_i(k) prod_{j<k} (1 - h_i(j)).
  FilterConfig fc;
  fc.particle_count = 3;
  ASSERT_EQ(pf_->init(make_model(noiseless_linear(0.1)), fc), Status::kOk);
  const State xs[3] = {{0.5, 0.1}, {0.9, 0.05}, {1.2, 0.02}};
  const double w[3] = {0.5, 0.3, 0.2};
  const double lw[3] = {std::log(w[0]), std::log(w[1]), std::log(w[2])};
  ASSERT_EQ(pf_->set_particles(xs, lw, 3), Status::kOk);
  PredictionConfig pc;
  ASSERT_EQ(pc.hazard.set_uniform(1.0, 2.0), Status::kOk);
  pc.dt = 1.0;
  pc.horizon_steps = 20;  // particle 2 does not reach 2 by k = 20 -> mass beyond the horizon
  pc.summary.histogram_bin_width = 1.0;
  pc.summary.histogram_bins = 64;
  ASSERT_EQ(pred_->predict(*pf_, pc), Status::kOk);
  std::vector<double> expected(21, 0.0);
  double beyond = 0.0;
  for (int i = 0; i < 3; ++i) {
    double survive = 1.0;
    for (int k = 0; k <= 20; ++k) {
      const double x = xs[i][0] + xs[i][1] * k;
      const double h = x < 1.0 ? 0.0 : (x >= 2.0 ? 1.0 : x - 1.0);
      expected[static_cast<std::size_t>(k)] += w[i] * h * survive;
      survive *= 1.0 - h;
    }
    beyond += w[i] * survive;
  }
  double total = 0.0;
  for (std::size_t k = 0; k <= 20; ++k) {
    EXPECT_NEAR(pred_->pmf(k), expected[k], 1e-15) << k;
    total += pred_->pmf(k);
  }
  EXPECT_NEAR(pred_->rul().mass_beyond_horizon, beyond, 1e-15);
  EXPECT_GT(pred_->rul().mass_beyond_horizon, 0.0);
  EXPECT_NEAR(total + pred_->rul().mass_beyond_horizon, 1.0, 1e-15);
}

TEST_F(ParticleFilterTest, RulStatisticsFollowFromThePmf) {
  // Deterministic particles with a crisp threshold: particle i fails at exactly k_i.
  FilterConfig fc;
  fc.particle_count = 4;
  ASSERT_EQ(pf_->init(make_model(noiseless_linear(0.1)), fc), Status::kOk);
  // x + a k dt >= 1 with a = 1, dt = 0.5: k = 2, 4, 6, 8 for x = 0, -1, -2, -3.
  const State xs[4] = {{0.0, 1.0}, {-1.0, 1.0}, {-2.0, 1.0}, {-3.0, 1.0}};
  const double lw[4] = {std::log(0.1), std::log(0.4), std::log(0.3), std::log(0.2)};
  ASSERT_EQ(pf_->set_particles(xs, lw, 4), Status::kOk);
  PredictionConfig pc;
  ASSERT_EQ(pc.hazard.set_uniform(1.0, 1.0), Status::kOk);
  pc.dt = 0.5;  // RUL = k / 2: 1, 2, 3, 4
  pc.horizon_steps = 6;  // the last particle (k = 8) is beyond the horizon
  pc.summary.interval_lower_quantile = 0.05;
  pc.summary.interval_upper_quantile = 0.95;
  pc.summary.histogram_bin_width = 1.5;
  pc.summary.histogram_bins = 2;
  ASSERT_EQ(pred_->predict(*pf_, pc), Status::kOk);
  const RulSummary& r = pred_->rul();
  EXPECT_NEAR(r.mass_beyond_horizon, 0.2, 1e-15);
  EXPECT_NEAR(r.mass_within_horizon, 0.8, 1e-15);
  EXPECT_NEAR(r.mean, (0.1 * 1 + 0.4 * 2 + 0.3 * 3) / 0.8, 1e-14);
  EXPECT_EQ(r.median, 2.0);          // cumulative 0.1, 0.5 -> reaches 0.5 at RUL 2
  EXPECT_EQ(r.interval_lower, 1.0);  // 0.1 >= 0.05
  EXPECT_TRUE(std::isinf(r.interval_upper));  // 0.95 needs the mass beyond the horizon
  EXPECT_NEAR(r.histogram[0], 0.1, 1e-15);  // RUL 1 in [0, 1.5)
  EXPECT_NEAR(r.histogram[1], 0.4, 1e-15);  // RUL 2 in [1.5, 3)
  EXPECT_NEAR(r.histogram_overflow, 0.3, 1e-15);
}

TEST_F(ParticleFilterTest, RejectsInvalidPredictionConfig) {
  PredictionConfig pc;
  EXPECT_EQ(pred_->start(*pf_, pc), Status::kNotInitialized);
  FilterConfig fc;
  fc.particle_count = 10;
  ASSERT_EQ(pf_->init(make_model(noiseless_linear(0.1)), fc), Status::kOk);
  pc.dt = 1.0;
  pc.horizon_steps = 10;
  pc.summary.histogram_bin_width = 1.0;
  pc.summary.histogram_bins = 8;
  EXPECT_EQ(pred_->start(*pf_, pc), Status::kInvalidArgument);  // no hazard zone
  ASSERT_EQ(pc.hazard.set_uniform(1.0, 1.0), Status::kOk);
  pc.horizon_steps = GrowthPredictor::kHorizonCapacity + 1;
  EXPECT_EQ(pred_->start(*pf_, pc), Status::kCapacityExceeded);
  pc.horizon_steps = 10;
  pc.summary.histogram_bins = RulSummary::kMaxHistogramBins + 1;
  EXPECT_EQ(pred_->start(*pf_, pc), Status::kCapacityExceeded);
  EXPECT_EQ(pred_->continue_prediction(10), Status::kNotReady);
}

TEST_F(ParticleFilterTest, RulConvergesAndPassesAlphaLambdaOnSyntheticExponential) {
  // Truth a = 0.05, filter prior a0 = 0.02 +/- 0.02. Every 5 time units a prediction; the RUL
  // point estimate is the median. Scored with ehsa::eval (Saxena 2008).
  const test::Synthetic syn;
  const std::size_t eol = syn.eol_step();
  const double t_eol = syn.eol_time();
  FilterConfig fc;
  fc.particle_count = 1000;
  fc.seed = 2026;
  ASSERT_EQ(pf_->init(make_model(test::synthetic_model_config(syn)), fc), Status::kOk);
  PredictionConfig pc;
  ASSERT_EQ(pc.hazard.set_uniform(syn.threshold, syn.threshold), Status::kOk);
  pc.dt = syn.dt;
  pc.horizon_steps = 512;
  pc.summary.histogram_bin_width = 5.0;
  pc.summary.histogram_bins = 64;
  core::Rng noise(99);
  std::vector<eval::RulPrediction> predictions;
  std::size_t skipped = 0;
  for (std::size_t k = 1; k < eol; ++k) {
    ASSERT_EQ(pf_->update(syn.truth(k) + noise.normal(0.0, syn.sigma), syn.dt), Status::kOk);
    if (k % 10 != 0) continue;
    ASSERT_EQ(pred_->predict(*pf_, pc), Status::kOk);
    // Early on, with the wrong prior rate, more than half the mass can lie beyond the
    // 256-unit horizon: the median is then +inf (reported, not invented) and the prediction
    // has no finite point estimate to score.
    if (!std::isfinite(pred_->rul().median)) {
      ++skipped;
      continue;
    }
    eval::RulPrediction p;
    p.time = static_cast<double>(k) * syn.dt;
    p.rul = pred_->rul().median;
    p.distribution = eval::RulDistribution::from_step_pmf(
        std::vector<double>(pred_->pmf_data(), pred_->pmf_data() + pred_->pmf_size()), syn.dt,
        pred_->rul().mass_beyond_horizon);
    predictions.push_back(p);
  }
  EXPECT_LE(skipped, 2u);
  ASSERT_GE(predictions.size(), 15u);
  // t_P = 5: the first scheduled prediction, whether or not it had a finite median.
  const eval::AlphaLambdaResult al = eval::alpha_lambda(predictions, t_eol, 0.2, 0.5, 0.5, 5.0);
  ASSERT_TRUE(al.evaluated);
  EXPECT_TRUE(al.passed) << "P = " << al.probability << " at t = " << predictions[al.index].time;
  // Prognostic horizon (constant band +/- 0.1 t_EoL, beta 0.5, stays inside): at least
  // 0.4 t_EoL, i.e. inside for good from before t = 55 (47.5 seen when written; with four
  // other noise seeds 42.5 to 52.5).
  const eval::HorizonResult ph = eval::prognostic_horizon(
      predictions, t_eol, 0.1, 0.5, eval::HorizonBand::kConstant, eval::HorizonRule::kStaysInside);
  ASSERT_TRUE(ph.found);
  EXPECT_GE(ph.horizon, 0.4 * t_eol);
  // Convergence: the last third of the predictions is within 10 % of the true RUL (RA > 0.9),
  // and the error metric converges (late error < early error).
  const std::size_t n = predictions.size();
  for (std::size_t i = 2 * n / 3; i < n; ++i)
    EXPECT_GT(eval::relative_accuracy(predictions[i], t_eol), 0.9) << predictions[i].time;
  const std::vector<double> err = eval::absolute_error_series(predictions, t_eol);
  EXPECT_LT(err.back(), err.front());
  // And the rate estimate converged to the truth (within 10 %).
  EXPECT_NEAR(pf_->mean(GrowthModel::kA), syn.rate, 0.1 * syn.rate);
}

TEST(ParticleFilterMemoryTest, ReportsItsSize) {
  // The prediction's buffers are in Predictor (test_predictor.cpp prints its size).
  constexpr std::size_t kBytes = sizeof(ParticleFilter<GrowthModel, 1000>);
  ::testing::Test::RecordProperty("sizeof_ParticleFilter_GrowthModel_1000",
                                  std::to_string(kBytes));
  std::printf("sizeof(ParticleFilter<GrowthModel, 1000>) = %zu bytes\n", kBytes);
  // One particle buffer (structure of arrays), log-weights, weights and 16-bit copy counts
  // (issue 15), and under 1 KiB of configuration and run state besides: no hidden buffer.
  constexpr std::size_t kArrays =
      1000 * (sizeof(State) + 2 * sizeof(double) + sizeof(ParticleCount));
  EXPECT_GE(kBytes, kArrays);
  EXPECT_LT(kBytes, kArrays + 1024);
}

struct TrackingError {
  double first = 0.0;   // mean |a_hat - a| over t in (40, 60]: the 20 time units after the change
  double second = 0.0;  // over t in (60, 80]
};

// Rate change at mid-life: a = 0.02 for t <= 40, then 0.06.
TrackingError rate_tracking_error(bool adapt, std::uint64_t seed) {
  auto pf = std::make_unique<GrowthFilter>();
  GrowthModelConfig mc;
  mc.form = GrowthForm::kExponential;
  mc.x0_mean = 0.1;
  mc.x0_sd = 0.01;
  mc.a0_mean = 0.02;
  mc.a0_sd = 0.005;
  mc.x_noise_sd_per_sqrt_time = 0.002;
  mc.a_noise_sd_per_sqrt_time = 0.0005;  // tuned for a slowly varying rate
  mc.measurement_sd = 0.01;
  FilterConfig fc;
  fc.particle_count = 1000;
  fc.seed = seed;
  fc.adaptation.enabled = adapt;
  EXPECT_EQ(pf->init(make_model(mc), fc), Status::kOk);
  core::Rng noise(seed + 1000);
  const double dt = 0.5;
  double x = 0.1;
  TrackingError e;
  int n1 = 0, n2 = 0;
  for (int k = 1; k <= 160; ++k) {
    const double t = k * dt;
    const double a = t <= 40.0 ? 0.02 : 0.06;
    x *= std::exp(a * dt);
    EXPECT_EQ(pf->update(x + noise.normal(0.0, 0.01), dt), Status::kOk);
    const double err = std::fabs(pf->mean(GrowthModel::kA) - a);
    if (t > 40.0 && t <= 60.0) {
      e.first += err;
      ++n1;
    } else if (t > 60.0) {
      e.second += err;
      ++n2;
    }
  }
  e.first /= n1;
  e.second /= n2;
  return e;
}

TEST(ParticleFilterAdaptationTest, AdaptedFilterTracksRateChangeFasterThanFixed) {
  // Five seeds; the claim must hold for each and on average by a clear margin. Seen when
  // written: the fixed filter's error is about 0.034 then 0.030 (it has not caught up 40
  // time units later); the adapted one about 0.023 then 0.003.
  double fixed1 = 0.0, adapted1 = 0.0, fixed2 = 0.0, adapted2 = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const TrackingError fixed = rate_tracking_error(false, seed);
    const TrackingError adapted = rate_tracking_error(true, seed);
    EXPECT_LT(adapted.first, fixed.first) << seed;
    EXPECT_LT(adapted.second, fixed.second) << seed;
    fixed1 += fixed.first;
    adapted1 += adapted.first;
    fixed2 += fixed.second;
    adapted2 += adapted.second;
  }
  EXPECT_LT(adapted1, 0.8 * fixed1);
  EXPECT_LT(adapted2, 0.3 * fixed2);
}

TEST(ParticleFilterAdaptationTest, NoiseScaleStaysWithinBounds) {
  auto pf = std::make_unique<GrowthFilter>();
  GrowthModelConfig mc = noiseless_linear(0.01);
  FilterConfig fc;
  fc.particle_count = 100;
  fc.adaptation.enabled = true;
  fc.adaptation.max_scale = 4.0;
  fc.adaptation.min_scale = 0.5;
  ASSERT_EQ(pf->init(make_model(mc), fc), Status::kOk);
  // Innovations of 100 sd for 50 updates: the scale saturates at max_scale.
  for (int k = 0; k < 50; ++k) ASSERT_EQ(pf->update(1.0, 1.0), Status::kOk);
  EXPECT_EQ(pf->noise_scale(), 4.0);
  EXPECT_GT(pf->innovation_ewma(), fc.adaptation.high);
}

}  // namespace
}  // namespace ehsa::prognosis
