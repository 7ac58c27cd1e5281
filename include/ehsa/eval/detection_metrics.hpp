#pragma once
// Detection metrics over simulated life histories (seed 001 sec. 7: "mean clogging at detection
// 54 % / 57 % over ten histories"; PHM.md "Detection metrics"). Host-only.
//
// Conventions: an alarm is a rising edge of the alarm flag (false -> true, or true at the first
// sample). On a faulty history, the first alarm at or after the fault onset is the detection;
// alarms before the onset are false alarms. A faulty history with no alarm at or after the
// onset is a missed detection. On a healthy history every alarm is a false alarm.
#include <cstddef>
#include <vector>

namespace ehsa::eval {

struct HistoryOutcome {
  bool faulty = false;            // the history has a fault (onset given)
  bool detected = false;          // an alarm at or after the onset
  double detection_time = 0.0;    // time of that alarm
  double detection_delay = 0.0;   // detection_time - onset
  double fault_size_at_detection = 0.0;
  std::size_t false_alarms = 0;   // alarm rising edges before the onset (all, when healthy)
};

// times strictly increasing; alarm and fault_size the same length as times (fault_size may be
// empty for a healthy history). Throws std::invalid_argument on inconsistent input.
HistoryOutcome evaluate_faulty_history(const std::vector<double>& times,
                                       const std::vector<bool>& alarm,
                                       const std::vector<double>& fault_size,
                                       double onset_time);
HistoryOutcome evaluate_healthy_history(const std::vector<double>& times,
                                        const std::vector<bool>& alarm);

struct DetectionSummary {
  std::size_t faulty_histories = 0;
  std::size_t healthy_histories = 0;
  std::size_t detections = 0;
  std::size_t missed_detections = 0;
  double missed_detection_rate = 0.0;           // missed / faulty (0 when no faulty history)
  double mean_fault_size_at_detection = 0.0;    // over detected histories
  double mean_detection_time = 0.0;             // over detected histories
  double mean_detection_delay = 0.0;            // over detected histories
  std::size_t false_alarms_healthy = 0;         // total over healthy histories
  double false_alarms_per_healthy_history = 0.0;
  std::size_t false_alarms_before_onset = 0;    // total over faulty histories
};

DetectionSummary summarize_detection(const std::vector<HistoryOutcome>& outcomes);

}  // namespace ehsa::eval
