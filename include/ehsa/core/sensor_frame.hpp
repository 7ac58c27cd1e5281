#pragma once
// One sample of the legacy EHSA sensors (seed 000 section 2.1), as the plant or a rig delivers
// it to the PHM engine. Plain data, SI units. This type is the only thing the plant and the
// core share: the plant fills it, the engine reads it (ARCHITECTURE.md, data flow).
#include <cstdint>

namespace ehsa::core {

// Bit i of SensorFrame::valid set means channel i holds a sample the source vouches for.
enum SensorChannel : std::uint32_t {
  kChPosCmd = 0,
  kChPos,
  kChSpool,
  kChCurrent,
  kChDp,
  kChP1,
  kChP2,
  kChOilTemp,
  kChSupply,
  kChannelCount
};
constexpr std::uint32_t channel_bit(SensorChannel c) noexcept { return 1u << c; }
constexpr std::uint32_t kAllChannels = (1u << kChannelCount) - 1u;

// Phase of operation the sample belongs to, so features know when a BIT stimulus runs.
enum class Phase : std::uint8_t { kIdle = 0, kBit = 1, kFlight = 2 };

struct SensorFrame {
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
  std::uint32_t valid = kAllChannels;  ///< validity bit per SensorChannel
  Phase phase = Phase::kIdle;   ///< operating phase (BIT stimulus running or not)
  std::uint16_t bit_id = 0;     ///< BIT run counter, increments per pre/post-flight test
  double usage_h = 0.0;         ///< accumulated operating time at this sample (flight hours):
                                ///< the prognosis time base (features once per BIT/flight)
};

}  // namespace ehsa::core
