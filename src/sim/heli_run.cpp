#include "ehsa/sim/heli_run.hpp"

#include <cmath>
#include <string>

#include "ehsa/plant/heli/heli_plant.hpp"
#include "ehsa/plant/heli/mission.hpp"
#include "ehsa/sim/config_error.hpp"

namespace ehsa::sim {

std::string heli_csv_header() {
  std::string h = "t_s,cmd_heave_m,cmd_lon_rad,cmd_lat_rad,heave_m,lon_rad,lat_rad";
  for (int j = 1; j <= 4; ++j) h += ",stroke" + std::to_string(j) + "_m,rod" + std::to_string(j) + "_meas_m";
  for (int k = 1; k <= 2; ++k) {
    const std::string s = "hs" + std::to_string(k);
    h += "," + s + "_supply_pa," + s + "_supply_meas_pa," + s + "_pump_outlet_pa," + s + "_hp_flow_m3_s," + s +
         "_flow_meas_m3_s," + s + "_filter_dp_pa," + s + "_filter_dp_meas_pa," + s + "_return_pa," + s + "_reservoir_m3," +
         s + "_temp_k," + s + "_hp_clogging";
  }
  return h + "\n";
}

HeliRunSummary run_heli_scenario(plant::HeliParams p, const std::string& scenario, const HeliRunOptions& options,
                                 std::ostream& o) {
  if (options.csv_digits < 1 || options.csv_digits > 17)
    throw ConfigError("run", 0, 0, "csv_digits", "value " + std::to_string(options.csv_digits) + " outside [1, 17]");
  if (options.every < 1)
    throw ConfigError("run", 0, 0, "every", "value " + std::to_string(options.every) + " outside [1, inf)");
  const plant::HeliScenario sc = plant::heli_scenario(scenario);
  const double t_end = options.duration_s > 0.0 ? options.duration_s : sc.mission.duration_s();
  p.condition = plant::condition_params_of(sc.condition);
  plant::HeliPlant plant(p, options.seed);
  plant::HeliSlowStateSettings slow;
  slow.advance = true;
  plant.set_slow_states(slow);
  const double dt = p.controller.sample_period_s;
  const long n = std::lround(t_end / dt);
  o.precision(options.csv_digits);
  o << heli_csv_header();
  for (long k = 0; k < n; ++k) {
    plant::HeliInputs in;
    in.command = sc.mission.command(static_cast<double>(k) * dt);
    in.fuel_temp_k = sc.fuel_temp_k;
    in.loads_on = sc.loads_on;
    const plant::HeliSensorFrame f = plant.step(in);
    if ((k + 1) % options.every != 0) continue;
    const plant::HeliTruth& t = plant.truth();
    const plant::HeliCommand& cmd = in.command;
    o << t.time_s << ',' << cmd.heave_m << ',' << cmd.lon_rad << ',' << cmd.lat_rad << ',' << t.heave_m << ',' << t.lon_rad
      << ',' << t.lat_rad;
    for (std::size_t j = 0; j < 4; ++j) o << ',' << t.actuator[j].stroke_m << ',' << f.actuator[j].rod_m;
    for (std::size_t s = 0; s < 2; ++s) {
      const plant::HeliSystemTruth& st = t.system[s];
      o << ',' << st.supply_pa << ',' << f.system[s].supply_pa << ',' << st.outlet_pa << ',' << st.hp_flow_m3_s << ','
        << f.system[s].flow_m3_s << ',' << st.hp_dp_pa << ',' << f.system[s].filter_dp_pa << ',' << st.return_pa << ','
        << st.reservoir_m3 << ',' << st.oil_temp_k << ',' << st.hp_clogging;
    }
    o << '\n';
  }
  HeliRunSummary r;
  r.samples = plant.samples();
  r.sim_time_s = plant.time_s();
  r.stats = plant.stats();
  return r;
}

}  // namespace ehsa::sim
