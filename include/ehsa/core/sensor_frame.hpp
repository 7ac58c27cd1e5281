#pragma once
// One sample of a system's sensors as the PHM engine receives it: a fixed-capacity table of
// channels (value + validity bit), plus the clock, the usage clock and the operating phase.
// Plain data, SI units.
//
// Why a channel table and not one struct per source (PX4's choice). The engine's parts are
// configured, not compiled, per system: the frame screen checks a list of channel ids, each
// feature extractor reads the channel ids its configuration names, and the same engine binary
// serves seed 000's single EHSA (nine channels, ehsa_channels.hpp) and seed 001's hydraulic
// system (about 60: four tandem actuators, two pumps and their filters). Per-source structs
// would make every extractor and the screen templates over the frame type, and the link, the
// C API and the YAML configuration would need one variant per system. The table costs a fixed
// 64 doubles per frame (560 bytes), is copied by nobody on the hot path (step() takes it by
// reference), and reads as named fields where a system wants them: the EHSA's sources fill
// an EhsaSample (ehsa_channels.hpp) and pack it.
#include <cstddef>
#include <cstdint>

namespace ehsa::core {

constexpr std::size_t kMaxChannels = 64;  ///< channels per frame (the helicopter needs ~60)
using ChannelMask = std::uint64_t;        ///< one bit per channel id
static_assert(kMaxChannels <= 64, "ChannelMask holds one bit per channel");

constexpr ChannelMask channel_bit(std::size_t channel) noexcept {
  return ChannelMask{1} << channel;
}

// Phase of operation the sample belongs to: it tells the engine's segmenter which feature
// windows are running (a BIT stimulus, a flight segment).
enum class Phase : std::uint8_t { kIdle = 0, kBit = 1, kFlight = 2 };

// SensorFrame::flags.
enum FrameFlags : std::uint8_t {
  kFrameWindowEnd = 1u << 0,  ///< the last frame of its window: the window ends after it
};

struct SensorFrame {
  std::uint64_t time_us = 0;       ///< sample time since start of run (us)
  double usage_h = 0.0;            ///< accumulated operating time (flight hours): the
                                   ///< prognosis time base (features once per window)
  Phase phase = Phase::kIdle;      ///< operating phase (BIT stimulus, flight)
  std::uint8_t flags = 0;          ///< FrameFlags
  std::uint16_t window_id = 0;     ///< window counter (BIT run, flight segment): a change
                                   ///< of id or phase starts a new window
  std::uint16_t channel_count = 0; ///< channels 0 .. channel_count - 1 carry data
  ChannelMask valid = 0;           ///< bit c set: value[c] holds a sample the source vouches for
  double value[kMaxChannels] = {}; ///< channel values, in each channel's SI unit
};

}  // namespace ehsa::core
