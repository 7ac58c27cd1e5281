#include <gtest/gtest.h>

#include <cmath>

#include "ehsa/campaign/features.hpp"
#include "ehsa/campaign/life.hpp"
#include "ehsa/campaign/settings.hpp"
#include "ehsa/plant/ehsa/params.hpp"
#include <vector>

using ehsa::campaign::FailureDefinition;
using ehsa::campaign::LifeConfig;

namespace {
// The built-in config/life.yaml, and the healthy leakage of the reference plant.
struct Builtin {
  LifeConfig life;
  FailureDefinition failure;
  Builtin() { ehsa::campaign::load_life_file("", life, failure); }
};
const double kK1Healthy = ehsa::plant::EhsaParams{}.leakage.k1_m3_s_pa;
}  // namespace

TEST(LifeHistoryTest, DegradedHistoryReachesTheFailureLeakageAtItsEndOfLife) {
  const Builtin b;
  const LifeConfig& c = b.life;
  const FailureDefinition& f = b.failure;
  for (int id = 0; id < 6; ++id) {
    const auto h = ehsa::campaign::make_history(c, f, kK1Healthy, 42, id, true);
    ASSERT_TRUE(std::isfinite(h.eol_h));
    EXPECT_GT(h.onset_h, 0.0);
    EXPECT_NEAR(ehsa::campaign::leakage_at(h, h.eol_h, kK1Healthy, f.k1_m3_s_pa()),
                f.k1_m3_s_pa(), 1e-12 * f.k1_m3_s_pa());
    // Healthy up to the onset, growing after, below failure on every recorded flight.
    int before = 0;
    double prev = 0.0;
    for (const auto& fl : h.flights) {
      if (fl.usage_h <= h.onset_h) {
        EXPECT_EQ(fl.k1_m3_s_pa, kK1Healthy);
        ++before;
      } else {
        EXPECT_GT(fl.k1_m3_s_pa, prev);
      }
      EXPECT_LT(fl.k1_m3_s_pa, f.k1_m3_s_pa());
      EXPECT_LT(fl.usage_h, h.eol_h);
      EXPECT_GE(fl.oil_temp_k, c.environment.oil_temp_min_k);
      EXPECT_LE(fl.oil_temp_k, c.environment.oil_temp_max_k);
      prev = fl.k1_m3_s_pa;
    }
    EXPECT_GE(before, c.baseline_flights) << "the detector baseline would see the fault";
  }
}

TEST(LifeHistoryTest, HealthyHistoryKeepsTheHealthyLeakage) {
  const Builtin b;
  const LifeConfig& c = b.life;
  const auto h = ehsa::campaign::make_history(c, b.failure, kK1Healthy, 42, 3, false);
  EXPECT_TRUE(std::isinf(h.eol_h));
  EXPECT_EQ(static_cast<int>(h.flights.size()), c.healthy_history_flights);
  for (const auto& fl : h.flights) EXPECT_EQ(fl.k1_m3_s_pa, kK1Healthy);
}

TEST(LifeHistoryTest, HistoriesAreReproducibleAndIndependentOfEachOther) {
  const Builtin builtin;
  const LifeConfig& c = builtin.life;
  const FailureDefinition& f = builtin.failure;
  const auto a = ehsa::campaign::make_history(c, f, kK1Healthy, 7, 2, true);
  const auto b = ehsa::campaign::make_history(c, f, kK1Healthy, 7, 2, true);
  const auto other = ehsa::campaign::make_history(c, f, kK1Healthy, 7, 3, true);
  ASSERT_EQ(a.flights.size(), b.flights.size());
  for (std::size_t i = 0; i < a.flights.size(); ++i) {
    EXPECT_EQ(a.flights[i].usage_h, b.flights[i].usage_h);
    EXPECT_EQ(a.flights[i].oil_temp_k, b.flights[i].oil_temp_k);
  }
  EXPECT_NE(a.eol_h, other.eol_h);
}

TEST(LifeHistoryTest, ExponentialProfileIsGeometricBetweenOnsetAndEndOfLife) {
  ehsa::campaign::LifeHistory h;
  h.degraded = true;
  h.shape = ehsa::campaign::GrowthShape::kExponential;
  h.onset_h = 100.0;
  h.eol_h = 300.0;
  const double k0 = 4e-15, kf = 2.4e-13;
  // Halfway in time is the geometric mean of the two leakages.
  EXPECT_NEAR(ehsa::campaign::leakage_at(h, 200.0, k0, kf), std::sqrt(k0 * kf), 1e-25);
  h.shape = ehsa::campaign::GrowthShape::kPowerLaw;
  h.power_exponent = 2.0;
  EXPECT_NEAR(ehsa::campaign::leakage_at(h, 200.0, k0, kf), k0 + 0.25 * (kf - k0), 1e-25);
}

TEST(FeatureScoreTest, RanksAMonotonicQuietFeatureAboveANoisyOne) {
  // Three levels, three repeats: a clean linear feature and one buried in noise.
  const std::vector<double> fault{1, 1, 1, 2, 2, 2, 3, 3, 3};
  const std::vector<double> clean{1.0, 1.01, 0.99, 2.0, 2.01, 1.99, 3.0, 3.01, 2.99};
  const std::vector<double> noisy{1.0, 2.5, 0.2, 2.6, 0.4, 1.9, 1.2, 3.0, 2.4};
  const auto a = ehsa::campaign::score_candidate("clean", fault, clean);
  const auto b = ehsa::campaign::score_candidate("noisy", fault, noisy);
  EXPECT_GT(a.spearman, 0.9);
  EXPECT_EQ(a.monotonicity, 1.0);
  // Coble prognosability: sd at failure 0.01 over a span of 2.
  EXPECT_NEAR(a.prognosability, std::exp(-0.01 / 2.0), 1e-9);
  // SNR: span 2 over the pooled within-level sd 0.01: 20 log10(200) = 46 dB.
  EXPECT_NEAR(a.snr_db, 20.0 * std::log10(2.0 / 0.01), 1e-6);
  EXPECT_GT(a.score, b.score);
}
