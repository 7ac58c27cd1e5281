#pragma once
// Segmenter: cuts the screened frame stream into feature windows (BIT runs, flight segments)
// and judges each window's quality.
//
// A window is a run of accepted frames with one phase that some chain consumes and one
// window_id. It begins on its first accepted frame and ends on the first accepted frame of
// another phase or id, after a frame flagged kFrameWindowEnd, or on an explicit end() (the
// engine's end_window()): callers no longer fabricate a frame to close a BIT.
//
// A window is tainted (no feature for any chain) when a channel was re-anchored or stuck in it,
// a gap exceeded bit_max_gap_s, more than bit_max_bad_share of its samples were dropped or
// missing (inferred from the time stamps), or a chain needs the temperature and none was
// usable.
#include <cmath>
#include <cstdint>
#include <limits>

#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/engine/frame_monitor.hpp"

namespace ehsa::engine {

constexpr std::uint8_t phase_bit(core::Phase p) noexcept {
  return static_cast<std::uint8_t>(1u << static_cast<std::uint8_t>(p));
}

struct WindowSummary {
  core::Phase phase = core::Phase::kIdle;
  std::uint16_t window_id = 0;
  double usage_h = 0.0;       ///< usage clock at the window's first frame (h)
  std::uint32_t samples = 0;  ///< accepted frames
  std::uint32_t taint = 0;    ///< BitTaint causes; 0: clean
  double temperature_k = std::numeric_limits<double>::quiet_NaN();  ///< mean of the usable
                                                                    ///< temperatures (K)
  double supply_pa = std::numeric_limits<double>::quiet_NaN();  ///< mean of the usable supply
                                                                ///< pressures (Pa)
};

class Segmenter {
 public:
  // phases: phase_bit()s that open windows (never kIdle). need_temperature: a window without a
  // usable temperature is tainted (kTaintNoTemperature); need_supply the same for the supply
  // pressure (kTaintNoSupply).
  void configure(std::uint8_t phases, double sample_hz, double max_gap_s, double max_bad_share,
                 bool need_temperature, bool need_supply = false) noexcept;
  void reset() noexcept;

  bool in_window() const noexcept { return in_window_; }
  // The frame belongs to the window in progress.
  bool continues(const core::SensorFrame& f) const noexcept {
    return in_window_ && f.phase == phase_ && f.window_id == id_;
  }
  // The frame opens a window (its phase is one the chains consume).
  bool opens(const core::SensorFrame& f) const noexcept {
    return f.phase != core::Phase::kIdle && (phases_ & phase_bit(f.phase)) != 0;
  }
  std::uint32_t taint() const noexcept { return taint_; }
  const WindowSummary& current() const noexcept { return summary_; }

  void begin(const core::SensorFrame& first) noexcept;
  // A frame of the window was dropped (stuck: it was a stuck-at).
  void note_dropped(bool stuck) noexcept;
  // An accepted frame continues the window: dt_s since the last delivered frame.
  void note_continued(double dt_s, bool reanchored) noexcept {
    const double periods = dt_s * sample_hz_;
    if (periods >= 1.5) missing_ += std::round(periods) - 1.0;
    if (dt_s > max_gap_s_) taint_ |= kTaintTimeGap;
    if (reanchored) taint_ |= kTaintReanchored;
  }
  // An accepted frame was used (after begin() or note_continued()).
  void note_used() noexcept { ++summary_.samples; }
  void add_temperature(double t_k) noexcept {
    temp_sum_k_ += t_k;
    ++temp_n_;
  }
  void add_supply(double p_pa) noexcept {
    supply_sum_pa_ += p_pa;
    ++supply_n_;
  }
  // Ends the window in progress: its summary (taint decided here).
  const WindowSummary& end() noexcept;

 private:
  std::uint8_t phases_ = 0;
  double sample_hz_ = 1000.0;
  double max_gap_s_ = 0.01;
  double max_bad_share_ = 0.05;
  bool need_temperature_ = false;
  bool need_supply_ = false;
  bool in_window_ = false;
  core::Phase phase_ = core::Phase::kIdle;
  std::uint16_t id_ = 0;
  double rejected_ = 0.0;  ///< frames of the window dropped
  double missing_ = 0.0;   ///< frames of the window missing (from the time stamps)
  std::uint32_t taint_ = 0;
  double temp_sum_k_ = 0.0;
  std::uint32_t temp_n_ = 0;
  double supply_sum_pa_ = 0.0;
  std::uint32_t supply_n_ = 0;
  WindowSummary summary_{};
};

}  // namespace ehsa::engine
