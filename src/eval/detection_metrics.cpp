// Detection metrics over life histories; conventions documented in the header.
#include "ehsa/eval/detection_metrics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ehsa::eval {
namespace {

void require(bool condition, const char* what) {
  if (!condition) throw std::invalid_argument(std::string("ehsa::eval: ") + what);
}

void check_times(const std::vector<double>& times, const std::vector<bool>& alarm) {
  require(times.size() == alarm.size(), "times and alarm must have the same length");
  for (std::size_t i = 0; i < times.size(); ++i) {
    require(std::isfinite(times[i]), "times must be finite");
    require(i == 0 || times[i] > times[i - 1], "times must be strictly increasing");
  }
}

bool rising_edge(const std::vector<bool>& alarm, std::size_t i) {
  return alarm[i] && (i == 0 || !alarm[i - 1]);
}

}  // namespace

HistoryOutcome evaluate_faulty_history(const std::vector<double>& times,
                                       const std::vector<bool>& alarm,
                                       const std::vector<double>& fault_size,
                                       double onset_time) {
  check_times(times, alarm);
  require(fault_size.size() == times.size(), "fault_size must have the length of times");
  require(std::isfinite(onset_time), "onset_time must be finite");
  HistoryOutcome out;
  out.faulty = true;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (times[i] < onset_time) {
      if (rising_edge(alarm, i)) ++out.false_alarms;
      continue;
    }
    // An alarm raised before the onset and still held after it is not a detection of this
    // fault (it was a false alarm): detection needs a rising edge at or after the onset.
    if (rising_edge(alarm, i)) {
      out.detected = true;
      out.detection_time = times[i];
      out.detection_delay = times[i] - onset_time;
      out.fault_size_at_detection = fault_size[i];
      break;
    }
  }
  return out;
}

HistoryOutcome evaluate_healthy_history(const std::vector<double>& times,
                                        const std::vector<bool>& alarm) {
  check_times(times, alarm);
  HistoryOutcome out;
  for (std::size_t i = 0; i < times.size(); ++i)
    if (rising_edge(alarm, i)) ++out.false_alarms;
  return out;
}

DetectionSummary summarize_detection(const std::vector<HistoryOutcome>& outcomes) {
  DetectionSummary s;
  for (const HistoryOutcome& o : outcomes) {
    if (!o.faulty) {
      ++s.healthy_histories;
      s.false_alarms_healthy += o.false_alarms;
      continue;
    }
    ++s.faulty_histories;
    s.false_alarms_before_onset += o.false_alarms;
    if (!o.detected) {
      ++s.missed_detections;
      continue;
    }
    ++s.detections;
    s.mean_fault_size_at_detection += o.fault_size_at_detection;
    s.mean_detection_time += o.detection_time;
    s.mean_detection_delay += o.detection_delay;
  }
  if (s.detections > 0) {
    const double n = static_cast<double>(s.detections);
    s.mean_fault_size_at_detection /= n;
    s.mean_detection_time /= n;
    s.mean_detection_delay /= n;
  }
  if (s.faulty_histories > 0)
    s.missed_detection_rate =
        static_cast<double>(s.missed_detections) / static_cast<double>(s.faulty_histories);
  if (s.healthy_histories > 0)
    s.false_alarms_per_healthy_history =
        static_cast<double>(s.false_alarms_healthy) / static_cast<double>(s.healthy_histories);
  return s;
}

}  // namespace ehsa::eval
