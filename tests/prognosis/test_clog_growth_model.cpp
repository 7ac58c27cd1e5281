// ClogGrowthModel: the clogging ratio c of a filter and its rate, seen through the non-linear
// indicator h(c) = kappa c / (1 - c)^n (HELICOPTER.md sec. 3.3). h, its slope and its inverse
// against their closed forms, the deterministic and noisy transition, the validation, and a
// particle filter on a synthetic clogging history (c = t / 600 h) that tracks c and predicts
// the RUL to c = 0.9, which a wrong kappa fails; a bit-identical rerun.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <limits>
#include <memory>
#include <vector>

#include "ehsa/core/rng.hpp"
#include "ehsa/prognosis/clog_growth_model.hpp"
#include "ehsa/prognosis/particle_filter.hpp"
#include "ehsa/prognosis/predictor.hpp"

namespace ehsa::prognosis {
namespace {

using core::Rng;
using core::Status;
using M = ClogGrowthModel;
using State = M::State;

ClogGrowthModelConfig noiseless() {
  ClogGrowthModelConfig c;
  c.measurement_sd = 0.02;
  return c;
}

// Reference h by libm (the model's own uses det_math), n real.
double h_ref(double c, double kappa, double n) { return kappa * c / std::pow(1.0 - c, n); }

TEST(ClogGrowthModelTest, IndicatorIsKappaCOverOpenAreaToTheN) {
  // n = 1: one division, exact to rounding; the calibration table of HELICOPTER.md sec. 3.3
  // (F/F_0 - 1 at c = 0.2 / 0.54 / 0.8: 0.24 / 1.13 / 3.85 for n = 1, kappa 0.96, and
  // 0.030 / 0.245 / 1.92 for n = 2, whose kappa is 0.096), to its printed digits.
  EXPECT_NEAR(clog_indicator(0.2, 0.96, 1.0), 0.24, 1e-15);
  EXPECT_NEAR(clog_indicator(0.54, 0.96, 1.0), 1.13, 0.005);
  EXPECT_NEAR(clog_indicator(0.8, 0.96, 1.0), 3.85, 0.015);
  EXPECT_NEAR(clog_indicator(0.2, 0.096, 2.0), 0.030, 0.0005);
  EXPECT_NEAR(clog_indicator(0.54, 0.096, 2.0), 0.245, 0.0005);
  EXPECT_NEAR(clog_indicator(0.8, 0.096, 2.0), 1.92, 0.005);
  EXPECT_EQ(clog_indicator(0.9, 0.96, 1.0), 0.96 * 0.9 / (1.0 - 0.9));  // EoL: 8.64
  // Any n against libm's pow: det_math's exp and log are within a few ulp, so 1e-14 relative.
  for (const double n : {0.0, 0.5, 1.5, 2.0, 3.0, 4.0})
    for (const double c : {-0.2, -0.05, 0.0, 0.1, 0.5, 0.9, 0.99, 0.999}) {
      const double ref = h_ref(c, 0.96, n);
      EXPECT_NEAR(clog_indicator(c, 0.96, n), ref, 1e-14 * std::fabs(ref)) << n << " " << c;
    }
  EXPECT_EQ(clog_indicator(1.0, 0.96, 1.0), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(clog_indicator(std::nan(""), 0.96, 2.0)));
}

TEST(ClogGrowthModelTest, SlopeMatchesCentralDifferences) {
  // Central difference with step 1e-6: truncation h''' e^2 / 6 and rounding 1e-16 h / e, both
  // below 1e-8 relative here (c <= 0.95).
  for (const double n : {0.0, 1.0, 2.0, 3.5})
    for (const double c : {-0.2, 0.0, 0.3, 0.7, 0.95}) {
      const double e = 1e-6;
      const double fd =
          (clog_indicator(c + e, 0.96, n) - clog_indicator(c - e, 0.96, n)) / (2.0 * e);
      const double s = clog_indicator_slope(c, 0.96, n);
      EXPECT_NEAR(s, fd, 1e-7 * std::fabs(fd)) << n << " " << c;
      EXPECT_GT(s, 0.0);
    }
}

TEST(ClogGrowthModelTest, InverseRoundTripsToOneInATrillion) {
  for (const double n : {1.0, 2.0, 0.5, 4.0})
    for (double c = -0.2; c <= 0.999; c += 0.0127) {
      const double y = clog_indicator(c, 0.96, n);
      EXPECT_NEAR(clog_from_indicator(y, 0.96, n), c, 1e-12) << "n " << n << " c " << c;
    }
  // n = 1 is the closed form y / (kappa + y).
  EXPECT_EQ(clog_from_indicator(8.64, 0.96, 1.0), 8.64 / (0.96 + 8.64));
  // Outside [h(c_min), h(c_max)] the bounds; NaN stays NaN.
  EXPECT_EQ(clog_from_indicator(1e6, 0.96, 2.0), kClogDefaultMax);
  EXPECT_EQ(clog_from_indicator(-10.0, 0.96, 2.0), kClogDefaultMin);
  EXPECT_EQ(clog_from_indicator(std::numeric_limits<double>::infinity(), 0.96, 1.0),
            kClogDefaultMax);
  EXPECT_TRUE(std::isnan(clog_from_indicator(std::nan(""), 0.96, 1.0)));
  EXPECT_EQ(clog_from_indicator(0.5, 0.96, 1.0, 0.0, 0.2), 0.2);
}

TEST(ClogGrowthModelTest, DeterministicTransitionIsCPlusRateTimesDt) {
  M m;
  ASSERT_EQ(m.configure(noiseless()), Status::kOk);
  Rng rng(1);
  for (const double dt : {0.5, 3.0, 17.0}) {
    const double c = 0.31, a = 1.7e-3;
    const State s = m.transition(State{c, a}, dt, rng);
    EXPECT_EQ(s[M::kC], c + a * dt);
    EXPECT_EQ(s[M::kRate], a);
  }
  // c stays in [c_min, c_max]: h stays finite.
  State s = m.transition(State{0.998, 0.01}, 10.0, rng);
  EXPECT_EQ(s[M::kC], kClogDefaultMax);
  EXPECT_TRUE(std::isfinite(m.indicator(s)));
  s = m.transition(State{0.0, -0.1}, 10.0, rng);
  EXPECT_EQ(s[M::kC], kClogDefaultMin);
  // The indicator and the predicted measurement are h(c), not c.
  EXPECT_EQ(m.indicator(State{0.5, 0.0}), 0.96);
  EXPECT_EQ(m.predicted_measurement(State{0.5, 0.0}), 0.96);
}

TEST(ClogGrowthModelTest, NoiseIsAWienerIncrementScaledByTheAdaptation) {
  M m;
  ClogGrowthModelConfig c = noiseless();
  c.c_noise_sd_per_sqrt_time = 0.01;
  c.rate_noise_sd_per_sqrt_time = 1e-4;
  ASSERT_EQ(m.configure(c), Status::kOk);
  ASSERT_EQ(m.set_noise_scale(3.0), Status::kOk);
  Rng rng(11);
  double sc = 0.0, sc2 = 0.0, sa = 0.0, sa2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const State s = m.transition(State{0.4, 0.0}, 4.0, rng);
    sc += s[M::kC] - 0.4;
    sc2 += (s[M::kC] - 0.4) * (s[M::kC] - 0.4);
    sa += s[M::kRate];
    sa2 += s[M::kRate] * s[M::kRate];
  }
  // sd after dt = 4: q sqrt(4), the rate's times the scale 3; 3 % is about 4 standard errors.
  EXPECT_NEAR(std::sqrt(sc2 / n - (sc / n) * (sc / n)), 0.02, 0.02 * 0.03);
  EXPECT_NEAR(std::sqrt(sa2 / n - (sa / n) * (sa / n)), 6e-4, 6e-4 * 0.03);
}

TEST(ClogGrowthModelTest, LikelihoodIsGaussianInTheIndicator) {
  M m;
  ClogGrowthModelConfig c = noiseless();
  ASSERT_EQ(m.configure(c), Status::kOk);
  const State s{0.5, 0.0};  // h = 0.96
  EXPECT_EQ(m.log_likelihood(s, 0.96), 0.0);
  EXPECT_NEAR(m.log_likelihood(s, 0.96 + 0.04), -2.0, 1e-12);  // 2 sd
  c.measurement_sd_relative = 0.1;  // sd = 0.02 + 0.096 at h = 0.96
  ASSERT_EQ(m.configure(c), Status::kOk);
  EXPECT_NEAR(m.log_likelihood(s, 0.96 + 0.116), -0.5 - std::log(0.116), 1e-12);
  EXPECT_NEAR(m.measurement_variance(0.96), 0.116 * 0.116, 1e-15);
}

TEST(ClogGrowthModelTest, ConfigurationIsValidated) {
  M m;
  const ClogGrowthModelConfig c = noiseless();
  ASSERT_EQ(m.configure(c), Status::kOk);
  auto with = [&](auto change) {
    ClogGrowthModelConfig b = c;
    change(b);
    return m.configure(b);
  };
  using C = ClogGrowthModelConfig;
  EXPECT_EQ(with([](C& b) { b.kappa = std::nan(""); }), Status::kNotFinite);
  EXPECT_EQ(with([](C& b) { b.rate0_mean = std::numeric_limits<double>::infinity(); }),
            Status::kNotFinite);
  EXPECT_EQ(with([](C& b) { b.kappa = 0.0; }), Status::kInvalidArgument);
  EXPECT_EQ(with([](C& b) { b.exponent = -0.1; }), Status::kInvalidArgument);
  EXPECT_EQ(with([](C& b) { b.exponent = 4.5; }), Status::kInvalidArgument);
  EXPECT_EQ(with([](C& b) { b.c_max = 1.0; }), Status::kInvalidArgument);
  EXPECT_EQ(with([](C& b) { b.c_min = b.c_max; }), Status::kInvalidArgument);
  EXPECT_EQ(with([](C& b) { b.c_min = -2.0; }), Status::kInvalidArgument);
  // n = 4, c_min = -0.5: h has a minimum at c = -1/3 inside the range (not invertible).
  EXPECT_EQ(with([](C& b) { b.exponent = 4.0; b.c_min = -0.5; }), Status::kInvalidArgument);
  EXPECT_EQ(with([](C& b) { b.exponent = 4.0; }), Status::kOk);
  EXPECT_EQ(with([](C& b) { b.measurement_sd = 0.0; }), Status::kInvalidArgument);
  EXPECT_EQ(with([](C& b) { b.measurement_sd_relative = -1.0; }), Status::kInvalidArgument);
  EXPECT_EQ(with([](C& b) { b.c0_sd = -1.0; }), Status::kInvalidArgument);
  EXPECT_EQ(with([](C& b) { b.rate0_sd = -1.0; }), Status::kInvalidArgument);
  EXPECT_EQ(with([](C& b) { b.c_noise_sd_per_sqrt_time = -1.0; }), Status::kInvalidArgument);
  EXPECT_EQ(with([](C& b) { b.rate_noise_sd_per_sqrt_time = -1.0; }), Status::kInvalidArgument);
  EXPECT_EQ(m.set_noise_scale(0.0), Status::kInvalidArgument);
  EXPECT_EQ(m.set_noise_scale(std::nan("")), Status::kInvalidArgument);
}

// --- a particle filter on a synthetic clogging history ----------------------------------------
// Truth: c = t / 600 h (c_EoL = 0.9 at t = 540 h), y = h(c) + N(0, 0.02), kappa 0.96, n 1; the
// filter starts at c = 0.1 (t = 60 h) from the first measurement's inverse, one measurement per
// 4 h. The model may be given a wrong kappa (the data keep the true one).
constexpr double kTrueKappa = 0.96, kLife = 600.0, kEol = 0.9 * kLife, kDt = 4.0;
constexpr double kNoise = 0.02;
using Filter = ParticleFilter<M, 1000>;
using Pred = Predictor<M, 1000, 512>;

struct RunResult {
  double max_c_error = 0.0;             // max |E[c] - c| after 40 h of data
  std::vector<double> rul_rel_error;    // (median RUL - truth) / truth at kRulTimes
  std::vector<double> c_mean, rate_mean, rul_median;  // for the bit-identity check
};
constexpr double kRulTimes[] = {200.0, 250.0, 300.0, 400.0, 480.0};

RunResult run_history(double model_kappa, std::uint64_t seed, std::uint64_t noise_seed = 21) {
  RunResult out;
  Rng noise(noise_seed);
  auto measure = [&](double t) {
    return clog_indicator(t / kLife, kTrueKappa, 1.0) + noise.normal(0.0, kNoise);
  };
  double t = 60.0;
  const double y0 = measure(t);
  M m;
  ClogGrowthModelConfig c;
  c.kappa = model_kappa;
  c.c0_mean = clog_from_indicator(y0, model_kappa, 1.0);
  c.c0_sd = kNoise / clog_indicator_slope(c.c0_mean, model_kappa, 1.0);
  c.rate0_mean = 2e-3;  // the chain's default prior for a 300-600 h filter life
  c.rate0_sd = 2e-3;
  // Small random walks: the history's rate is constant, so a long memory pays (with the
  // rate's walk at 2e-5 / sqrt(h) the 30-run RUL spread at 200-300 h doubles).
  c.c_noise_sd_per_sqrt_time = 2e-4;
  c.rate_noise_sd_per_sqrt_time = 5e-6;
  c.measurement_sd = kNoise;
  EXPECT_EQ(m.configure(c), Status::kOk);
  auto f = std::make_unique<Filter>();
  auto p = std::make_unique<Pred>();
  FilterConfig fc{1000, ResamplingScheme::kSystematic, ResamplingPolicy::kWhenEssBelow, 0.5,
                  seed, {}};
  EXPECT_EQ(f->init(m, fc), Status::kOk);
  PredictionConfig pc;
  EXPECT_EQ(pc.hazard.set_uniform(clog_indicator(0.9, kTrueKappa, 1.0),
                                  clog_indicator(0.9, kTrueKappa, 1.0)),
            Status::kOk);  // failure threshold in indicator units: F_EoL / F_0 - 1 = 8.64
  pc.dt = 2.0;
  pc.horizon_steps = 400;
  pc.summary = RulSummaryConfig{0.05, 0.95, 50.0, 20};
  std::size_t next_rul = 0;
  while (t + kDt < kEol) {
    t += kDt;
    EXPECT_EQ(f->update(measure(t), kDt), Status::kOk);
    const double c_hat = f->mean(M::kC);
    out.c_mean.push_back(c_hat);
    out.rate_mean.push_back(f->mean(M::kRate));
    if (t >= 100.0) out.max_c_error = std::fmax(out.max_c_error, std::fabs(c_hat - t / kLife));
    if (next_rul < std::size(kRulTimes) && t >= kRulTimes[next_rul]) {
      EXPECT_EQ(p->predict(*f, pc), Status::kOk);
      const double truth = kEol - t;
      out.rul_median.push_back(p->rul().median);
      out.rul_rel_error.push_back((p->rul().median - truth) / truth);
      ++next_rul;
    }
  }
  EXPECT_EQ(next_rul, std::size(kRulTimes));
  return out;
}

// Tolerances, from 30 noise realisations of this history (seeds 1-30, not kept as a test):
// c within 0.025 absolute after 40 h of data: the resolution of one measurement is
// 0.02 / h'(0.1) = 0.017 at the start and shrinks as (1 - c)^2 (the 30 runs' worst: 0.022, all
// early); a wrong kappa (0.6) is off by 0.12. RUL within +-10 % of the truth from t = 200 h,
// when the rate is known to about 3 % (the 30 runs' spread of the RUL error: sd 3.5 % at 200 h,
// 2 % at 300 h, worst 8.2 %); before that (t = 120 h: errors up to 44 %) too few points on the
// flat early part of h. The +3 % at 480 h is one 2 h prediction step out of a 60 h RUL.
TEST(ClogGrowthModelTest, ParticleFilterTracksClogAndPredictsRulOfALinearHistory) {
  const RunResult r = run_history(kTrueKappa, 4);
  EXPECT_LT(r.max_c_error, 0.025);
  for (std::size_t i = 0; i < r.rul_rel_error.size(); ++i) {
    EXPECT_LT(std::fabs(r.rul_rel_error[i]), 0.10) << "t " << kRulTimes[i];
    std::printf("clog PF: t %.0f h  RUL error %+.2f %%\n", kRulTimes[i],
                100.0 * r.rul_rel_error[i]);
  }
  std::printf("clog PF: max |c error| %.4f, final rate %.3e /h (truth %.3e)\n", r.max_c_error,
              r.rate_mean.back(), 1.0 / kLife);
  EXPECT_NEAR(r.rate_mean.back(), 1.0 / kLife, 0.15 / kLife);
}

// The same checks fail for a model whose kappa is wrong (0.6 against the data's 0.96): the
// mapping from indicator to c bends the linear history, so the test really tests the model.
TEST(ClogGrowthModelTest, AWrongKappaFailsTheTrackingAndRulChecks) {
  const RunResult r = run_history(0.6, 4);
  EXPECT_GT(r.max_c_error, 0.025);
  double worst = 0.0;
  for (double e : r.rul_rel_error) worst = std::fmax(worst, std::fabs(e));
  EXPECT_GT(worst, 0.10);
  std::printf("clog PF, kappa 0.6: max |c error| %.4f, worst RUL error %.1f %%\n", r.max_c_error,
              100.0 * worst);
}

TEST(ClogGrowthModelTest, SameSeedAndInputsGiveBitIdenticalFilterAndRul) {
  const RunResult a = run_history(kTrueKappa, 8), b = run_history(kTrueKappa, 8);
  ASSERT_EQ(a.c_mean.size(), b.c_mean.size());
  ASSERT_EQ(a.rul_median.size(), b.rul_median.size());
  EXPECT_EQ(std::memcmp(a.c_mean.data(), b.c_mean.data(), a.c_mean.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.rate_mean.data(), b.rate_mean.data(),
                        a.rate_mean.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.rul_median.data(), b.rul_median.data(),
                        a.rul_median.size() * sizeof(double)), 0);
  // A different seed gives different particles (the check above is not vacuous).
  const RunResult d = run_history(kTrueKappa, 9);
  EXPECT_NE(std::memcmp(a.c_mean.data(), d.c_mean.data(), a.c_mean.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace ehsa::prognosis
