#pragma once
// The one place the helicopter's readings become a core::SensorFrame (core/heli_channels.hpp's
// layout), as to_sensor_frame() in ehsa_sampled_model.hpp is the EHSA's: what the onboard core's
// extractors (F_fo1 / F_fo2, F_Aw1) read from the plant, a rig or a recorded flight.
#include <array>
#include <cstdint>

#include "ehsa/core/heli_channels.hpp"
#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/plant/heli/heli_model.hpp"
#include "ehsa/plant/heli/heli_plant.hpp"
#include "ehsa/plant/heli/heli_sensors.hpp"

namespace ehsa::plant {

// The frame's window bookkeeping, which the flight (not the plant) decides.
struct HeliFrameContext {
  double usage_h = 0.0;                          ///< operating time (FH)
  core::Phase phase = core::Phase::kFlight;
  std::uint16_t window_id = 0;
  std::uint8_t flags = 0;
};

// Stroke commands of the four actuators (m): the swash-plate mixing of the command for the
// three MRAs, the TRA's own.
std::array<double, kHeliActuators> stroke_commands(const HeliModel& model, const HeliCommand& cmd);

// Every reading into its channel; a channel is valid when its own reading was inside its ADC
// range (the flow also needs the temperature its map uses), the commands always. (A saturated
// orifice dP at high flow used to invalidate the whole system's channels, its filter dP too.)
core::SensorFrame to_sensor_frame(const HeliSensorFrame& s,
                                  const std::array<double, kHeliActuators>& stroke_cmd_m,
                                  const HeliFrameContext& ctx);

}  // namespace ehsa::plant
