// Seed 000 end to end on a short campaign (few histories, short lives, fixed seed): detection
// before failure in every degraded history, no alarm in the healthy ones, results independent
// of the number of jobs, and the summary compared with a committed golden file.
//
// Regenerate the golden file deliberately (after a reviewed behaviour change) with
//   EHSA_REGEN_GOLDEN=1 ./build/release/tests/campaign/test_campaign_e2e
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ehsa/campaign/campaign.hpp"
#include "ehsa/campaign/settings.hpp"

namespace {

ehsa::campaign::CampaignConfig small_config(int jobs) {
  ehsa::campaign::CampaignConfig c = ehsa::campaign::load_campaign_config({});
  c.degraded_histories = 3;
  c.healthy_histories = 2;
  c.seed = 2026;
  c.jobs = jobs;
  c.life.baseline_flights = 40;
  c.life.onset_window_flights = 10;
  c.life.life_after_onset_min_h = 150.0;
  c.life.life_after_onset_max_h = 250.0;
  c.life.healthy_history_flights = 120;
  c.threshold_samples = 8;
  c.particles = 500;
  return c;
}

std::string slurp(const std::string& path) {
  std::ifstream is(path);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

// Splits a JSON text into its numbers and the text between them: the skeleton must match
// exactly, the numbers within a relative tolerance.
// Numbers are -?digits(.digits)?([eE][-+]?digits)?, found left to right (a hand scanner: GCC 12
// warns maybe-uninitialized inside <regex> under ASan with -Werror).
void split_numbers(const std::string& text, std::string& skeleton, std::vector<double>& numbers) {
  skeleton.clear();
  numbers.clear();
  const auto digit = [&](std::size_t k) {
    return k < text.size() && std::isdigit(static_cast<unsigned char>(text[k])) != 0;
  };
  const auto digits_end = [&](std::size_t k) {
    while (digit(k)) ++k;
    return k;
  };
  std::size_t last = 0, i = 0;
  while (i < text.size()) {
    const std::size_t start = i;
    std::size_t k = text[i] == '-' ? i + 1 : i;
    if (!digit(k)) {
      ++i;
      continue;
    }
    k = digits_end(k);
    if (k < text.size() && text[k] == '.' && digit(k + 1)) k = digits_end(k + 1);
    if (k < text.size() && (text[k] == 'e' || text[k] == 'E')) {
      std::size_t e = k + 1;
      if (e < text.size() && (text[e] == '-' || text[e] == '+')) ++e;
      if (digit(e)) k = digits_end(e);
    }
    skeleton += text.substr(last, start - last) + "#";
    numbers.push_back(std::stod(text.substr(start, k - start)));
    last = i = k;
  }
  skeleton += text.substr(last);
}

}  // namespace

class CampaignEndToEndTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const ehsa::plant::EhsaParams params;  // reference defaults (= config/ehsa_reference.yaml)
    result_ = new ehsa::campaign::CampaignResult(
        ehsa::campaign::run_campaign(params, small_config(2)));
  }
  static void TearDownTestSuite() {
    delete result_;
    result_ = nullptr;
  }
  static ehsa::campaign::CampaignResult* result_;
};
ehsa::campaign::CampaignResult* CampaignEndToEndTest::result_ = nullptr;

TEST_F(CampaignEndToEndTest, DetectsBeforeFailureInEveryDegradedHistory) {
  int degraded = 0;
  for (const auto& h : result_->histories) {
    if (!h.history.degraded) continue;
    ++degraded;
    ASSERT_FALSE(h.failed) << h.failure_message;
    EXPECT_TRUE(h.metrics.detected) << "history " << h.history.id;
    EXPECT_FALSE(h.metrics.false_alarm) << "history " << h.history.id;
    EXPECT_LT(h.metrics.detection_h, h.history.eol_h);
    EXPECT_GT(h.metrics.predictions, 0) << "no RUL prediction after detection";
  }
  EXPECT_EQ(degraded, 3);
}

TEST_F(CampaignEndToEndTest, RaisesNoAlarmInTheHealthyHistories) {
  int healthy = 0;
  for (const auto& h : result_->histories) {
    if (h.history.degraded) continue;
    ++healthy;
    ASSERT_FALSE(h.failed) << h.failure_message;
    EXPECT_FALSE(h.metrics.false_alarm) << "healthy history " << h.history.id;
    for (const auto& f : h.flights) EXPECT_FALSE(f.report.chains[0].alarm);
  }
  EXPECT_EQ(healthy, 2);
}

TEST_F(CampaignEndToEndTest, ThresholdLiesBetweenHealthyAndFailedFeature) {
  const auto& t = result_->threshold;
  EXPECT_GT(t.failure_mean, t.healthy_mean + 5.0 * t.healthy_sd);
  // The threshold is the temperature-compensated indicator at failure: the relative feature
  // change, near (failure / healthy - 1), bracketed by its standard error.
  ASSERT_EQ(t.threshold.units, ehsa::engine::ThresholdUnits::kIndicator);
  EXPECT_NEAR(t.threshold.mean, t.failure_mean / t.healthy_mean - 1.0,
              0.3 * (t.failure_mean / t.healthy_mean - 1.0));
  EXPECT_LT(t.threshold.lower, t.threshold.mean);
  EXPECT_GT(t.threshold.upper, t.threshold.mean);
  // The compensation removes part of the temperature scatter: its exponent was chosen to.
  EXPECT_GT(t.temperature_exponent, 0.0);
  // The healthy feature goes as 1 / p_s (closed form, tests/campaign/test_bit.cpp).
  EXPECT_EQ(t.feature_supply_exponent, 1.0);
  EXPECT_EQ(t.supply_exponent, 0.0);  // not identifiable from a sweep (failure.cpp)
  EXPECT_EQ(t.supply_reference_pa, 20.7e6);
  EXPECT_LT(t.failure_indicator_sd / t.failure_indicator_mean,
            t.failure_sd / (t.failure_mean - t.healthy_mean));
}

TEST_F(CampaignEndToEndTest, ResultsDoNotDependOnTheNumberOfJobs) {
  const ehsa::plant::EhsaParams params;
  const auto one = ehsa::campaign::run_campaign(params, small_config(1));
  ASSERT_EQ(one.histories.size(), result_->histories.size());
  for (std::size_t i = 0; i < one.histories.size(); ++i) {
    const auto& a = one.histories[i].flights;
    const auto& b = result_->histories[i].flights;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a[k].report.chains[0].feature, b[k].report.chains[0].feature) << "history " << i << " flight " << k;
      ASSERT_EQ(a[k].report.chains[0].rul_median_h, b[k].report.chains[0].rul_median_h);
    }
  }
}

TEST_F(CampaignEndToEndTest, SummaryMatchesTheGoldenFile) {
  const auto dir = std::filesystem::temp_directory_path() / "ehsa_campaign_e2e";
  std::filesystem::create_directories(dir);
  (void)ehsa::campaign::write_campaign(*result_, small_config(2), dir.string());
  const std::string got = slurp((dir / "summary.json").string());
  const std::string golden_path = std::string(EHSA_GOLDEN_DIR) + "/campaign_small_summary.json";
  if (std::getenv("EHSA_REGEN_GOLDEN") != nullptr) {
    std::ofstream(golden_path) << got;
    GTEST_SKIP() << "golden file regenerated: " << golden_path;
  }
  const std::string want = slurp(golden_path);
  ASSERT_FALSE(want.empty()) << "missing " << golden_path;
  std::string sk_got, sk_want;
  std::vector<double> n_got, n_want;
  split_numbers(got, sk_got, n_got);
  split_numbers(want, sk_want, n_want);
  ASSERT_EQ(sk_got, sk_want) << "the summary's structure or flags changed";
  ASSERT_EQ(n_got.size(), n_want.size());
  // Bit-identical on the machine that wrote the file; 1e-6 relative allows another libm's
  // last-bit differences, which the stiff integration carries on but does not amplify beyond
  // that over these short lives (checked by the determinism tests of the plant).
  for (std::size_t i = 0; i < n_got.size(); ++i) {
    EXPECT_NEAR(n_got[i], n_want[i], 1e-6 * std::fabs(n_want[i]) + 1e-12) << "number " << i;
  }
}
