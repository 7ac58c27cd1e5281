#pragma once
// What the PHM engine publishes after every step: plain data, first field the timestamp
// (PX4 sample-struct style), units in trailing comments, problems as health bits.
#include <cstdint>

#include "ehsa/detect/detector.hpp"

namespace ehsa::engine {

// HealthReport::status bits. "Sticky" counters live in the report too; these bits describe the
// step that produced the report. A dropped frame changes no conditioning, feature, detector or
// filter state (only counters, the input checks' memory and the report); its step returns a
// non-kOk Status. Limits: FrameChecks (frame_monitor.hpp), EngineConfig::checks.
enum HealthBits : std::uint32_t {
  kHealthFrameNonFinite = 1u << 0,     ///< a used channel or usage_h held NaN/Inf: frame dropped
  kHealthFrameInvalid = 1u << 1,       ///< a used channel's validity bit was clear: dropped
  kHealthFrameTimeBackwards = 1u << 2, ///< time_us did not increase: frame dropped
  kHealthFrameTimeGap = 1u << 3,       ///< no frame at all (dropped ones count as frames) for
                                       ///< more than max_time_gap_factor sample periods before
                                       ///< this one (accepted; inside a BIT, above
                                       ///< bit_max_gap_s, it taints the run)
  kHealthFeatureRejected = 1u << 4,    ///< a feature value was not finite or had no data
  kHealthFeatureTimeInvalid = 1u << 5, ///< usage time did not advance between features
  kHealthFilterDegenerate = 1u << 6,   ///< every particle weight underflowed: update skipped
  kHealthPredictionPending = 1u << 7,  ///< a RUL prediction is being computed in slices
  kHealthBitIncomplete = 1u << 8,      ///< a BIT run ended without enough data for a feature
  kHealthFilterRejected = 1u << 9,     ///< the particle filter refused the update (see step())
  kHealthFrameOutOfRange = 1u << 10,   ///< pos, spool or dP outside its valid range: dropped
                                       ///< (HealthReport::channels says which)
  kHealthFrameJump = 1u << 11,         ///< pos, spool or dP jumped from the run's last accepted
                                       ///< sample by more than its limit: dropped
  kHealthFrameStuck = 1u << 12,        ///< spool or dP bit-identical for more than
                                       ///< stuck_frames BIT samples: dropped, run tainted
  kHealthFrameUsageInvalid = 1u << 13, ///< usage_h below usage_min_h or decreasing: dropped
  kHealthFrameReanchored = 1u << 14,   ///< accepted as a new level after reanchor_after
                                       ///< consecutive jump (or usage) rejections: run tainted
  kHealthOilTempRejected = 1u << 15,   ///< oil temperature (validity bit set) not finite, out of
                                       ///< range or jumping: left out of the compensation mean,
                                       ///< frame kept
  kHealthBitTainted = 1u << 16,        ///< the BIT run that ended here was tainted: no feature
                                       ///< (HealthReport::bit_taint says why)
};

struct HealthReport {
  std::uint64_t time_us = 0;        ///< time of the frame (or feature) that produced it (us)
  double usage_h = 0.0;             ///< usage clock (flight hours)
  std::uint32_t status = 0;         ///< HealthBits of this step
  std::uint32_t frames_rejected = 0;  ///< frames dropped since init (sum of the next seven)
  std::uint32_t rejected_invalid = 0;     ///< ... for kHealthFrameInvalid
  std::uint32_t rejected_non_finite = 0;  ///< ... for kHealthFrameNonFinite
  std::uint32_t rejected_time = 0;        ///< ... for kHealthFrameTimeBackwards
  std::uint32_t rejected_usage = 0;       ///< ... for kHealthFrameUsageInvalid
  std::uint32_t rejected_range = 0;       ///< ... for kHealthFrameOutOfRange
  std::uint32_t rejected_jump = 0;        ///< ... for kHealthFrameJump
  std::uint32_t rejected_stuck = 0;       ///< ... for kHealthFrameStuck (wins over a jump)
  std::uint32_t channels = 0;       ///< core::channel_bit()s behind this step's range, jump,
                                    ///< stuck, re-anchor or oil-temperature bits

  // BIT run quality.
  std::uint32_t bit_taint = 0;      ///< BitTaint causes (frame_monitor.hpp): of the run that
                                    ///< ended on this step if one did, else of the run in
                                    ///< progress, else of the last run
  std::uint32_t bits_tainted = 0;   ///< BIT runs that ended tainted since init

  // Feature (one per BIT run or per step_feature() call).
  bool feature_new = false;         ///< a feature value was completed on this step
  double feature = 0.0;             ///< last feature value (feature unit, e.g. m/Pa)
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
