// Resampling schemes: the traps of PHM.md (particle 0 unreachable, zero-weight picks, biased
// means) and the defining properties of each scheme.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "ehsa/core/rng.hpp"
#include "ehsa/prognosis/resampling.hpp"

namespace ehsa::prognosis {
namespace {

using core::Rng;
using core::Status;

const ResamplingScheme kAllSchemes[] = {ResamplingScheme::kSystematic,
                                        ResamplingScheme::kStratified, ResamplingScheme::kResidual,
                                        ResamplingScheme::kMultinomial};

// The index list of copy counts (i repeated counts[i] times, non-decreasing): the layout
// apply_counts() gives the particle arrays.
Status resample(ResamplingScheme s, const double* w, std::size_t n, Rng& rng, std::size_t* idx,
                double* scratch) {
  std::vector<ParticleCount> c(n + 1);  // n = 0 is a refused call: keep a valid pointer
  const Status st = resample_counts(s, w, n, rng, c.data(), scratch);
  if (st != Status::kOk) return st;
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < c[i]; ++j) idx[k++] = i;
  return k == n ? Status::kOk : Status::kDegenerate;  // counts must total n
}

std::vector<std::size_t> counts_of(const std::vector<std::size_t>& idx, std::size_t n) {
  std::vector<std::size_t> c(n, 0);
  for (std::size_t i : idx) c[i]++;
  return c;
}

TEST(ResamplingTest, EverySchemeSelectsParticleZeroWhenItHoldsAllMass) {
  const std::size_t n = 50;
  std::vector<double> w(n, 0.0);
  w[0] = 1.0;
  std::vector<std::size_t> idx(n, 99);
  std::vector<double> scratch(n);
  for (ResamplingScheme s : kAllSchemes) {
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      Rng rng(seed);
      ASSERT_EQ(resample(s, w.data(), n, rng, idx.data(), scratch.data()), Status::kOk);
      for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(idx[k], 0u) << static_cast<int>(s);
    }
  }
}

TEST(ResamplingTest, SystematicGivesParticleZeroItsShareFloorOrCeil) {
  // Systematic resampling places exactly floor(n w_i) or ceil(n w_i) copies of particle i
  // (the points are 1/n apart). A 1-based off-by-one loses particle 0's first copy.
  const std::size_t n = 100;
  std::vector<double> w(n, 0.4 / static_cast<double>(n - 1));
  w[0] = 0.6;
  std::vector<std::size_t> idx(n);
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Rng rng(seed);
    ASSERT_EQ(resample(ResamplingScheme::kSystematic, w.data(), n, rng, idx.data(), nullptr),
              Status::kOk);
    const std::vector<std::size_t> c = counts_of(idx, n);
    for (std::size_t i = 0; i < n; ++i) {
      const double expected = w[i] * static_cast<double>(n);
      ASSERT_GE(static_cast<double>(c[i]), std::floor(expected) - 1e-9) << i;
      ASSERT_LE(static_cast<double>(c[i]), std::ceil(expected) + 1e-9) << i;
    }
    ASSERT_GE(c[0], 60u);
  }
}

// The cumulative sums run in four blocks side by side; a block boundary must neither lose nor
// duplicate a point. Every n from 1 to 41 (the serial path below 4, every tail length),
// unnormalised weights (sum 3.7) with zeros at block edges: n indices, non-decreasing, each
// particle floor or ceil of its share, no zero-weight pick.
TEST(ResamplingTest, SystematicBlocksHandOverEveryPointExactlyOnce) {
  for (std::size_t n = 1; n <= 41; ++n) {
    for (std::uint64_t seed = 0; seed < 50; ++seed) {
      Rng rng(1000 + seed);
      std::vector<double> w(n);
      for (std::size_t i = 0; i < n; ++i) w[i] = rng.uniform() < 0.2 ? 0.0 : rng.uniform();
      w[n / 4] = 0.0;  // the first particle of block 1 (or particle 0 for n < 4)
      w[n - 1] += 0.01;  // a positive total
      double total = 0.0;
      for (double x : w) total += x;
      for (double& x : w) x *= 3.7 / total;
      std::vector<std::size_t> idx(n);
      ASSERT_EQ(resample(ResamplingScheme::kSystematic, w.data(), n, rng, idx.data(), nullptr),
                Status::kOk);
      const std::vector<std::size_t> c = counts_of(idx, n);
      std::size_t sum = 0;
      for (std::size_t i = 0; i < n; ++i) {
        // Shares computed in double: 1e-9 absorbs their rounding (n <= 41).
        const double share = w[i] / 3.7 * static_cast<double>(n);
        ASSERT_GE(static_cast<double>(c[i]), std::floor(share - 1e-9)) << n << " " << i;
        ASSERT_LE(static_cast<double>(c[i]), std::ceil(share + 1e-9)) << n << " " << i;
        if (w[i] == 0.0) {
          ASSERT_EQ(c[i], 0u) << n << " " << i;
        }
        sum += c[i];
      }
      ASSERT_EQ(sum, n);
      for (std::size_t k = 1; k < n; ++k) ASSERT_LE(idx[k - 1], idx[k]) << n;
    }
  }
}

// The systematic offset u0 must be uniform on [0, 1): a fixed or biased offset (e.g. 0.5, the
// "deterministic" variant) keeps every count floor or ceil of its share, which the tests above
// check, but rounds the shares the same way at every resampling. The weights are chosen so the
// indices reveal u0: with K particles, step = 1 and cumulative boundaries b_j = j + (j + 1) / K
// (j < K - 1), particle j's cumulative count is j + 1 when u0 < (j + 1) / K, else j, so the
// number of boundaries with that extra point gives the bin floor(K u0) of each draw. Chi-square
// of the bin counts over D draws against uniform, K - 1 = 99 degrees of freedom: P(chi2 > 181)
// = 9.5e-7 under uniformity (the false-failure probability over seeds); with u0 fixed at 0.5
// every draw falls in one bin and chi2 = D (K - 1).
TEST(ResamplingTest, SystematicOffsetIsUniformOverDraws) {
  constexpr std::size_t K = 100;
  constexpr std::size_t D = 20000;
  std::vector<double> w(K, 1.0 + 1.0 / static_cast<double>(K));
  w[0] = 1.0 / static_cast<double>(K);  // b_0 = 1/K; b_j - b_{j-1} = 1 + 1/K; b_{K-1} = K
  std::vector<std::size_t> idx(K);
  std::vector<double> bins(K, 0.0);
  Rng rng(20240611);
  for (std::size_t d = 0; d < D; ++d) {
    ASSERT_EQ(resample(ResamplingScheme::kSystematic, w.data(), K, rng, idx.data(), nullptr),
              Status::kOk);
    const std::vector<std::size_t> c = counts_of(idx, K);
    std::size_t cumulative = 0, above = 0;  // above: boundaries j < K - 1 with u0 < (j + 1)/K
    for (std::size_t j = 0; j + 1 < K; ++j) {
      cumulative += c[j];
      ASSERT_TRUE(cumulative == j || cumulative == j + 1) << "draw " << d << " particle " << j;
      if (cumulative == j + 1) ++above;
    }
    bins[K - 1 - above] += 1.0;
  }
  const double expected = static_cast<double>(D) / static_cast<double>(K);
  double chi2 = 0.0;
  for (double b : bins) chi2 += (b - expected) * (b - expected) / expected;
  EXPECT_LT(chi2, 181.0) << "systematic offset not uniform (99 dof; bound at p = 9.5e-7)";
}

TEST(ResamplingTest, ResidualKeepsAtLeastTheIntegerPartOfEveryShare) {
  const std::size_t n = 64;
  Rng gen(3);
  std::vector<double> w(n);
  double total = 0.0;
  for (double& v : w) total += (v = gen.uniform() * gen.uniform());
  for (double& v : w) v /= total;
  std::vector<std::size_t> idx(n);
  std::vector<double> scratch(n);
  Rng rng(11);
  ASSERT_EQ(resample(ResamplingScheme::kResidual, w.data(), n, rng, idx.data(), scratch.data()),
            Status::kOk);
  const std::vector<std::size_t> c = counts_of(idx, n);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_GE(static_cast<double>(c[i]), std::floor(w[i] * static_cast<double>(n))) << i;
}

// filterpy#290 (ProgPy inherits it): the residual scheme's rest must be drawn on the residuals
// n w_i - floor(n w_i), which makes E[copies_i] = n w_i exactly; drawn on w_i - floor(n w_i)
// the heavy particles are over-drawn (48.2 copies of a particle that should get 42.0, in the
// issue). Weights: one particle with n w = 42.37, four with 7.5 .. 9.1, the rest small
// (n = 100, 1.5e4 seeded draws). Only the rest (the points left after the floors) is random:
// copies_i = floor(n w_i) + B_i with B_i the floor or ceiling of x_i = rest r_i / sum r
// (systematic on the residuals), variance f (1 - f) with f = frac(x_i), which is at most the
// Binomial(rest, r_i / sum r) variance of a multinomial rest (x_i < 1: x_i (1 - x_i) against
// x_i (1 - r_i / sum r); x_i >= 1: 1/4 against about x_i). So the binomial standard error
// bounds the mean's sampling error: within 5 of them for every particle (for 100 particles a
// false failure has probability below 1e-4).
TEST(ResamplingTest, ResidualCopiesHaveTheExpectationOfTheWeights) {
  const std::size_t n = 100;
  const double nd = static_cast<double>(n);
  std::vector<double> w(n);
  w[0] = 42.37;
  const double mid[4] = {9.1, 8.6, 8.05, 7.5};
  for (std::size_t i = 1; i <= 4; ++i) w[i] = mid[i - 1];
  double rest_mass = nd - 42.37 - (9.1 + 8.6 + 8.05 + 7.5);  // 24.38 over 95 particles
  Rng gen(41);
  std::vector<double> raw(n - 5);
  double raw_total = 0.0;
  for (double& r : raw) raw_total += (r = 0.2 + gen.uniform());
  for (std::size_t i = 5; i < n; ++i) w[i] = raw[i - 5] / raw_total * rest_mass;
  for (double& v : w) v /= nd;  // normalised weights; n w_i as above
  std::vector<double> residual(n);
  double residual_total = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    residual_total += (residual[i] = w[i] * nd - std::floor(w[i] * nd));
  const double rest = std::round(residual_total);  // points left after the floors
  ASSERT_GT(rest, 1.0);

  constexpr int kDraws = 15000;
  std::vector<ParticleCount> c(n);
  std::vector<double> scratch(n), sum(n, 0.0);
  Rng rng(43);
  for (int d = 0; d < kDraws; ++d) {
    ASSERT_EQ(resample_counts(ResamplingScheme::kResidual, w.data(), n, rng, c.data(),
                              scratch.data()),
              Status::kOk);
    std::size_t total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      sum[i] += c[i];
      total += c[i];
      ASSERT_GE(static_cast<double>(c[i]), std::floor(w[i] * nd)) << i;
    }
    ASSERT_EQ(total, n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double mean = sum[i] / kDraws;
    const double p = residual[i] / residual_total;
    const double se = std::sqrt(rest * p * (1.0 - p) / kDraws);
    EXPECT_NEAR(mean, w[i] * nd, 5.0 * se + 1e-12) << "particle " << i;
  }
  // The heaviest particle, the case: 42.37 expected. filterpy's rule on these weights
  // gives 56.8 (numpy, 5000 draws); 0.05 is about 10 standard errors of this mean (0.005).
  EXPECT_NEAR(sum[0] / kDraws, 42.37, 0.05);
}

// apply_counts lays a component out as the gather through the non-decreasing index list
// (particle i repeated counts[i] times; the old two-buffer copy), for counts from every
// scheme and for hand-made patterns (everything to the first, to the last, alternating
// zeros); the two slack entries may be written, nothing beyond them.
TEST(ResamplingTest, ApplyCountsEqualsTheGatherThroughTheIndexList) {
  const auto check = [](const std::vector<ParticleCount>& c) {
    const std::size_t n = c.size();
    std::vector<double> src(n), want, dst(n + kResampleSlack + 1, -1.0);
    for (std::size_t i = 0; i < n; ++i) src[i] = 100.0 + static_cast<double>(i);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < c[i]; ++j) want.push_back(src[i]);
    apply_counts(c.data(), n, src.data(), dst.data());
    const bool beyond_untouched = dst[n + kResampleSlack] == -1.0;
    dst.resize(n);
    return want.size() == n && dst == want && beyond_untouched;
  };
  for (std::size_t n : {1u, 2u, 3u, 7u, 64u, 257u}) {
    Rng gen(n);
    std::vector<double> w(n), scratch(n);
    for (double& x : w) x = gen.uniform() < 0.3 ? 0.0 : std::exp(3.0 * gen.normal());
    w[n - 1] += 0.5;
    for (ResamplingScheme s : kAllSchemes) {
      for (std::uint64_t seed = 0; seed < 20; ++seed) {
        Rng rng(seed);
        std::vector<ParticleCount> c(n);
        ASSERT_EQ(resample_counts(s, w.data(), n, rng, c.data(), scratch.data()), Status::kOk);
        ASSERT_TRUE(check(c)) << n << " " << static_cast<int>(s) << " " << seed;
      }
    }
    // Built by push_back: GCC 12 reports a false -Wnull-dereference on indexed stores here.
    std::vector<ParticleCount> first, last, alt;
    const auto all = static_cast<ParticleCount>(n);
    for (std::size_t i = 0; i < n; ++i) {
      first.push_back(i == 0 ? all : 0);
      last.push_back(i + 1 == n ? all : 0);
      // 2, 0, 2, 0, ...; an odd n ends with a 1.
      alt.push_back(i % 2 == 1 ? 0 : (i + 1 == n ? 1 : 2));
    }
    EXPECT_TRUE(check(first)) << n;
    EXPECT_TRUE(check(last)) << n;
    EXPECT_TRUE(check(alt)) << n;
  }
}

TEST(ResamplingTest, NoSchemeEverSelectsAZeroWeightParticle) {
  const std::size_t n = 40;
  std::vector<double> w(n, 0.0);
  for (std::size_t i = 1; i < n; i += 3) w[i] = 1.0 / 13.0;  // 13 carriers, first and last zero
  std::vector<std::size_t> idx(n);
  std::vector<double> scratch(n);
  for (ResamplingScheme s : kAllSchemes) {
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
      Rng rng(seed);
      ASSERT_EQ(resample(s, w.data(), n, rng, idx.data(), scratch.data()), Status::kOk);
      for (std::size_t k = 0; k < n; ++k) ASSERT_GT(w[idx[k]], 0.0) << static_cast<int>(s);
    }
  }
}

TEST(ResamplingTest, EverySchemePreservesTheWeightedMeanWithinSamplingError) {
  // Bound: multinomial resampling's mean has variance Var_w(x) / n; stratified and residual
  // have at most that (Douc et al. 2005), systematic in practice less. Over R replicates,
  //  (1) unbiasedness: |average error| <= 4 sqrt(Var_w / n / R)  (4 standard errors), and
  //  (2) RMS error <= 1.2 sqrt(Var_w / n): the RMS estimate from R = 400 replicates has a
  //      relative sd of about 1 / sqrt(2 R) = 3.5 %, so 20 % slack is about 6 of those.
  const std::size_t n = 200;
  const int replicates = 400;
  Rng gen(5);
  std::vector<double> x(n), w(n);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = gen.normal(3.0, 2.0);
    total += (w[i] = std::exp(gen.normal()));
  }
  double mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) mean += (w[i] /= total) * x[i];
  double var = 0.0;
  for (std::size_t i = 0; i < n; ++i) var += w[i] * (x[i] - mean) * (x[i] - mean);
  const double sd_mean = std::sqrt(var / static_cast<double>(n));

  std::vector<std::size_t> idx(n);
  std::vector<double> scratch(n);
  for (ResamplingScheme s : kAllSchemes) {
    Rng rng(17);
    double sum_err = 0.0, sum_err2 = 0.0;
    for (int r = 0; r < replicates; ++r) {
      ASSERT_EQ(resample(s, w.data(), n, rng, idx.data(), scratch.data()), Status::kOk);
      double m = 0.0;
      for (std::size_t k = 0; k < n; ++k) m += x[idx[k]];
      const double err = m / static_cast<double>(n) - mean;
      sum_err += err;
      sum_err2 += err * err;
    }
    const double avg = sum_err / replicates;
    const double rms = std::sqrt(sum_err2 / replicates);
    EXPECT_LE(std::fabs(avg), 4.0 * sd_mean / std::sqrt(static_cast<double>(replicates)))
        << static_cast<int>(s);
    EXPECT_LE(rms, 1.2 * sd_mean) << static_cast<int>(s);
  }
}

TEST(ResamplingTest, MultinomialCountsHaveBinomialSpread) {
  // Multinomial (unlike the low-variance schemes) gives count_i ~ Binomial(n, w_i): over many
  // replicates the variance of particle 0's count is n w_0 (1 - w_0); within 15 % (the sd of
  // a variance estimate from 2000 replicates is about 3 %).
  const std::size_t n = 20;
  std::vector<double> w(n, 0.5 / 19.0);
  w[0] = 0.5;
  std::vector<std::size_t> idx(n);
  Rng rng(23);
  const int reps = 2000;
  double s = 0.0, s2 = 0.0;
  for (int r = 0; r < reps; ++r) {
    ASSERT_EQ(resample(ResamplingScheme::kMultinomial, w.data(), n, rng, idx.data(), nullptr),
              Status::kOk);
    const double c = static_cast<double>(counts_of(idx, n)[0]);
    s += c;
    s2 += c * c;
  }
  const double mean = s / reps, var = s2 / reps - mean * mean;
  EXPECT_NEAR(mean, 10.0, 4.0 * std::sqrt(5.0 / reps));
  EXPECT_NEAR(var, 5.0, 0.15 * 5.0);
}

TEST(ResamplingTest, RejectsEmptyOrMasslessWeights) {
  std::vector<double> w(4, 0.0);
  std::vector<std::size_t> idx(4);
  Rng rng(1);
  EXPECT_EQ(resample(ResamplingScheme::kSystematic, w.data(), 0, rng, idx.data(), nullptr),
            Status::kInvalidArgument);
  EXPECT_EQ(resample(ResamplingScheme::kSystematic, w.data(), 4, rng, idx.data(), nullptr),
            Status::kInvalidArgument);
  w[2] = 1.0;
  EXPECT_EQ(resample(ResamplingScheme::kResidual, w.data(), 4, rng, idx.data(), nullptr),
            Status::kInvalidArgument);  // residual needs its scratch buffer
}

TEST(EffectiveSampleSizeTest, MatchesOneOverSumOfSquares) {
  const std::vector<double> uniform(10, 0.1);
  EXPECT_NEAR(effective_sample_size(uniform.data(), 10), 10.0, 1e-12);
  const std::vector<double> one_hot{0.0, 1.0, 0.0};
  EXPECT_DOUBLE_EQ(effective_sample_size(one_hot.data(), 3), 1.0);
  const std::vector<double> w{0.5, 0.25, 0.25};  // 1 / (0.25 + 0.0625 + 0.0625) = 8 / 3
  EXPECT_NEAR(effective_sample_size(w.data(), 3), 8.0 / 3.0, 1e-15);
}

}  // namespace
}  // namespace ehsa::prognosis
