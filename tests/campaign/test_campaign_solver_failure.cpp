// A campaign in which some histories meet a genuine CVODE failure (their integrator may take a
// single internal step per 1 ms sample: CVode returns CV_TOO_MUCH_WORK at the first sample)
// while the others run: the campaign returns normally, the failed histories are recorded with
// the solver's report (call, flag name, time, state) in the result and in summary.json, they
// are counted in failed_histories and nowhere else, and every other history is bit-for-bit the
// history of a campaign that never had the failing ones.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ehsa/campaign/campaign.hpp"
#include "ehsa/campaign/selection.hpp"
#include "ehsa/campaign/settings.hpp"
#include "ehsa/plant/ehsa/params.hpp"
#include "ehsa/plant/errors.hpp"
#include "ehsa/sim/config_error.hpp"

namespace ehsa::campaign {
namespace {

// Short lives and a small filter: the claims are about bookkeeping, not about accuracy.
CampaignConfig small_config(int degraded, int healthy) {
  CampaignConfig c = load_campaign_config({});
  c.degraded_histories = degraded;
  c.healthy_histories = healthy;
  c.seed = 77;
  c.jobs = 2;
  c.life.baseline_flights = 30;
  c.life.onset_window_flights = 5;
  c.life.life_after_onset_min_h = 60.0;
  c.life.life_after_onset_max_h = 90.0;
  c.life.healthy_history_flights = 45;
  c.threshold_samples = 4;
  c.particles = 100;
  return c;
}

const char* const kFailingStep = "integrator.max_steps_per_sample=1";
constexpr int kFailingFlight = 5;

// Equal as bit patterns: NaN == NaN, and -0 != +0 (the histories must be identical, not close).
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_history(const HistoryResult& a, const HistoryResult& b) {
  const std::string who = std::string(a.history.degraded ? "degraded " : "healthy ") +
                          std::to_string(a.history.id);
  ASSERT_EQ(a.history.degraded, b.history.degraded);
  ASSERT_EQ(a.history.id, b.history.id);
  EXPECT_FALSE(a.failed) << who;
  EXPECT_EQ(a.plant_samples, b.plant_samples) << who;
  ASSERT_EQ(a.flights.size(), b.flights.size()) << who;
  for (std::size_t i = 0; i < a.flights.size(); ++i) {
    const engine::HealthReport& p = a.flights[i].report;
    const engine::HealthReport& q = b.flights[i].report;
    EXPECT_TRUE(same(a.flights[i].flight.k1_m3_s_pa, b.flights[i].flight.k1_m3_s_pa)) << who;
    EXPECT_TRUE(same(p.chains[0].feature, q.chains[0].feature)) << who << " flight " << i;
    EXPECT_TRUE(same(p.chains[0].indicator, q.chains[0].indicator)) << who << " flight " << i;
    EXPECT_TRUE(same(p.chains[0].confidence, q.chains[0].confidence)) << who << " flight " << i;
    EXPECT_EQ(p.chains[0].alarm, q.chains[0].alarm) << who << " flight " << i;
    EXPECT_EQ(p.status, q.status) << who << " flight " << i;
    EXPECT_TRUE(same(p.chains[0].fault_mean, q.chains[0].fault_mean)) << who << " flight " << i;
    EXPECT_EQ(p.chains[0].rul_valid, q.chains[0].rul_valid) << who << " flight " << i;
    EXPECT_TRUE(same(p.chains[0].rul_median_h, q.chains[0].rul_median_h)) << who << " flight " << i;
    EXPECT_TRUE(same(p.chains[0].rul_lower_h, q.chains[0].rul_lower_h)) << who << " flight " << i;
    EXPECT_TRUE(same(p.chains[0].rul_upper_h, q.chains[0].rul_upper_h)) << who << " flight " << i;
  }
  EXPECT_EQ(a.metrics.detected, b.metrics.detected) << who;
  EXPECT_TRUE(same(a.metrics.detection_h, b.metrics.detection_h)) << who;
  EXPECT_EQ(a.metrics.predictions, b.metrics.predictions) << who;
  EXPECT_TRUE(same(a.metrics.ra_at_lambda, b.metrics.ra_at_lambda)) << who;
}

std::string slurp(const std::string& path) {
  std::ifstream is(path);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

// The one line of summary.json describing history (kind, id).
std::string summary_line(const std::string& json, const std::string& kind, int id) {
  std::istringstream in(json);
  const std::string key = "{\"id\": " + std::to_string(id) + ", \"kind\": \"" + kind + "\"";
  for (std::string line; std::getline(in, line);) {
    if (line.find(key) != std::string::npos) return line;
  }
  ADD_FAILURE() << "no summary line for " << kind << " " << id;
  return "";
}

class CampaignSolverFailureTest : public ::testing::Test {
 protected:
  // The failing histories are the last degraded one (in the middle of the result: degraded come
  // first) and the last healthy one, so that the campaign without them is a campaign with one
  // history fewer of each kind: same seed, same ids, same threshold.
  static void SetUpTestSuite() {
    const plant::EhsaParams params;
    CampaignConfig with = small_config(3, 2);
    // Degraded 2 fails in the BIT of its flight 5 (after 5 flights), healthy 1 in its first.
    with.history_overrides.push_back({true, 2, {kFailingStep}, kFailingFlight});
    with.history_overrides.push_back({false, 1, {kFailingStep}});
    with_failures_ = new CampaignResult(run_campaign(params, with));
    without_ = new CampaignResult(run_campaign(params, small_config(2, 1)));
  }
  static void TearDownTestSuite() {
    delete with_failures_;
    delete without_;
  }
  static CampaignResult* with_failures_;
  static CampaignResult* without_;
};
CampaignResult* CampaignSolverFailureTest::with_failures_ = nullptr;
CampaignResult* CampaignSolverFailureTest::without_ = nullptr;

TEST_F(CampaignSolverFailureTest, FailingHistoriesAreRecordedWithTheSolversReport) {
  const auto& hs = with_failures_->histories;
  ASSERT_EQ(hs.size(), 5u);
  // Order: degraded 0, 1, 2, then healthy 0, 1.
  const double bit_s = sim::bit_duration_s(small_config(1, 1).bit);
  for (const std::size_t i : {std::size_t{2}, std::size_t{4}}) {
    const HistoryResult& h = hs[i];
    EXPECT_TRUE(h.failed);
    // The plant's SolverError text: "<call> failed with <flag name> [<CVODE's text>] (<flag>)
    // at t = <t> s; state = [<x0>, ...]" for the 15 states of the plant.
    const std::string& msg = h.failure_message;
    const std::string head = "CVode failed with CV_TOO_MUCH_WORK ";
    const std::string at = " (-1) at t = ";
    const std::string state = " s; state = [";
    ASSERT_EQ(msg.compare(0, head.size(), head), 0) << msg;
    const auto t_at = msg.find(at);
    const auto state_at = msg.find(state);
    ASSERT_NE(t_at, std::string::npos) << msg;
    ASSERT_NE(state_at, std::string::npos) << msg;
    ASSERT_EQ(msg.back(), ']') << msg;
    std::size_t parsed = 0;
    const std::string t_text = msg.substr(t_at + at.size(), state_at - t_at - at.size());
    const double t = std::stod(t_text, &parsed);
    EXPECT_EQ(parsed, t_text.size()) << msg;
    // One internal step cannot reach the end of the first 1 ms sample after the parameter
    // change (the plant restarts its integrator there): the time is inside the first sample of
    // the failing flight's BIT, the plant's clock running on over the flights before it.
    const double t0 = static_cast<double>(h.flights.size()) * bit_s;
    EXPECT_GT(t, t0) << msg;
    EXPECT_LT(t, t0 + 1e-3) << msg;
    std::size_t states = 1;
    for (std::size_t k = state_at + state.size(); k + 1 < msg.size(); ++k) {
      states += msg[k] == ',' ? 1 : 0;
    }
    EXPECT_EQ(states, 15u) << h.failure_message;
  }
  // The flights before the failure are kept.
  EXPECT_EQ(hs[2].flights.size(), static_cast<std::size_t>(kFailingFlight));
  EXPECT_TRUE(hs[4].flights.empty());
  EXPECT_EQ(with_failures_->aggregate.failed_histories, 2);
  EXPECT_EQ(without_->aggregate.failed_histories, 0);
}

TEST_F(CampaignSolverFailureTest, OtherHistoriesAreIdenticalToACampaignWithoutTheFailingOnes) {
  const auto& a = with_failures_->histories;
  const auto& b = without_->histories;
  ASSERT_EQ(b.size(), 3u);
  EXPECT_FALSE(b[0].flights.empty());
  expect_same_history(a[0], b[0]);  // degraded 0
  expect_same_history(a[1], b[1]);  // degraded 1
  expect_same_history(a[3], b[2]);  // healthy 0
  EXPECT_TRUE(same(with_failures_->threshold.threshold.mean, without_->threshold.threshold.mean));
}

TEST_F(CampaignSolverFailureTest, AggregateLeavesTheFailedHistoriesOutOfEveryMetric) {
  const AggregateMetrics& x = with_failures_->aggregate;
  const AggregateMetrics& y = without_->aggregate;
  EXPECT_EQ(x.degraded, y.degraded);
  EXPECT_EQ(x.healthy, y.healthy);
  EXPECT_EQ(x.detected, y.detected);
  EXPECT_EQ(x.missed, y.missed);
  EXPECT_EQ(x.false_alarms_healthy, y.false_alarms_healthy);
  EXPECT_EQ(x.false_alarms_degraded, y.false_alarms_degraded);
  EXPECT_EQ(x.horizons_found, y.horizons_found);
  EXPECT_EQ(x.alpha_lambda_evaluated, y.alpha_lambda_evaluated);
  EXPECT_TRUE(same(x.mean_leak_fraction_at_detection, y.mean_leak_fraction_at_detection));
  EXPECT_TRUE(same(x.mean_detection_lead_h, y.mean_detection_lead_h));
  EXPECT_TRUE(same(x.mean_ra_at_lambda, y.mean_ra_at_lambda));
  EXPECT_TRUE(same(x.mean_abs_rul_error_at_lambda_h, y.mean_abs_rul_error_at_lambda_h));
}

TEST_F(CampaignSolverFailureTest, SummaryJsonRecordsEachFailureAndTheirCount) {
  const auto dir = std::filesystem::temp_directory_path() / "ehsa_campaign_solver_failure";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  CampaignConfig c = small_config(3, 2);
  (void)write_campaign(*with_failures_, c, dir.string());
  const std::string json = slurp((dir / "summary.json").string());
  EXPECT_NE(json.find("\"failed_histories\": 2,"), std::string::npos);
  for (const auto& [kind, id] : {std::pair<const char*, int>{"degraded", 2}, {"healthy", 1}}) {
    const std::string line = summary_line(json, kind, id);
    EXPECT_NE(line.find("\"failed\": true"), std::string::npos) << line;
    EXPECT_NE(line.find("\"failure_message\": \"CVode failed with CV_TOO_MUCH_WORK"),
              std::string::npos)
        << line;
    EXPECT_NE(line.find(" at t = "), std::string::npos) << line;
    EXPECT_NE(line.find("; state = ["), std::string::npos) << line;
  }
  EXPECT_NE(summary_line(json, "degraded", 2).find("\"flights\": 5,"), std::string::npos);
  EXPECT_NE(summary_line(json, "healthy", 1).find("\"flights\": 0,"), std::string::npos);
  for (const auto& [kind, id] :
       {std::pair<const char*, int>{"degraded", 0}, {"degraded", 1}, {"healthy", 0}}) {
    const std::string line = summary_line(json, kind, id);
    EXPECT_NE(line.find("\"failed\": false, \"failure_message\": \"\""), std::string::npos)
        << line;
  }
  std::filesystem::remove_all(dir);
}

TEST(CampaignHistoryOverrideTest, ParsesPopulationIdAndAssignment) {
  const HistoryOverride o = parse_history_override("healthy:12:leakage.k1_m3_s_pa=2e-13");
  EXPECT_FALSE(o.degraded);
  EXPECT_EQ(o.id, 12);
  ASSERT_EQ(o.params.size(), 1u);
  EXPECT_EQ(o.params[0], "leakage.k1_m3_s_pa=2e-13");
  EXPECT_TRUE(parse_history_override("degraded:0:a=1").degraded);
  EXPECT_EQ(o.from_flight, 0);
  EXPECT_EQ(parse_history_override("degraded:3@40:a=1").from_flight, 40);
  EXPECT_EQ(parse_history_override("degraded:3@40:a=1").id, 3);
  for (const char* bad : {"degraded", "sick:1:a=1", "degraded:x:a=1", "degraded::a=1",
                          "degraded:-1:a=1", "degraded:1@:a=1", "degraded:1@x:a=1"}) {
    EXPECT_THROW(parse_history_override(bad), sim::ConfigError) << bad;
  }
}

// Bad overrides are configuration errors before any history runs, named after the option.
TEST(CampaignHistoryOverrideTest, BadKeyValueOrIdIsAConfigErrorBeforeAnythingRuns) {
  const plant::EhsaParams params;
  CampaignConfig c = small_config(1, 1);
  c.history_overrides = {{true, 0, {"integrator.max_steps_per_sample=0"}}};
  try {
    (void)run_campaign(params, c);
    FAIL();
  } catch (const sim::ConfigError& e) {
    EXPECT_EQ(e.file(), "--history-param");
    EXPECT_EQ(e.key_path(), "integrator.max_steps_per_sample");
    EXPECT_NE(e.message().find("below minimum 1"), std::string::npos) << e.what();
  }
  c.history_overrides = {{false, 1, {kFailingStep}}};  // there is only healthy 0
  try {
    (void)run_campaign(params, c);
    FAIL();
  } catch (const sim::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("healthy history 1 does not exist"), std::string::npos)
        << e.what();
  }
}

// Errors that concern every history are thrown to the caller, from whichever worker thread met
// them (an exception leaving a std::thread would be std::terminate).
TEST(CampaignErrorTest, SolverFailureInTheSharedThresholdSweepIsThrownFromTheWorkers) {
  plant::EhsaParams params;
  params.integrator.max_steps_per_sample = 1;  // every BIT of the sweep fails at its first sample
  CampaignConfig c = small_config(1, 1);
  c.jobs = 3;
  EXPECT_THROW((void)run_campaign(params, c), plant::SolverError);
  SelectionConfig sc;
  sc.levels = 3;
  sc.repeats = 2;
  sc.jobs = 3;
  EXPECT_THROW(
      (void)run_selection(params, c.bit, c.engine.front, c.failure, c.life.environment, sc),
      plant::SolverError);
}

TEST(CampaignErrorTest, EngineRefusingTheConfigurationIsAnInvalidArgumentBeforeAnyHistory) {
  CampaignConfig c = small_config(2, 1);
  c.particles = 0;  // a particle filter needs particles: PhmEngine::init refuses it
  EXPECT_THROW((void)run_campaign(plant::EhsaParams{}, c), std::invalid_argument);
}

// The filter-clogging model parses as a growth form but is not the EHSA's: refused by name,
// before the threshold sweep.
TEST(CampaignErrorTest, GrowthFormCloggingIsRefusedByName) {
  CampaignConfig c = small_config(2, 1);
  c.engine.campaign.growth_form = prognosis::GrowthForm::kClogging;
  try {
    (void)run_campaign(plant::EhsaParams{}, c);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("growth_form 'clogging'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ehsa::campaign
