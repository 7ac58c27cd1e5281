// The helicopter campaign (campaign/heli_campaign.hpp) on a short campaign: one strongly
// accelerated degraded history and one short healthy one, run once with one job and once with
// two. It checks the calibration against HELICOPTER.md 3.3's closed form, that both solutions
// detect the clogging before the seed's figures and predict a RUL, that the healthy history
// stays quiet, and that the results do not depend on the number of jobs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ehsa/campaign/heli_campaign.hpp"
#include "ehsa/campaign/heli_selection.hpp"
#include "ehsa/plant/heli/params.hpp"

namespace {

using ehsa::campaign::HeliCampaignConfig;
using ehsa::campaign::HeliCampaignResult;

HeliCampaignConfig short_campaign(int jobs) {
  HeliCampaignConfig c;
  c.degraded_histories = 1;
  c.healthy_histories = 1;
  c.seed = 7;
  c.jobs = jobs;
  c.acceleration = 20.0;  // end of life near 16 FH: about ten flights after the baseline
  c.accelerated_every = 1;
  c.healthy_fh = 6.0;
  c.baseline_windows = 20;
  c.window_s = 1.5;
  c.particles = 300;
  return c;
}

struct Runs {
  HeliCampaignResult one, two;
  std::string csv_one, csv_two;
};

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

const Runs& runs() {
  static const Runs r = [] {
    Runs out;
    const ehsa::plant::HeliParams p;
    const auto dir = std::filesystem::temp_directory_path() / "ehsa_heli_campaign_test";
    out.one = ehsa::campaign::run_heli_campaign(p, short_campaign(1));
    (void)ehsa::campaign::write_heli_campaign(out.one, short_campaign(1), (dir / "one").string(), 0.0);
    // The calibration runs before the histories, on the calling thread; the second run reuses
    // the first one's, so the comparison is the histories' under one and two jobs.
    out.two = ehsa::campaign::run_heli_campaign(p, short_campaign(2), out.one.calibration);
    (void)ehsa::campaign::write_heli_campaign(out.two, short_campaign(2), (dir / "two").string(), 0.0);
    out.csv_one = read_file((dir / "one" / "heli_histories.csv").string());
    out.csv_two = read_file((dir / "two" / "heli_histories.csv").string());
    return out;
  }();
  return r;
}

// HELICOPTER.md 3.3 (n = 1): dP_f / dP_clean - 1 = 0.963 c / (1 - c) at 30 l/min and 40 C for the
// whole clean drop. The campaign's feature removes the clean element's turbulent share (20 % at
// 30 l/min, the element's laminar fraction 0.8), and the cake is laminar, so the feature's law is
// kappa = 0.963 / 0.8 = 1.20 with n = 1. 3 %: the calibration flies the manoeuvre's flows
// (10-16 l/min, not 30) through the sensed channels (noise, ADC, the orifice map) and fits eight
// points; F_fo2's flow estimate adds its tare and area errors (5 %).
TEST(HeliCampaign, TheCalibratedFeatureLawIsTheClosedForm) {
  const auto& cal = runs().one.calibration;
  EXPECT_NEAR(cal.kappa[0], 0.963 / 0.8, 0.03 * 1.2);
  EXPECT_NEAR(cal.exponent[0], 1.0, 0.03);
  EXPECT_NEAR(cal.kappa[1], 0.963 / 0.8, 0.05 * 1.2);
  EXPECT_NEAR(cal.exponent[1], 1.0, 0.05);
  // The turbulent coefficient is the element's data sheet's b rho: 0.2 x 0.5 bar / (30 l/min)^2
  // = 4.0e10 (config/heli_reference.yaml; the same arithmetic: 1e-12). Its cross-check on the
  // plant, solution 01's clean feature against the mean flow over the three pool segments
  // (4-12 l/min): 10 %, a three-point fit over flows that vary within each window, two of them
  // near the 4 l/min tare (measured 3.7e10 with this test's 1.5 s windows, 3.94-4.03e10 with the
  // campaign's 2 s).
  EXPECT_NEAR(cal.turbulent_coef[0] / 4.0e10, 1.0, 1e-12);
  EXPECT_EQ(cal.turbulent_coef[1], cal.turbulent_coef[0]);
  EXPECT_NEAR(cal.turbulent_coef_measured, 4.0e10, 0.10 * 4.0e10);
  // The failure threshold in feature units rises monotonically across the hazard zone.
  for (int s = 0; s < 2; ++s) {
    EXPECT_LT(cal.threshold_lower[static_cast<std::size_t>(s)], cal.threshold[static_cast<std::size_t>(s)]);
    EXPECT_LT(cal.threshold[static_cast<std::size_t>(s)], cal.threshold_upper[static_cast<std::size_t>(s)]);
  }
}

TEST(HeliCampaign, BothSolutionsDetectEarlierThanTheSeedAndPredict) {
  const auto& r = runs().one;
  ASSERT_EQ(r.histories.size(), 2u);
  const auto& d = r.histories[0];
  ASSERT_FALSE(d.failed) << d.failure_message;
  ASSERT_TRUE(std::isfinite(d.eol_h));
  for (int s = 0; s < 2; ++s) {
    const auto& m = d.metrics[static_cast<std::size_t>(s)];
    EXPECT_TRUE(m.detected) << s;
    // The seed's solutions detect at 54 % and 57 % clogging.
    EXPECT_LT(m.leak_fraction_at_detection, 0.54) << s;
    EXPECT_GT(m.predictions, 0) << s;
  }
  const auto& h = r.histories[1];
  ASSERT_FALSE(h.failed) << h.failure_message;
  EXPECT_FALSE(std::isfinite(h.eol_h));
  EXPECT_GT(h.monitored_flights, 0);
  for (int s = 0; s < 2; ++s) EXPECT_FALSE(h.metrics[static_cast<std::size_t>(s)].false_alarm) << s;
}

TEST(HeliCampaign, ResultsDoNotDependOnTheNumberOfJobs) {
  ASSERT_FALSE(runs().csv_one.empty());
  EXPECT_EQ(runs().csv_one, runs().csv_two);
}

TEST(HeliCampaign, RefusesSettingsOutOfRangeNamingTheKey) {
  HeliCampaignConfig c = short_campaign(1);
  c.c_eol = 1.2;
  try {
    (void)ehsa::campaign::run_heli_campaign(ehsa::plant::HeliParams{}, c);
    FAIL() << "accepted c_eol 1.2";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("c_eol"), std::string::npos) << e.what();
  }
}

// The feature selection (campaign/heli_selection.hpp) on a short sweep, on the campaign's
// calibration: 3 clogging levels x 0 and 40 C, one run of two windows each, and the confounders.
const ehsa::campaign::HeliSelectionResult& selection() {
  static const ehsa::campaign::HeliSelectionResult r = [] {
    ehsa::campaign::HeliSelectionConfig s;
    s.clogging = {0.0, 0.45, 0.9};
    s.temps_k = {273.15, 313.15};
    s.runs = 1;
    s.windows_per_run = 2;
    return ehsa::campaign::run_heli_selection(ehsa::plant::HeliParams{}, short_campaign(2), s, runs().one.calibration);
  }();
  return r;
}

const ehsa::campaign::HeliCandidateScore& candidate(const std::string& name) {
  for (const auto& c : selection().ranking)
    if (c.base.name == name) return c;
  ADD_FAILURE() << "no candidate " << name;
  return selection().ranking.front();
}

// Mean of candidate f over the clean points at clogging c and temperature t.
double level_mean(std::size_t f, double c, double t) {
  double sum = 0.0;
  int n = 0;
  for (const auto& p : selection().points) {
    if (p.confounder != 0 || p.clogging != c || p.oil_temp_k != t || !std::isfinite(p.values[f])) continue;
    sum += p.values[f];
    ++n;
  }
  return n > 0 ? sum / n : std::nan("");
}

// Seed 001's feature, with the campaign's corrections, is the clogging's: rank correlation and
// monotone level means; referred to 40 C it moves by under 2 % of its clean-to-end-of-life span
// in 0 C oil, and neither a worn pump (2 um) nor four worn HS01 piston seals (2.7 mm^3 each) move
// it by 2 % (the sweep on seed 101 measured 0.000 for all three). The filter dP alone is worse
// referred (it keeps the flow's and the turbulent share's dependence), so it ranks below.
TEST(HeliSelection, FFo1IsTheCloggingsAndIsolatedFromTemperatureAndWear) {
  const auto& f = candidate("F_fo1");
  // 3 levels of 4 tied points: a perfect ordering's rank correlation is 0.946 with the ties.
  EXPECT_GT(f.base.spearman, 0.94);
  EXPECT_EQ(f.base.monotonicity, 1.0);
  EXPECT_LT(f.confusion_temp, 0.02);
  EXPECT_LT(f.confusion_pump, 0.02);
  EXPECT_LT(f.confusion_seal, 0.02);
  EXPECT_GT(f.base.score, candidate("dP_f-40C").base.score);
  for (std::size_t k = 1; k < selection().ranking.size(); ++k)
    EXPECT_GE(selection().ranking[k - 1].base.score, selection().ranking[k].base.score);
  EXPECT_EQ(selection().names.size(), selection().ranking.size());
}

// At c = 0.9 in 0 C oil the 10 bar filter-dP transducer saturates at the manoeuvre's flow peaks:
// the frames it invalidates are left out (as the engine's screen does), so F_fo1 still reads the
// 40 C value within 2 % (the sweep measured -0.4 %; fed the clipped readings it read 9 % low).
TEST(HeliSelection, ASaturatedFilterDpInColdOilIsLeftOutNotReadAsALowerDrop) {
  const double cold = level_mean(0, 0.9, 273.15), warm = level_mean(0, 0.9, 313.15);
  ASSERT_TRUE(std::isfinite(cold) && std::isfinite(warm));
  EXPECT_NEAR(cold / warm, 1.0, 0.02);
}

TEST(HeliSelection, RefusesSettingsOutOfRangeNamingTheKey) {
  ehsa::campaign::HeliSelectionConfig s;
  s.temps_k = {273.15};  // no 40 C reference
  try {
    (void)ehsa::campaign::run_heli_selection(ehsa::plant::HeliParams{}, short_campaign(1), s, runs().one.calibration);
    FAIL() << "accepted a sweep without 40 C";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("temperatures"), std::string::npos) << e.what();
  }
}

}  // namespace
