// Detection metrics on hand-built histories: every count below is read off the flags directly.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "ehsa/eval/detection_metrics.hpp"

namespace ehsa::eval {
namespace {

const std::vector<double> kTimes{0, 1, 2, 3, 4, 5, 6, 7};
const std::vector<double> kSize{0, 0, 0, 0.1, 0.2, 0.3, 0.4, 0.5};

TEST(DetectionMetricsTest, FirstAlarmAfterOnsetIsTheDetection) {
  // onset at t = 3; alarm edges at t = 1 (false) and t = 5 (detection).
  const std::vector<bool> alarm{false, true, false, false, false, true, true, false};
  const HistoryOutcome o = evaluate_faulty_history(kTimes, alarm, kSize, 3.0);
  EXPECT_TRUE(o.detected);
  EXPECT_DOUBLE_EQ(o.detection_time, 5.0);
  EXPECT_DOUBLE_EQ(o.detection_delay, 2.0);
  EXPECT_DOUBLE_EQ(o.fault_size_at_detection, 0.3);
  EXPECT_EQ(o.false_alarms, 1u);
}

TEST(DetectionMetricsTest, AlarmLatchedBeforeOnsetIsNotADetection) {
  const std::vector<bool> alarm{false, true, true, true, true, true, true, true};
  const HistoryOutcome o = evaluate_faulty_history(kTimes, alarm, kSize, 3.0);
  EXPECT_FALSE(o.detected);
  EXPECT_EQ(o.false_alarms, 1u);
}

TEST(DetectionMetricsTest, HealthyHistoryCountsEveryRisingEdge) {
  const std::vector<bool> alarm{true, false, true, true, false, true, false, false};
  EXPECT_EQ(evaluate_healthy_history(kTimes, alarm).false_alarms, 3u);
}

TEST(DetectionMetricsTest, SummaryAggregatesOverHistories) {
  std::vector<HistoryOutcome> all;
  all.push_back(evaluate_faulty_history(kTimes, {0, 0, 0, 0, 1, 1, 1, 1}, kSize, 3.0));  // 0.2
  all.push_back(evaluate_faulty_history(kTimes, {0, 0, 0, 0, 0, 0, 1, 1}, kSize, 3.0));  // 0.4
  all.push_back(evaluate_faulty_history(kTimes, {0, 0, 0, 0, 0, 0, 0, 0}, kSize, 3.0));  // miss
  all.push_back(evaluate_healthy_history(kTimes, {0, 1, 0, 1, 0, 0, 0, 0}));  // 2 false
  all.push_back(evaluate_healthy_history(kTimes, {0, 0, 0, 0, 0, 0, 0, 0}));  // 0 false
  const DetectionSummary s = summarize_detection(all);
  EXPECT_EQ(s.faulty_histories, 3u);
  EXPECT_EQ(s.healthy_histories, 2u);
  EXPECT_EQ(s.detections, 2u);
  EXPECT_EQ(s.missed_detections, 1u);
  EXPECT_NEAR(s.missed_detection_rate, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(s.mean_fault_size_at_detection, 0.3, 1e-15);
  EXPECT_NEAR(s.mean_detection_time, 5.0, 1e-15);
  EXPECT_NEAR(s.mean_detection_delay, 2.0, 1e-15);
  EXPECT_EQ(s.false_alarms_healthy, 2u);
  EXPECT_NEAR(s.false_alarms_per_healthy_history, 1.0, 1e-15);
}

TEST(DetectionMetricsTest, RejectsMismatchedLengths) {
  EXPECT_THROW((void)evaluate_healthy_history(kTimes, {true}), std::invalid_argument);
  EXPECT_THROW((void)evaluate_faulty_history(kTimes, std::vector<bool>(8, false), {0.0}, 1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace ehsa::eval
