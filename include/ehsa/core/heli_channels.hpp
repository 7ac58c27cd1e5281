#pragma once
// The helicopter hydraulic system's sensors (seed 001 sec. 2 legacy set plus solution 01's
// additions; HELICOPTER.md 1.1 "Sensors") as one configuration of the channel frame
// (sensor_frame.hpp), as ehsa_channels.hpp is the EHSA's: per hydraulic system k = 0, 1 (HS01,
// HS02) five channels, then per actuator j = 0..3 (MRA1-3, TRA) twelve, 58 in all (of 64).
// Valve a of every actuator is on HS01, valve b on HS02; chamber pair 1-2 is half a, 3-4 half b.
// The plant side packs HeliSensorFrame readings into these ids (plant/heli); the core's
// extractors name them in their configurations (features/filter_resistance.hpp for F_fo1 /
// F_fo2, features/window_extractors.hpp's pressure gain for F_Aw1).
#include <cstdint>

#include "ehsa/core/sensor_frame.hpp"

namespace ehsa::core::heli {

inline constexpr int kSystems = 2;
inline constexpr int kActuators = 4;

enum SystemChannel : std::uint8_t {
  kSupply = 0,  ///< supply pressure downstream of the HP filter (Pa)
  kFilterDp,    ///< HP filter differential pressure (Pa)
  kOrificeDp,   ///< virtual flow sensor's orifice differential pressure (Pa)
  kFlow,        ///< virtual flow sensor's flow from its offline map (m^3/s)
  kOilTemp,     ///< tank temperature (K)
  kSystemChannelCount
};

enum ActuatorChannel : std::uint8_t {
  kPosCmd = 0,  ///< stroke command from the flight control computer (m)
  kRod,         ///< rod LVDT (m)
  kSpoolA,      ///< valve a (HS01) spool LVDT (m)
  kSpoolB,      ///< valve b (HS02) spool LVDT (m)
  kCurrentA,    ///< valve a drive current (A)
  kCurrentB,    ///< valve b drive current (A)
  kDpA,         ///< half a chamber differential pressure p1 - p2 (Pa), solution 01
  kDpB,         ///< half b chamber differential pressure p3 - p4 (Pa), solution 01
  kP1,          ///< chamber pressures (Pa)
  kP2,
  kP3,
  kP4,
  kActuatorChannelCount
};

inline constexpr std::uint8_t kActuatorBase = kSystems * kSystemChannelCount;
inline constexpr std::uint8_t kChannelCount =
    static_cast<std::uint8_t>(kActuatorBase + kActuators * kActuatorChannelCount);
static_assert(kChannelCount <= kMaxChannels, "the helicopter's channels fit one frame");

constexpr std::uint8_t system_channel(int k, SystemChannel c) noexcept {
  return static_cast<std::uint8_t>(k * kSystemChannelCount + c);
}
constexpr std::uint8_t actuator_channel(int j, ActuatorChannel c) noexcept {
  return static_cast<std::uint8_t>(kActuatorBase + j * kActuatorChannelCount + c);
}
static_assert(system_channel(kSystems - 1, kOilTemp) + 1 == kActuatorBase &&
                  actuator_channel(kActuators - 1, kP4) + 1 == kChannelCount,
              "ids are contiguous: 0..57");
constexpr ChannelMask kAllChannels = (ChannelMask{1} << kChannelCount) - 1u;

}  // namespace ehsa::core::heli
