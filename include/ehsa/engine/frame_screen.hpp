#pragma once
// FrameScreen: the first stage of the engine. Checks every frame against the channel list of
// FrameChecks (frame_monitor.hpp) and the clocks, before anything downstream sees it.
//
// Order (a dropped frame is counted under the first check that failed): validity bits of the
// required channels, finite values (required channels and usage_h), the clock (time_us must
// increase), the usage clock (>= usage_min_h, non-decreasing, re-anchored after
// reanchor_after rejections in a row), the range of the required channels; then, for a frame
// that continues the window in progress, stuck-at and jump against the window's own samples.
// Auxiliary channels (the oil temperature) are judged separately (judge_auxiliary()): a
// doubtful value is flagged and left out, the frame stays.
//
// O(channels) per frame, no allocation, no exceptions, no clock.
#include <cstdint>

#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/engine/capacity.hpp"
#include "ehsa/engine/frame_monitor.hpp"

namespace ehsa::engine {

struct ScreenVerdict {
  core::Status status = core::Status::kOk;  ///< kOk: accepted; else why it was dropped
  std::uint32_t bits = 0;                   ///< HealthBits raised by the checks
  core::ChannelMask channels = 0;           ///< channels behind those bits
  bool reanchored = false;                  ///< a channel or the usage clock was re-anchored
  double dt_s = 0.0;  ///< accepted frames: time since the last frame delivered (dropped ones
                      ///< count as delivered), 0 for the first frame (s)
};

class FrameScreen {
 public:
  // Validates the list (ids < kMaxChannels and distinct, limits valid, a required channel at
  // least) and the clock limits. On failure nothing changes.
  core::Status configure(const FrameChecks& checks, double sample_hz,
                         double max_time_gap_factor) noexcept;
  static core::Status validate(const FrameChecks& checks) noexcept;
  void reset() noexcept;

  // Screens a frame. continues_window: it belongs to the window in progress (its jump and
  // stuck-at checks run). An accepted frame moves the clocks; a dropped one only the
  // delivered-frame time (unless its clock is the problem) and the checks' memory.
  ScreenVerdict screen(const core::SensorFrame& f, bool continues_window) noexcept;

  // A window starts on this (accepted) frame: the required channels' reference values.
  void start_window(const core::SensorFrame& f) noexcept;

  // Judges the auxiliary channel with list index `index` on an accepted window frame: true when
  // its value can be used. A channel whose validity bit is clear is not judged (the source has
  // none): false, nothing flagged. Else a doubtful value raises kHealthOilTempRejected and its
  // channel bit.
  bool judge_auxiliary(std::uint32_t index, const core::SensorFrame& f, std::uint32_t& bits,
                       core::ChannelMask& channels) noexcept;

  // List index of channel id `channel`, or -1.
  int index_of(std::uint8_t channel) const noexcept;
  const FrameChecks& checks() const noexcept { return checks_; }

 private:
  core::Status judge_window(const core::SensorFrame& f, ScreenVerdict& v) noexcept;

  FrameChecks checks_{};
  double sample_hz_ = 1000.0;
  double max_time_gap_factor_ = 3.0;
  core::ChannelMask required_ = 0;
  ChannelMonitor monitors_[kMaxScreenedChannels];
  bool have_aux_[kMaxScreenedChannels] = {};  ///< auxiliary monitor has a reference in the window
  std::uint64_t last_time_us_ = 0;
  std::uint64_t delivered_us_ = 0;     ///< latest frame since then, dropped ones too (us)
  bool have_time_ = false;
  double last_usage_h_ = 0.0;          ///< usage of the last accepted frame (h)
  bool have_usage_ = false;
  std::uint32_t usage_rejections_ = 0; ///< consecutive frames dropped for decreasing usage
};

}  // namespace ehsa::engine
