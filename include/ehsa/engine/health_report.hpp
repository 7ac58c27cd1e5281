#pragma once
// What the PHM engine publishes after every step: plain data, first field the timestamp
// (PX4 sample-struct style), units in trailing comments, problems as health bits.
#include <cstdint>

#include "ehsa/detect/detector.hpp"

namespace ehsa::engine {

// HealthReport::status bits. "Sticky" counters live in the report too; these bits describe the
// step that produced the report.
enum HealthBits : std::uint32_t {
  kHealthFrameNonFinite = 1u << 0,     ///< a used channel held NaN/Inf: frame dropped
  kHealthFrameInvalid = 1u << 1,       ///< a used channel's validity bit was clear: dropped
  kHealthFrameTimeBackwards = 1u << 2, ///< time_us did not increase: frame dropped
  kHealthFrameTimeGap = 1u << 3,       ///< time step far from the sample period (accepted)
  kHealthFeatureRejected = 1u << 4,    ///< a feature value was not finite or had no data
  kHealthFeatureTimeInvalid = 1u << 5, ///< usage time did not advance between features
  kHealthFilterDegenerate = 1u << 6,   ///< every particle weight underflowed: update skipped
  kHealthPredictionPending = 1u << 7,  ///< a RUL prediction is being computed in slices
  kHealthBitIncomplete = 1u << 8,      ///< a BIT run ended without enough data for a feature
  kHealthFilterRejected = 1u << 9,     ///< the particle filter refused the update (see step())
};

struct HealthReport {
  std::uint64_t time_us = 0;        ///< time of the frame (or feature) that produced it (us)
  double usage_h = 0.0;             ///< usage clock (flight hours)
  std::uint32_t status = 0;         ///< HealthBits of this step
  std::uint32_t frames_rejected = 0;  ///< frames dropped since init

  // Feature (one per BIT run or per step_feature() call).
  bool feature_new = false;         ///< a feature value was completed on this step
  double feature = 0.0;             ///< last feature value (feature unit, e.g. Pa/m)
  double indicator = 0.0;           ///< last fault indicator (dimensionless, 0 = baseline)
  std::uint32_t feature_count = 0;  ///< features accepted since init

  // Detection (seed 001 sec. 6.1).
  detect::DetectorState detector_state = detect::DetectorState::kUnconfigured;
  double confidence = 0.0;          ///< detector confidence on the last feature (0..1)
  bool alarm = false;               ///< fault detected (latched)
  double alarm_usage_h = 0.0;       ///< usage time at detection (h), valid when alarm

  // Fault estimate from the particle filter (valid when prognosis_active).
  bool prognosis_active = false;
  double fault_mean = 0.0;          ///< indicator, posterior mean
  double fault_lower = 0.0;         ///< indicator, mean - 1.645 sd (about 5 %)
  double fault_upper = 0.0;         ///< indicator, mean + 1.645 sd (about 95 %)
  double growth_rate_mean = 0.0;    ///< growth parameter a, posterior mean (1/h for exponential)

  // RUL from the last completed prediction (seed 001 sec. 6.2, Acuna & Orchard 2018).
  bool rul_valid = false;
  double rul_mean_h = 0.0;          ///< mean RUL given failure within horizon (h)
  double rul_median_h = 0.0;        ///< +inf when beyond the horizon (h)
  double rul_lower_h = 0.0;         ///< interval lower bound (h)
  double rul_upper_h = 0.0;         ///< interval upper bound, +inf beyond the horizon (h)
  double rul_beyond_horizon = 0.0;  ///< probability mass of failure beyond the horizon
  double rul_reference_usage_h = 0.0;  ///< usage time the RUL counts from (h)
};

}  // namespace ehsa::engine
