#pragma once
// The reference EHSA's legacy sensors (seed 000 sec. 2.1) as one configuration of the channel
// frame (sensor_frame.hpp): channel ids 0..8, and EhsaSample, the same sample with named
// fields, for the plant, the rig link's version-1 frame and the tests. pack()/unpack() convert
// between the two without changing a bit of any value.
#include <cstdint>

#include "ehsa/core/sensor_frame.hpp"

namespace ehsa::core {

enum EhsaChannel : std::uint8_t {
  kChPosCmd = 0,  ///< position command from the flight control computer (m)
  kChPos,         ///< rod LVDT (m)
  kChSpool,       ///< servo-valve spool LVDT (m)
  kChCurrent,     ///< servo-valve torque-motor current (A)
  kChDp,          ///< differential pressure p1 - p2 (Pa)
  kChP1,          ///< chamber 1 pressure where fitted (Pa)
  kChP2,          ///< chamber 2 pressure where fitted (Pa)
  kChOilTemp,     ///< oil temperature (K)
  kChSupply,      ///< supply pressure (Pa)
  kEhsaChannelCount
};
constexpr ChannelMask kEhsaAllChannels = (ChannelMask{1} << kEhsaChannelCount) - 1u;

struct EhsaSample {
  std::uint64_t time_us = 0;    ///< sample time since start of run (us)
  double pos_cmd_m = 0.0;       ///< position command from the flight control computer (m)
  double pos_m = 0.0;           ///< rod LVDT (m)
  double spool_m = 0.0;         ///< servo-valve spool LVDT (m)
  double current_a = 0.0;       ///< servo-valve torque-motor current (A)
  double dp_pa = 0.0;           ///< differential pressure p1 - p2 (Pa)
  double p1_pa = 0.0;           ///< chamber 1 pressure where fitted (Pa)
  double p2_pa = 0.0;           ///< chamber 2 pressure where fitted (Pa)
  double oil_temp_k = 313.15;   ///< oil temperature (K)
  double supply_pa = 20.7e6;    ///< supply pressure (Pa)
  std::uint32_t valid = static_cast<std::uint32_t>(kEhsaAllChannels);  ///< bit per EhsaChannel
  Phase phase = Phase::kIdle;   ///< operating phase (BIT stimulus running or not)
  std::uint8_t flags = 0;       ///< FrameFlags
  std::uint16_t bit_id = 0;     ///< BIT run counter, increments per pre/post-flight test
  double usage_h = 0.0;         ///< accumulated operating time at this sample (flight hours)
};

// The EHSA sample as a channel frame (channel_count = kEhsaChannelCount; the other channels
// stay 0 and invalid).
inline void pack(const EhsaSample& s, SensorFrame& f) noexcept {
  f.time_us = s.time_us;
  f.usage_h = s.usage_h;
  f.phase = s.phase;
  f.flags = s.flags;
  f.window_id = s.bit_id;
  f.channel_count = kEhsaChannelCount;
  f.valid = static_cast<ChannelMask>(s.valid) & kEhsaAllChannels;
  f.value[kChPosCmd] = s.pos_cmd_m;
  f.value[kChPos] = s.pos_m;
  f.value[kChSpool] = s.spool_m;
  f.value[kChCurrent] = s.current_a;
  f.value[kChDp] = s.dp_pa;
  f.value[kChP1] = s.p1_pa;
  f.value[kChP2] = s.p2_pa;
  f.value[kChOilTemp] = s.oil_temp_k;
  f.value[kChSupply] = s.supply_pa;
}
inline SensorFrame pack(const EhsaSample& s) noexcept {
  SensorFrame f;
  pack(s, f);
  return f;
}

// The EHSA channels of a frame by name (validity bits above kEhsaChannelCount are dropped).
inline EhsaSample unpack_ehsa(const SensorFrame& f) noexcept {
  EhsaSample s;
  s.time_us = f.time_us;
  s.usage_h = f.usage_h;
  s.phase = f.phase;
  s.flags = f.flags;
  s.bit_id = f.window_id;
  s.valid = static_cast<std::uint32_t>(f.valid & kEhsaAllChannels);
  s.pos_cmd_m = f.value[kChPosCmd];
  s.pos_m = f.value[kChPos];
  s.spool_m = f.value[kChSpool];
  s.current_a = f.value[kChCurrent];
  s.dp_pa = f.value[kChDp];
  s.p1_pa = f.value[kChP1];
  s.p2_pa = f.value[kChP2];
  s.oil_temp_k = f.value[kChOilTemp];
  s.supply_pa = f.value[kChSupply];
  return s;
}

}  // namespace ehsa::core
