#include "ehsa/plant/heli/heli_frame.hpp"

#include <cmath>

namespace ehsa::plant {

namespace hc = ehsa::core::heli;

std::array<double, kHeliActuators> stroke_commands(const HeliModel& model, const HeliCommand& cmd) {
  const std::array<double, 3> z = swash_mix(model.swash(), {cmd.heave_m, cmd.lon_rad, cmd.lat_rad});
  return {z[0], z[1], z[2], cmd.tra_m};
}

core::SensorFrame to_sensor_frame(const HeliSensorFrame& s,
                                  const std::array<double, kHeliActuators>& stroke_cmd_m,
                                  const HeliFrameContext& ctx) {
  static_assert(kHeliSystems == hc::kSystems && kHeliActuators == hc::kActuators,
                "the channel table's counts are the plant's");
  core::SensorFrame f;
  f.time_us = static_cast<std::uint64_t>(std::llround(s.t_s * 1.0e6));
  f.usage_h = ctx.usage_h;
  f.phase = ctx.phase;
  f.flags = ctx.flags;
  f.window_id = ctx.window_id;
  f.channel_count = hc::kChannelCount;
  f.valid = 0;
  auto set = [&f](std::uint8_t ch, double v, bool ok) {
    f.value[ch] = v;
    if (ok) f.valid |= core::channel_bit(ch);
  };
  for (int k = 0; k < kHeliSystems; ++k) {
    const HeliSystemReadings& r = s.system[static_cast<std::size_t>(k)];
    set(hc::system_channel(k, hc::kSupply), r.supply_pa, r.supply_valid);
    set(hc::system_channel(k, hc::kFilterDp), r.filter_dp_pa, r.filter_dp_valid);
    set(hc::system_channel(k, hc::kOrificeDp), r.orifice_dp_pa, r.orifice_dp_valid);
    set(hc::system_channel(k, hc::kFlow), r.flow_m3_s, r.flow_valid);
    set(hc::system_channel(k, hc::kOilTemp), r.oil_temp_k, r.oil_temp_valid);
  }
  for (int j = 0; j < kHeliActuators; ++j) {
    const auto js = static_cast<std::size_t>(j);
    const HeliActuatorReadings& r = s.actuator[js];
    set(hc::actuator_channel(j, hc::kPosCmd), stroke_cmd_m[js], true);
    set(hc::actuator_channel(j, hc::kRod), r.rod_m, r.rod_valid);
    set(hc::actuator_channel(j, hc::kSpoolA), r.spool_m[0], r.spool_valid[0]);
    set(hc::actuator_channel(j, hc::kSpoolB), r.spool_m[1], r.spool_valid[1]);
    set(hc::actuator_channel(j, hc::kCurrentA), r.current_a[0], r.current_valid[0]);
    set(hc::actuator_channel(j, hc::kCurrentB), r.current_a[1], r.current_valid[1]);
    set(hc::actuator_channel(j, hc::kDpA), r.chamber_dp_pa[0], r.chamber_dp_valid[0]);
    set(hc::actuator_channel(j, hc::kDpB), r.chamber_dp_pa[1], r.chamber_dp_valid[1]);
    set(hc::actuator_channel(j, hc::kP1), r.chamber_pa[0], r.chamber_valid[0]);
    set(hc::actuator_channel(j, hc::kP2), r.chamber_pa[1], r.chamber_valid[1]);
    set(hc::actuator_channel(j, hc::kP3), r.chamber_pa[2], r.chamber_valid[2]);
    set(hc::actuator_channel(j, hc::kP4), r.chamber_pa[3], r.chamber_valid[3]);
  }
  return f;
}

}  // namespace ehsa::plant
