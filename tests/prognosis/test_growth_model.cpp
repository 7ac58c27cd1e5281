#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "ehsa/core/rng.hpp"
#include "ehsa/prognosis/growth_model.hpp"

namespace ehsa::prognosis {
namespace {

using core::Rng;
using core::Status;
using State = GrowthModel::State;

GrowthModelConfig noiseless(GrowthForm form) {
  GrowthModelConfig c;
  c.form = form;
  c.measurement_sd = 0.1;
  return c;
}

TEST(GrowthModelTest, ExponentialStepIsExact) {
  GrowthModel m;
  ASSERT_EQ(m.configure(noiseless(GrowthForm::kExponential)), Status::kOk);
  Rng rng(1);
  const State s = m.transition(State{0.2, 0.05}, 0.5, rng);
  // exp_small is within a few ulp of std::exp: 4 ulp (DOUBLE_EQ).
  EXPECT_DOUBLE_EQ(s[0], 0.2 * std::exp(0.025));
  EXPECT_EQ(s[1], 0.05);
}

TEST(GrowthModelTest, PowerLawStepMatchesClosedFormSolution) {
  // dx/dt = a x^2 -> x(t) = x0 / (1 - a x0 t).
  GrowthModelConfig c = noiseless(GrowthForm::kPowerLaw);
  c.power_exponent = 2.0;
  GrowthModel m;
  ASSERT_EQ(m.configure(c), Status::kOk);
  Rng rng(1);
  const State s = m.transition(State{0.5, 0.4}, 2.0, rng);
  EXPECT_NEAR(s[0], 0.5 / (1.0 - 0.4 * 0.5 * 2.0), 1e-14);
  // Past the blow-up time 1 / (a x0) = 5 the indicator is clamped, not infinite.
  const State b = m.transition(State{0.5, 0.4}, 6.0, rng);
  EXPECT_EQ(b[0], GrowthModel::kXLimit);
}

TEST(GrowthModelTest, LinearStepAddsRateTimesDt) {
  GrowthModel m;
  ASSERT_EQ(m.configure(noiseless(GrowthForm::kLinear)), Status::kOk);
  Rng rng(1);
  EXPECT_DOUBLE_EQ(m.transition(State{1.0, 0.3}, 2.0, rng)[0], 1.6);
}

TEST(GrowthModelTest, ProcessNoiseScalesWithSquareRootOfDt) {
  // Wiener increments: sd(a' - a) = q_a sqrt(dt). With 20000 draws the sample sd has a
  // relative sd of 1 / sqrt(2 * 20000) = 0.5 %; 3 % is 6 of those. dt = 0.25 vs 4 must give a
  // ratio of 4 (sqrt scaling), not 16 (dt scaling).
  GrowthModelConfig c = noiseless(GrowthForm::kLinear);
  c.x_noise_sd_per_sqrt_time = 0.2;
  c.a_noise_sd_per_sqrt_time = 0.01;
  GrowthModel m;
  ASSERT_EQ(m.configure(c), Status::kOk);
  for (double dt : {0.25, 4.0}) {
    Rng rng(9);
    double sa = 0.0, sa2 = 0.0, sx = 0.0, sx2 = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const State s = m.transition(State{0.0, 0.0}, dt, rng);
      sa += s[1];
      sa2 += s[1] * s[1];
      sx += s[0];
      sx2 += s[0] * s[0];
    }
    const double sd_a = std::sqrt(sa2 / n - (sa / n) * (sa / n));
    const double sd_x = std::sqrt(sx2 / n - (sx / n) * (sx / n));
    EXPECT_NEAR(sd_a, 0.01 * std::sqrt(dt), 0.03 * 0.01 * std::sqrt(dt)) << dt;
    EXPECT_NEAR(sd_x, 0.2 * std::sqrt(dt), 0.03 * 0.2 * std::sqrt(dt)) << dt;
  }
}

TEST(GrowthModelTest, NoiseScaleMultipliesTheRateRandomWalk) {
  GrowthModelConfig c = noiseless(GrowthForm::kLinear);
  c.a_noise_sd_per_sqrt_time = 0.01;
  GrowthModel m1, m3;
  ASSERT_EQ(m1.configure(c), Status::kOk);
  ASSERT_EQ(m3.configure(c), Status::kOk);
  ASSERT_EQ(m3.set_noise_scale(3.0), Status::kOk);
  Rng r1(4), r3(4);
  // Same draws: the increment is exactly three times larger (the scale multiplies first, so
  // allow one rounding).
  for (int i = 0; i < 10; ++i) {
    const double d1 = m1.transition(State{0.0, 0.0}, 1.0, r1)[1];
    const double d3 = m3.transition(State{0.0, 0.0}, 1.0, r3)[1];
    EXPECT_NEAR(d3, 3.0 * d1, 1e-15);
  }
  EXPECT_EQ(m3.set_noise_scale(0.0), Status::kInvalidArgument);
  EXPECT_EQ(m3.noise_scale(), 3.0);
}

TEST(GrowthModelTest, MeasurementNoiseMustBeConfiguredExplicitly) {
  GrowthModel m;
  GrowthModelConfig c;  // measurement_sd left at its zero: must be refused
  EXPECT_EQ(m.configure(c), Status::kInvalidArgument);
  c.measurement_sd = -0.1;
  EXPECT_EQ(m.configure(c), Status::kInvalidArgument);
  c.measurement_sd = std::nan("");
  EXPECT_EQ(m.configure(c), Status::kNotFinite);
  EXPECT_FALSE(m.configured());
  c.measurement_sd = 0.1;
  c.form = GrowthForm::kPowerLaw;
  c.power_exponent = 1.0;
  EXPECT_EQ(m.configure(c), Status::kInvalidArgument);
}

TEST(GrowthModelTest, LogLikelihoodIsGaussianUpToAConstant) {
  GrowthModel m;
  GrowthModelConfig c = noiseless(GrowthForm::kExponential);
  c.measurement_sd = 0.2;
  ASSERT_EQ(m.configure(c), Status::kOk);
  EXPECT_NEAR(m.log_likelihood(State{1.0, 0.0}, 1.3) - m.log_likelihood(State{1.0, 0.0}, 1.0),
              -0.5 * (0.3 / 0.2) * (0.3 / 0.2), 1e-12);
}

TEST(GrowthModelTest, RelativeMeasurementNoiseWidensTheLikelihoodWithTheFault) {
  // sd(x) = r0 + r1 |x|; log p = -0.5 ((y - x) / sd)^2 - log sd (the normalisation now differs
  // between particles, so it must be kept).
  GrowthModelConfig c;
  c.measurement_sd = 0.02;
  c.measurement_sd_relative = 0.1;
  GrowthModel m;
  ASSERT_EQ(m.configure(c), ehsa::core::Status::kOk);
  const double x = 2.0, y = 2.3, sd = 0.02 + 0.1 * 2.0;
  EXPECT_NEAR(m.log_likelihood(State{x, 0.0}, y),
              -0.5 * (y - x) * (y - x) / (sd * sd) - std::log(sd), 1e-12);
  EXPECT_NEAR(m.measurement_variance(x), sd * sd, 1e-15);
  // A far measurement is likelier under a particle with the larger noise.
  EXPECT_GT(m.log_likelihood(State{2.0, 0.0}, 3.0),
            m.log_likelihood(State{0.5, 0.0}, 3.0));
  c.measurement_sd_relative = -0.1;
  EXPECT_EQ(m.configure(c), ehsa::core::Status::kInvalidArgument);
}

// The particle filter's batched path must be the per-particle path, bit for bit: same
// draws in the same order, same arithmetic. Rates are spread so that some |a dt| leave the
// polynomial range of exp_small (the fix-up pass), and one state is NaN; each form, with
// process noise on both states and an adaptation scale != 1.
TEST(GrowthModelTest, BatchedPropagateIsBitIdenticalToOneTransitionPerParticle) {
  const GrowthForm forms[] = {GrowthForm::kExponential, GrowthForm::kPowerLaw,
                              GrowthForm::kLinear};
  for (GrowthForm form : forms) {
    GrowthModelConfig c = noiseless(form);
    c.power_exponent = 1.7;
    c.x_noise_sd_per_sqrt_time = 0.01;
    c.a_noise_sd_per_sqrt_time = 0.003;
    GrowthModel m;
    ASSERT_EQ(m.configure(c), Status::kOk);
    ASSERT_EQ(m.set_noise_scale(1.75), Status::kOk);
    constexpr std::size_t kN = 203;  // odd, over three blocks of 64: no lane or block multiple
    std::vector<State> src(kN), single(kN);
    Rng init(11);
    for (std::size_t i = 0; i < kN; ++i)
      src[i] = State{init.normal(0.5, 0.3), init.normal(0.0, i % 17 == 0 ? 2.0 : 0.05)};
    src[7][GrowthModel::kA] = std::numeric_limits<double>::quiet_NaN();
    const double dt = 0.5;
    Rng a(5), b(5);
    // Structure of arrays, in place (the filter's and the predictor's layout).
    std::vector<double> xs(kN), as(kN);
    for (std::size_t i = 0; i < kN; ++i) {
      xs[i] = src[i][GrowthModel::kX];
      as[i] = src[i][GrowthModel::kA];
    }
    double* const comp[2] = {xs.data(), as.data()};
    m.propagate(comp, kN, dt, a);
    for (std::size_t i = 0; i < kN; ++i) single[i] = m.transition(src[i], dt, b);
    for (std::size_t i = 0; i < kN; ++i) {
      const double batched[2] = {xs[i], as[i]};
      for (std::size_t d = 0; d < 2; ++d)
        ASSERT_EQ(std::memcmp(&batched[d], &single[i][d], sizeof(double)), 0)
            << "form " << static_cast<int>(form) << " particle " << i << " state " << d << ": "
            << batched[d] << " vs " << single[i][d];
    }
    EXPECT_EQ(a.next_u64(), b.next_u64());  // the same number of draws
  }
}

}  // namespace
}  // namespace ehsa::prognosis
