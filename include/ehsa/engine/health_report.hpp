#pragma once
// What the PHM engine publishes after every step: plain data, first field the timestamp
// (PX4 sample-struct style), units in trailing comments, problems as health bits.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/detect/detector.hpp"
#include "ehsa/engine/capacity.hpp"

namespace ehsa::engine {

// HealthReport::status bits. "Sticky" counters live in the report too; these bits describe the
// step that produced the report. A dropped frame changes no conditioning, feature, detector or
// filter state (only counters, the input checks' memory and the report); its step returns a
// non-kOk Status. Limits: FrameChecks (frame_monitor.hpp), EngineConfig::checks.
enum HealthBits : std::uint32_t {
  kHealthFrameNonFinite = 1u << 0,     ///< a required channel or usage_h held NaN/Inf: dropped
  kHealthFrameInvalid = 1u << 1,       ///< a required channel's validity bit was clear: dropped
  kHealthFrameTimeBackwards = 1u << 2, ///< time_us did not increase: frame dropped
  kHealthFrameTimeGap = 1u << 3,       ///< no frame at all (dropped ones count as frames) for
                                       ///< more than max_time_gap_factor sample periods before
                                       ///< this one (accepted; inside a window, above
                                       ///< bit_max_gap_s, it taints the window)
  kHealthFeatureRejected = 1u << 4,    ///< a feature value was not finite or had no data
  kHealthFeatureTimeInvalid = 1u << 5, ///< usage time did not advance between features
  kHealthFilterDegenerate = 1u << 6,   ///< every particle weight underflowed: update skipped
  kHealthPredictionPending = 1u << 7,  ///< a RUL prediction is being computed in slices
  kHealthBitIncomplete = 1u << 8,      ///< a window (BIT run) ended without enough data for
                                       ///< a chain's feature (ChainReport::status says whose)
  kHealthFilterRejected = 1u << 9,     ///< the particle filter refused the update (see step())
  kHealthFrameOutOfRange = 1u << 10,   ///< a required channel (the EHSA's pos, spool, dP)
                                       ///< outside its valid range: dropped
                                       ///< (HealthReport::channels says which)
  kHealthFrameJump = 1u << 11,         ///< a required channel jumped from the window's last
                                       ///< accepted sample by more than its limit: dropped
  kHealthFrameStuck = 1u << 12,        ///< a required channel bit-identical for more than
                                       ///< stuck_frames window samples: dropped, window tainted
  kHealthFrameUsageInvalid = 1u << 13, ///< usage_h below usage_min_h or decreasing: dropped
  kHealthFrameReanchored = 1u << 14,   ///< accepted as a new level after reanchor_after
                                       ///< consecutive jump (or usage) rejections: window
                                       ///< tainted
  kHealthOilTempRejected = 1u << 15,   ///< an auxiliary channel (the oil temperature; validity
                                       ///< bit set) not finite, out of range or jumping: left
                                       ///< out of the window's mean, frame kept
  kHealthBitTainted = 1u << 16,        ///< the window (BIT run) that ended here was tainted: no
                                       ///< feature for its chains (HealthReport::bit_taint)
  kHealthSensorFault = 1u << 17,       ///< the window's dP transducer zero moved beyond the
                                       ///< chain's sensor_check limit: its feature was not
                                       ///< used (ChainReport::sensor_faults, dp_zero_shift_pa)
};

// One fault chain's part of the report (chain k of EngineConfig::chains).
struct ChainReport {
  std::uint32_t status = 0;         ///< this chain's HealthBits of this step (feature, filter,
                                    ///< prediction bits; HealthReport::status has them too)
  std::uint16_t window_id = 0;      ///< window (BIT run) id the last feature came from
                                    ///< (0 for a feature given through step_feature())

  // Feature (one per window or per step_feature() call).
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
  double growth_rate_mean = 0.0;    ///< growth parameter a, posterior mean (1/h for exponential;
                                    ///< ln r for the shape model, dc/dt (1/h) for the clogging
                                    ///< model, whose fault_* are h(c): FaultChain's traits)

  // RUL from the last completed prediction (seed 001 sec. 6.2, Acuna & Orchard 2018).
  bool rul_valid = false;
  double rul_mean_h = 0.0;          ///< mean RUL given failure within horizon (h)
  double rul_median_h = 0.0;        ///< +inf when beyond the horizon (h)
  double rul_lower_h = 0.0;         ///< interval lower bound (h)
  double rul_upper_h = 0.0;         ///< interval upper bound, +inf beyond the horizon (h)
  double rul_beyond_horizon = 0.0;  ///< probability mass of failure beyond the horizon
  double rul_reference_usage_h = 0.0;  ///< usage time of the filter update the RUL counts
                                       ///< from (h): set at the update, before the
                                       ///< prediction of that update completes

  // dP transducer zero check (sensor_check.hpp; 0 while it is off).
  std::uint32_t sensor_faults = 0;  ///< windows flagged kHealthSensorFault since init
  double dp_zero_shift_pa = 0.0;    ///< last window's zero estimate - reference (Pa)
};

struct HealthReport {
  std::uint64_t time_us = 0;        ///< time of the frame (or feature) that produced it (us)
  double usage_h = 0.0;             ///< usage clock (flight hours)
  std::uint32_t status = 0;         ///< HealthBits of this step: the frame's, and every
                                    ///< chain's (ChainReport::status says whose)
  std::uint32_t frames_rejected = 0;  ///< frames dropped since init (sum of the next seven)
  std::uint32_t rejected_invalid = 0;     ///< ... for kHealthFrameInvalid
  std::uint32_t rejected_non_finite = 0;  ///< ... for kHealthFrameNonFinite
  std::uint32_t rejected_time = 0;        ///< ... for kHealthFrameTimeBackwards
  std::uint32_t rejected_usage = 0;       ///< ... for kHealthFrameUsageInvalid
  std::uint32_t rejected_range = 0;       ///< ... for kHealthFrameOutOfRange
  std::uint32_t rejected_jump = 0;        ///< ... for kHealthFrameJump
  std::uint32_t rejected_stuck = 0;       ///< ... for kHealthFrameStuck (wins over a jump)
  core::ChannelMask channels = 0;   ///< core::channel_bit()s behind this step's range, jump,
                                    ///< stuck, re-anchor or auxiliary-channel bits

  // Window (BIT run) quality.
  std::uint32_t bit_taint = 0;      ///< BitTaint causes (frame_monitor.hpp): of the window
                                    ///< that ended on this step if one did, else of the one in
                                    ///< progress, else of the last one
  std::uint32_t bits_tainted = 0;   ///< windows that ended tainted since init

  std::uint32_t prediction_steps = 0;  ///< (particle, step) pairs the shared predictor visited
                                       ///< in this call, all chains (<= prediction_budget;
                                       ///< engine-side telemetry, not in the link frame)
  std::uint32_t chain_count = 0;    ///< entries of `chains` in use (EngineConfig::chain_count)
  ChainReport chains[kMaxChains];  // each entry default-initialised by its members
};

// Copies the used part of a report: the header (every member before `chains`) and chain_count
// chain entries. HealthReport is standard-layout plain data, so the header is one block.
// The header and the first `chains` entries (<= kMaxChains; from.chain_count or fewer).
inline void copy_report(const HealthReport& from, HealthReport& to,
                        std::uint32_t chains) noexcept {
  std::memcpy(static_cast<void*>(&to), static_cast<const void*>(&from),
              offsetof(HealthReport, chains));
  for (std::uint32_t k = 0; k < chains && k < kMaxChains; ++k) to.chains[k] = from.chains[k];
}
inline void copy_report(const HealthReport& from, HealthReport& to) noexcept {
  copy_report(from, to, from.chain_count);
}
static_assert(std::is_standard_layout<HealthReport>::value &&
                  std::is_trivially_copyable<HealthReport>::value,
              "copy_report copies the header as bytes");

}  // namespace ehsa::engine
