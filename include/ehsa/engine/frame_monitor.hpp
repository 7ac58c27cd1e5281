#pragma once
// Plausibility checks of the sensor channels the PHM engine uses (issue 5, "bad input"): valid
// range, jump (spike) and stuck-at per channel, O(1) per sample, no allocation, no exceptions.
//
// Why these three. A range check catches a failed transducer or an ADC/link fault that still
// delivers a finite number; a jump check catches single-sample spikes (EMI, a bit error in a
// value that passed the CRC, a demodulator glitch) that a range check cannot see; a stuck check
// catches a frozen acquisition (a sample-and-hold or a link repeating its last value), which is
// the one failure that looks like perfect data. Real LVDT and dP samples carry noise of several
// ADC steps (PHYSICS.md: 5-20 um rms on a 14-16 bit LVDT), so a long run of bit-identical
// values on a channel the BIT stimulus drives cannot come from a working sensor.
//
// Defaults, and why they never trip on healthy data. Measured on the reference plant
// (ehsa::sim::run_bit, 2 consecutive BITs per plant, seeds 1-4, leakage 4e-15 and
// 3e-13 m^3/(s Pa), oil 15-70 C, supply 20.7 MPa +/- 5 %; 328 000 frames): largest change
// between consecutive BIT samples pos 0.17 mm, spool 41 um, dP 1.42 MPa (the release at the end
// of the pressure holds), oil temperature 1.34 K (its 0.2 K noise); longest run of bit-identical
// consecutive values 5 repeats (rod LVDT, 2.7 ADC steps of noise); extreme values pos
// -0.02..25.1 mm, spool -0.32..0.20 mm, dP -3.2..17.9 MPa. The limits below leave a factor of
// 2 (oil temperature) to 10 (stuck-at) over those figures; tests/engine/
// test_engine_plant_bit.cpp re-checks this on plant BIT frames.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/engine/capacity.hpp"

namespace ehsa::engine {

// Plausibility limits of one channel, in the channel's unit (m, Pa, K).
struct ChannelLimits {
  double min = -std::numeric_limits<double>::infinity();  ///< lowest credible value
  double max = std::numeric_limits<double>::infinity();   ///< highest credible value
  // Jump check: |x - last accepted x| may not exceed max_step + max_rate_per_s * dt_s, dt_s
  // the time since the previous sample of the run (so the allowance grows across missing
  // samples).
  double max_step = std::numeric_limits<double>::infinity();  ///< noise allowance (unit); inf: off
  double max_rate_per_s = 0.0;       ///< physical slew rate (unit/s)
  std::uint32_t stuck_frames = 0;    ///< more bit-identical BIT samples in a row: stuck; 0: off
};

// The reference EHSA's channel limits (the defaults of FrameChecks below).
//
// Rod LVDT: stroke +/-25 mm (PHYSICS.md) plus 5 mm, the rod LVDT's ADC range in
// config/ehsa_reference.yaml. Jump: no-load rate about 142 mm/s at rated current (PHYSICS.md),
// 0.5 m/s allowed, plus 0.3 mm (10 sd of a sample-to-sample difference at 20 um rms noise,
// PHYSICS.md's upper end). Stuck-at off: the BIT holds the rod on its stop, so a constant rod
// reading is the expected value there, not evidence of a fault (a source without dither, e.g.
// a digitally filtered LVDT or a rig replay, delivers exactly that).
constexpr ChannelLimits kEhsaPosLimits{-0.030, 0.030, 3.0e-4, 0.5, 0};
// Spool LVDT: +/-0.6 mm, the spool LVDT's ADC range (rated opening about 0.36 mm from
// Q_R = 15 l/min at 7 MPa). Jump: a full rated step takes about 4 ms (PHYSICS.md), 0.2 m/s
// allowed, plus 10 um (20 sd of its 0.5 um noise). Stuck-at after 50 identical samples (the
// plant's longest healthy run is 5).
constexpr ChannelLimits kEhsaSpoolLimits{-6.0e-4, 6.0e-4, 1.0e-5, 0.2, 50};
// Differential pressure: +/- supply (20.7 MPa) + 25 %. Jump: 5 GPa/s (3.5 x the fastest
// healthy BIT change) plus 0.5 MPa (25 sd of its 20 kPa noise): a spike of more than
// 5.5 MPa in one 1 ms sample is caught. Stuck-at as for the spool.
constexpr ChannelLimits kEhsaDpLimits{-25.875e6, 25.875e6, 5.0e5, 5.0e9, 50};
// Oil temperature (only for the compensation): MIL-PRF-5606's -54..135 C with margin,
// -60..160 C. Jump: 3 K (10 sd of a difference at 0.2 K noise) plus 1 K/s. A rejected oil
// temperature only leaves the window's temperature mean; the frame is kept (its spool and dP
// are good). Stuck-at off: over a few seconds of BIT a steady oil temperature is normal.
constexpr ChannelLimits kEhsaOilTempLimits{213.15, 433.15, 3.0, 1.0, 0};
// Supply pressure (only for the supply compensation, an auxiliary channel like the oil
// temperature): 0..40 MPa, twice the reference 20.7 MPa system. Jump: 2 MPa (the transducer's
// 0.3 % noise is 60 kPa) plus 50 MPa/s (a pump's pressure transient). Stuck-at off, as for the
// oil temperature: a regulated supply is steady.
constexpr ChannelLimits kEhsaSupplyLimits{0.0, 40.0e6, 2.0e6, 50.0e6, 0};

// What a channel's failed check does.
enum class ChannelRole : std::uint8_t {
  kRequired = 0,   ///< the features need it: a frame with it invalid, non-finite, out of range,
                   ///< jumping or stuck is dropped
  kAuxiliary = 1,  ///< context only (oil temperature for the compensation): a doubtful value is
                   ///< flagged and left out of the window's mean, the frame is kept
};

struct ScreenedChannel {
  std::uint8_t channel = 0;  ///< channel id in the frame (< core::kMaxChannels)
  ChannelRole role = ChannelRole::kRequired;
  ChannelLimits limits{};
};

// The engine's input checks, per channel of a list (the default list is the reference EHSA's,
// core/ehsa_channels.hpp). Range checks of required channels apply to every frame; jump and
// stuck-at checks to the frames of a window, against the window's own previous samples
// (outside a window nothing is accumulated, and a new window has no reference yet).
struct FrameChecks {
  std::uint32_t channel_count = 4;  ///< entries of `channels` in use (<= kMaxScreenedChannels)
  ScreenedChannel channels[kMaxScreenedChannels] = {
      {core::kChPos, ChannelRole::kRequired, kEhsaPosLimits},
      {core::kChSpool, ChannelRole::kRequired, kEhsaSpoolLimits},
      {core::kChDp, ChannelRole::kRequired, kEhsaDpLimits},
      {core::kChOilTemp, ChannelRole::kAuxiliary, kEhsaOilTempLimits},
  };
  double usage_min_h = 0.0;           ///< usage clock: >= this and non-decreasing (h)
  // After this many consecutive jump rejections on a channel (or decreasing usage values) the
  // new level is accepted as the reference, so a genuine step cannot lock the engine out; the
  // window in progress is tainted.
  std::uint32_t reanchor_after = 10;
  // A window is tainted (no feature) when no frame at all arrived for more than this, or when
  // the share of its samples that were dropped or missing (inferred from the time stamps)
  // exceeds bit_max_bad_share: the conditioning filters assume a uniform sample grid.
  double bit_max_gap_s = 0.01;        ///< (s); +inf: off
  double bit_max_bad_share = 0.05;    ///< (0..1); 1: off
};

// The entry of `checks` for a channel id, or nullptr.
inline ScreenedChannel* find_channel(FrameChecks& checks, std::uint8_t channel) noexcept {
  for (std::uint32_t i = 0; i < checks.channel_count && i < kMaxScreenedChannels; ++i)
    if (checks.channels[i].channel == channel) return &checks.channels[i];
  return nullptr;
}
inline const ScreenedChannel* find_channel(const FrameChecks& checks,
                                           std::uint8_t channel) noexcept {
  return find_channel(const_cast<FrameChecks&>(checks), channel);
}

// Why a BIT run was tainted (HealthReport::bit_taint).
enum BitTaint : std::uint32_t {
  kTaintReanchored = 1u << 0,     ///< a channel (or the usage clock) was re-anchored after jumps
  kTaintStuck = 1u << 1,          ///< a channel was stuck at one value
  kTaintTimeGap = 1u << 2,        ///< a gap longer than bit_max_gap_s
  kTaintBadShare = 1u << 3,       ///< too many dropped or missing samples
  kTaintNoTemperature = 1u << 4,  ///< compensation on, but no usable oil temperature
  kTaintNoSupply = 1u << 5,       ///< supply compensation on, but no usable supply pressure
};

enum class ChannelVerdict : std::uint8_t {
  kOk = 0,
  kJump,        ///< too far from the reference: drop
  kStuck,       ///< bit-identical for more than stuck_frames samples: drop
  kReanchored,  ///< too far, but after reanchor_after jumps in a row: accept as the new level
};

// One channel's memory for the jump and stuck-at checks. start() at the first sample of a
// window; judge() every later sample; accept() when the sample was used.
class ChannelMonitor {
 public:
  void configure(const ChannelLimits& limits, std::uint32_t reanchor_after) noexcept {
    limits_ = limits;
    reanchor_after_ = reanchor_after;
    // stuck_frames 0 (off) as a run length no window reaches: one comparison per sample.
    stuck_limit_ = limits.stuck_frames > 0 ? limits.stuck_frames : ~std::uint32_t{0};
    start(0.0, 0);
  }
  const ChannelLimits& limits() const noexcept { return limits_; }

  bool in_range(double x) const noexcept { return x >= limits_.min && x <= limits_.max; }

  // The first sample of a run, at time_us: the reference, nothing judged.
  void start(double x, std::uint64_t time_us) noexcept {
    reference_ = x;
    previous_ = x;
    previous_us_ = time_us;
    repeats_ = 0;
    jumps_ = 0;
  }

  // Judges a finite sample taken at time_us (after the previous judged one). Updates only the
  // monitor's own memory (identical-run length, consecutive jumps, time of the previous
  // sample); the reference moves in accept(). The jump allowance scales with the time since
  // the previous judged sample, not since the reference: it grows across missing samples, but
  // not across samples this check dropped itself (else a persistent step would pass as a slew
  // after a few drops and never be re-anchored).
  ChannelVerdict judge(double x, std::uint64_t time_us) noexcept {
    // A dropped sample may carry a later time stamp than this accepted one: no allowance then.
    const double dt_s =
        time_us > previous_us_ ? static_cast<double>(time_us - previous_us_) * 1e-6 : 0.0;
    previous_us_ = time_us;
    return judge_after(x, dt_s);
  }

  // judge() for a caller that keeps the time of the previous judged sample itself and gives
  // the time since it (dt_s >= 0, s): FrameScreen does so for the required channels, which are
  // judged together on every window frame and so share it. previous_us_ is left as it was.
  ChannelVerdict judge_after(double x, double dt_s) noexcept {
    repeats_ = same_bits(x, previous_) ? repeats_ + 1 : 0;
    previous_ = x;
    if (repeats_ >= stuck_limit_) return ChannelVerdict::kStuck;
    const double allowed = limits_.max_step + limits_.max_rate_per_s * dt_s;
    // x and the reference are finite (screened), so d is finite or +-inf, never NaN.
    if (!(std::fabs(x - reference_) > allowed)) {
      jumps_ = 0;
      return ChannelVerdict::kOk;
    }
    if (jumps_ >= reanchor_after_) return ChannelVerdict::kReanchored;
    ++jumps_;
    return ChannelVerdict::kJump;
  }

  void accept(double x) noexcept {
    reference_ = x;
    jumps_ = 0;
  }

  std::uint32_t repeats() const noexcept { return repeats_; }
  std::uint32_t jumps() const noexcept { return jumps_; }

 private:
  static bool same_bits(double a, double b) noexcept {
    std::uint64_t ua = 0, ub = 0;
    std::memcpy(&ua, &a, sizeof ua);
    std::memcpy(&ub, &b, sizeof ub);
    return ua == ub;
  }

  ChannelLimits limits_{};
  std::uint32_t reanchor_after_ = 1;
  std::uint32_t stuck_limit_ = ~std::uint32_t{0};  ///< stuck_frames, or "never" when off
  double reference_ = 0.0;  ///< last accepted sample of the run
  double previous_ = 0.0;   ///< last judged sample (for the identical-run length)
  std::uint64_t previous_us_ = 0;  ///< its time (us)
  std::uint32_t repeats_ = 0;
  std::uint32_t jumps_ = 0;
};

// Validates one channel's limits (min < max, max_step > 0, rate finite and >= 0).
inline bool valid_limits(const ChannelLimits& l) noexcept {
  return l.min < l.max && l.max_step > 0.0 && l.max_rate_per_s >= 0.0 &&
         l.max_rate_per_s < std::numeric_limits<double>::infinity();
}

}  // namespace ehsa::engine
