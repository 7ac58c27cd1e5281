// ShapeGrowthModel: x' = r, d ln r / d ln x = b. Each special case of b against its closed form
// (linear, exponential, power law in time, decelerating), the floor, the blow-up cap, the noise
// scaling, the validation, a particle filter that learns b from a linear and an exponential
// history, and a bit-identical rerun.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "ehsa/core/rng.hpp"
#include "ehsa/prognosis/particle_filter.hpp"
#include "ehsa/prognosis/shape_growth_model.hpp"

namespace ehsa::prognosis {
namespace {

using core::Rng;
using core::Status;
using M = ShapeGrowthModel;
using State = M::State;

ShapeGrowthModelConfig noiseless() {
  ShapeGrowthModelConfig c;
  c.x_floor = 1e-3;
  c.measurement_sd = 0.01;
  return c;
}

// Deterministic steps of dt from x0 at rate r0 with shape b, n steps.
State run(const M& m, State s, double dt, int n) {
  Rng rng(1);
  for (int i = 0; i < n; ++i) s = m.transition(s, dt, rng);
  return s;
}

TEST(ShapeGrowthModelTest, ShapeZeroIsLinearGrowth) {
  M m;
  ASSERT_EQ(m.configure(noiseless()), Status::kOk);
  const double r = 0.002;
  const State s = run(m, State{0.1, std::log(r), 0.0}, 5.0, 40);
  EXPECT_NEAR(s[M::kX], 0.1 + r * 200.0, 1e-12);
  EXPECT_NEAR(std::exp(s[M::kLogRate]), r, 1e-15);  // the rate does not change
  EXPECT_EQ(s[M::kShape], 0.0);
}

TEST(ShapeGrowthModelTest, ShapeOneIsExponentialGrowth) {
  M m;
  ASSERT_EQ(m.configure(noiseless()), Status::kOk);
  const double x0 = 0.05, a = 0.01;  // x' = a x: r0 = a x0
  const State s = run(m, State{x0, std::log(a * x0), 1.0}, 2.0, 50);
  EXPECT_NEAR(s[M::kX] / (x0 * std::exp(a * 100.0)), 1.0, 1e-12);
  // The rate stays a x: r = a x at the end.
  EXPECT_NEAR(std::exp(s[M::kLogRate]) / (a * s[M::kX]), 1.0, 1e-12);
}

// A power law in time, x = k t^n, has d ln r / d ln x = 1 - 1/n: started on the curve, the
// model follows it (exact in each step, whatever the step).
TEST(ShapeGrowthModelTest, ShapeOneMinusOneOverNFollowsAPowerLawInTime) {
  M m;
  ASSERT_EQ(m.configure(noiseless()), Status::kOk);
  for (const double n : {1.5, 2.0, 3.0}) {
    const double k = 1e-4, t0 = 50.0;
    const double x0 = k * std::pow(t0, n), r0 = n * k * std::pow(t0, n - 1.0);
    for (const double dt : {1.0, 10.0}) {
      const int steps = static_cast<int>(std::lround(200.0 / dt));
      const State s = run(m, State{x0, std::log(r0), 1.0 - 1.0 / n}, dt, steps);
      const double t = t0 + 200.0;
      EXPECT_NEAR(s[M::kX] / (k * std::pow(t, n)), 1.0, 1e-10) << "n " << n << " dt " << dt;
      EXPECT_NEAR(std::exp(s[M::kLogRate]) / (n * k * std::pow(t, n - 1.0)), 1.0, 1e-10);
    }
  }
}

TEST(ShapeGrowthModelTest, NegativeShapeDecelerates) {
  M m;
  ASSERT_EQ(m.configure(noiseless()), Status::kOk);
  // b = -1: x x' = c, x^2 = x0^2 + 2 x0 r0 t.
  const double x0 = 0.2, r0 = 0.004;
  const State s = run(m, State{x0, std::log(r0), -1.0}, 4.0, 25);
  EXPECT_NEAR(s[M::kX], std::sqrt(x0 * x0 + 2.0 * x0 * r0 * 100.0), 1e-12);
  EXPECT_LT(std::exp(s[M::kLogRate]), r0);
}

TEST(ShapeGrowthModelTest, BelowTheFloorGrowthIsLinearAtTheRateAndBlowUpIsCapped) {
  M m;
  ShapeGrowthModelConfig c = noiseless();
  c.x_floor = 0.01;
  ASSERT_EQ(m.configure(c), Status::kOk);
  Rng rng(3);
  // x = -0.02 (noise below the baseline): x_e = floor; b = 0 so the rate is constant.
  State s = m.transition(State{-0.02, std::log(1e-4), 0.0}, 10.0, rng);
  EXPECT_NEAR(s[M::kX], -0.02 + 1e-3, 1e-15);
  // b = 1.3 and a large rate: 1 + (1 - b) h <= 0 within the step, the growth is capped, finite.
  s = m.transition(State{0.1, std::log(1.0), 1.3}, 100.0, rng);
  EXPECT_TRUE(std::isfinite(s[M::kX]));
  EXPECT_GT(s[M::kX], 1e20);
  EXPECT_TRUE(std::isfinite(s[M::kLogRate]));
  EXPECT_EQ(M::log_growth(0.0, 0.5), 0.0);
  EXPECT_EQ(M::log_growth(std::numeric_limits<double>::quiet_NaN(), 0.5), 0.0);
  EXPECT_EQ(M::log_growth(1e6, 2.0), M::kMaxLogGrowth);
}

TEST(ShapeGrowthModelTest, NoiseIsAWienerIncrementAndShapeStaysInItsRange) {
  M m;
  ShapeGrowthModelConfig c = noiseless();
  c.x_noise_sd_per_sqrt_time = 0.01;
  c.log_rate_noise_sd_per_sqrt_time = 0.02;
  c.shape_noise_sd_per_sqrt_time = 0.5;
  c.shape_min = -0.5;
  c.shape_max = 1.0;
  ASSERT_EQ(m.configure(c), Status::kOk);
  Rng rng(11);
  // Zero rate (ln r = -300): x's spread after dt is 0.01 sqrt(dt).
  double sum = 0.0, sum2 = 0.0, bmin = 10.0, bmax = -10.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const State s = m.transition(State{0.5, -300.0, 0.5}, 4.0, rng);
    sum += s[M::kX] - 0.5;
    sum2 += (s[M::kX] - 0.5) * (s[M::kX] - 0.5);
    bmin = std::min(bmin, s[M::kShape]);
    bmax = std::max(bmax, s[M::kShape]);
  }
  const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sd, 0.01 * 2.0, 0.02 * 0.03);  // 3 % (about 4 standard errors)
  EXPECT_GE(bmin, -0.5);
  EXPECT_LE(bmax, 1.0);
  EXPECT_EQ(bmin, -0.5);  // sd 1.0 per step: the clamps are reached
  EXPECT_EQ(bmax, 1.0);
}

TEST(ShapeGrowthModelTest, ConfigurationIsValidated) {
  M m;
  ShapeGrowthModelConfig c = noiseless();
  ASSERT_EQ(m.configure(c), Status::kOk);
  ShapeGrowthModelConfig b = c;
  b.measurement_sd = 0.0;
  EXPECT_EQ(m.configure(b), Status::kInvalidArgument);
  b = c;
  b.x_floor = 0.0;
  EXPECT_EQ(m.configure(b), Status::kInvalidArgument);
  b = c;
  b.shape_min = 1.0;
  b.shape_max = 1.0;
  EXPECT_EQ(m.configure(b), Status::kInvalidArgument);
  b = c;
  b.shape0_sd = -1.0;
  EXPECT_EQ(m.configure(b), Status::kInvalidArgument);
  b = c;
  b.log_rate0_mean = std::numeric_limits<double>::infinity();
  EXPECT_EQ(m.configure(b), Status::kNotFinite);
  EXPECT_EQ(m.set_noise_scale(0.0), Status::kInvalidArgument);
  EXPECT_EQ(m.set_noise_scale(2.0), Status::kOk);
  EXPECT_EQ(m.noise_scale(), 2.0);
}

// The filter learns the shape: from a broad prior on b (0.5 +/- 0.5), a linear history ends
// with b near 0 (-0.004 +/- 0.021 here) and an exponential one near 1 (0.81 +/- 0.005: the
// log-rate's random walk takes a share of the curvature, and the posterior sd of a nearly
// static state is optimistic after many resamplings); the two separate by many sd.
TEST(ShapeGrowthModelTest, ParticleFilterLearnsTheShapeOfLinearAndExponentialHistories) {
  using Filter = ParticleFilter<M, 2000>;
  auto run_history = [](bool exponential) {
    M m;
    ShapeGrowthModelConfig c = noiseless();
    c.x0_mean = 0.02;
    c.x0_sd = 0.005;
    c.log_rate0_mean = std::log(2e-4);
    c.log_rate0_sd = 1.0;
    c.shape0_mean = 0.5;
    c.shape0_sd = 0.5;
    c.x_noise_sd_per_sqrt_time = 1e-4;
    c.log_rate_noise_sd_per_sqrt_time = 1e-3;
    c.shape_noise_sd_per_sqrt_time = 1e-3;
    c.measurement_sd = 0.005;
    c.x_floor = 0.005;
    EXPECT_EQ(m.configure(c), Status::kOk);
    auto f = std::make_unique<Filter>();
    FilterConfig fc{2000, ResamplingScheme::kSystematic, ResamplingPolicy::kWhenEssBelow, 0.5, 9, {}};
    EXPECT_EQ(f->init(m, fc), Status::kOk);
    Rng noise(5);
    for (int k = 1; k <= 150; ++k) {
      const double t = 4.0 * k;
      const double x = exponential ? 0.02 * std::exp(0.005 * t) : 0.02 + 6.5e-4 * t;
      EXPECT_EQ(f->update(x + noise.normal(0.0, 0.005), 4.0), Status::kOk);
    }
    return std::make_pair(f->mean(M::kShape), std::sqrt(f->variance(M::kShape)));
  };
  const auto [b_lin, sd_lin] = run_history(false);
  const auto [b_exp, sd_exp] = run_history(true);
  EXPECT_NEAR(b_lin, 0.0, 0.15) << "sd " << sd_lin;
  EXPECT_GT(b_exp, 0.7) << "sd " << sd_exp;
  EXPECT_LT(b_exp, 1.1) << "sd " << sd_exp;
  EXPECT_GT(b_exp - b_lin, 3.0 * (sd_lin + sd_exp));
}

TEST(ShapeGrowthModelTest, SameSeedAndInputsGiveBitIdenticalStates) {
  M m;
  ShapeGrowthModelConfig c = noiseless();
  c.x0_mean = 0.02;
  c.x0_sd = 0.01;
  c.log_rate0_sd = 1.0;
  c.shape0_sd = 0.4;
  c.x_noise_sd_per_sqrt_time = 1e-3;
  c.log_rate_noise_sd_per_sqrt_time = 1e-2;
  c.shape_noise_sd_per_sqrt_time = 1e-2;
  ASSERT_EQ(m.configure(c), Status::kOk);
  auto draw = [&]() {
    Rng rng(77);
    State s = m.sample_initial(rng);
    for (int i = 0; i < 500; ++i) s = m.transition(s, 3.0, rng);
    return s;
  };
  const State a = draw(), b = draw();
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof a), 0);
}

}  // namespace
}  // namespace ehsa::prognosis
