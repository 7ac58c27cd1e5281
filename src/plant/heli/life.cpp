#include "ehsa/plant/heli/life.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ehsa/core/rng.hpp"
#include "ehsa/plant/errors.hpp"
#include "ehsa/plant/heli/heli_plant.hpp"
#include "ehsa/plant/heli/slow_states.hpp"

namespace ehsa::plant {

namespace {

void check_setting(const char* name, double v, double lo, double hi, const char* unit) {
  if (!(v >= lo && v <= hi)) reject_param_value(std::string("life.") + name, v, ParamInfo{lo, hi, unit, "-"});
}

// The flight's window of the fast plant: the previous segment's trim blended into this one's
// over a 50 ms raised cosine (no command step at the flight boundary for the loops to pass on).
HeliMission window_mission(const MissionSegment& previous, const MissionSegment& next, double window_s) {
  return segment_transition(previous, next, std::min(0.05, 0.25 * window_s), window_s);
}

}  // namespace

HeliMission segment_transition(const MissionSegment& from, const MissionSegment& to, double ramp_s, double hold_s) {
  MissionSegment a = from, b = to;
  a.duration_s = 0.0;
  b.duration_s = hold_s;
  b.ramp_s = ramp_s;
  return HeliMission{{a, b}};
}

std::vector<PoolSegment> reference_segment_pool() {
  std::vector<PoolSegment> pool;
  for (const char* name : {"hover", "forward-flight", "manoeuvre"}) {
    const HeliScenario sc = heli_scenario(name);
    // The manoeuvre's turn (its second segment) is the pool's high-activity entry.
    const MissionSegment& seg = sc.mission.segments[std::string(name) == "manoeuvre" ? 1 : 0];
    const double alt = std::string(name) == "hover" ? 150.0 : (std::string(name) == "forward-flight" ? 1000.0 : 600.0);
    pool.push_back({seg, alt});
  }
  return pool;
}

std::vector<FlightRecord> run_life(const HeliParams& p, const LifeSettings& s, LifeObserver* observer) {
  check_setting("flight_hours", s.flight_hours, 1e-3, 1e6, "FH");
  check_setting("window_s", s.window_s, p.controller.sample_period_s, 3600.0, "s");
  check_setting("acceleration", s.acceleration, 1e-3, 1e6, "-");
  if (s.drawn_flights) {
    check_setting("min_flight_h", s.min_flight_h, 0.01, 24.0, "FH");
    check_setting("max_flight_h", s.max_flight_h, s.min_flight_h, 24.0, "FH");
    check_setting("vibration_max", s.vibration_max, s.vibration_min, 10.0, "-");
    check_setting("vibration_min", s.vibration_min, 0.0, s.vibration_max, "-");
    check_setting("pool_size", static_cast<double>(s.pool.size()), 1.0, 1e6, "-");
    check_setting("transition_s", s.transition_s, 0.0, 60.0, "s");
    check_setting("startup_s", s.startup_s, 0.0, 60.0, "s");
    check_setting("window_segment", s.window_segment, -1.0, static_cast<double>(s.pool.size()) - 1.0, "-");
  } else {
    check_setting("flight_duration_h", s.flight_duration_h, 0.01, 24.0, "FH");
  }
  check_setting("windows_per_flight", s.windows_per_flight, 1.0, 1e4, "-");
  check_setting("install_windows", s.install_windows, 1.0, 1e4, "-");
  const HeliScenario sc = heli_scenario(s.scenario);
  // A 500 FH history at the reference cap of 500 CVODE steps per sample stopped once near
  // 466 FH (CV_TOO_MUCH_WORK in one sample of a forward-flight window, cause not yet found);
  // with 20000 it completes. The cap bounds the cost of a sample, not the result, so a life
  // raises it.
  HeliParams q = p;
  q.integrator.max_steps_per_sample = std::max(q.integrator.max_steps_per_sample, 20000);
  if (!s.drawn_flights) q.condition = condition_params_of(sc.condition);
  const std::uint64_t plant_seed = s.seed ^ (0x9e3779b97f4a7c15ULL * (s.history + 1));
  HeliPlant plant(q, s.drawn_flights ? plant_seed : s.seed);
  ehsa::core::Rng draws(s.seed, kLifeFlightStream + s.history);
  const double dt = p.controller.sample_period_s;
  const long window = std::max(1L, std::lround(s.window_s / dt));
  HeliSlowStateSettings slow;
  slow.advance = true;
  slow.hold_condition = true;
  std::vector<FlightRecord> out;
  const long fixed_flights = std::max(1L, std::lround(s.flight_hours / s.flight_duration_h));
  out.reserve(s.drawn_flights ? static_cast<std::size_t>(s.flight_hours / s.min_flight_h + 1.0)
                              : static_cast<std::size_t>(fixed_flights));
  MissionSegment previous = s.drawn_flights ? s.pool.front().segment : sc.mission.segments.front();
  double fh = 0.0;
  bool installed = true;  // the history starts on a new HP element
  for (long f = 0;; ++f) {
    FlightRecord r;
    HeliMission mission;
    HeliInputs in;
    in.loads_on = s.drawn_flights || sc.loads_on;
    if (s.drawn_flights) {
      if (fh >= s.flight_hours * (1.0 - 1e-12)) break;
      // Fixed draw order per flight: duration, ground temperature, segment, vibration.
      r.duration_h = std::min(draws.uniform(s.min_flight_h, s.max_flight_h), s.flight_hours - fh);
      r.ground_temp_k = std::clamp(draws.normal(s.ground_temp_mean_k, s.ground_temp_sd_k), s.ground_temp_min_k,
                                   s.ground_temp_max_k);
      const auto pick = std::min(s.pool.size() - 1, static_cast<std::size_t>(draws.uniform() * static_cast<double>(s.pool.size())));
      r.vibration_scale = draws.uniform(s.vibration_min, s.vibration_max);
      const PoolSegment& drawn = s.pool[pick];
      r.segment = drawn.segment.name;
      const PoolSegment& seg = s.window_segment >= 0 ? s.pool[static_cast<std::size_t>(s.window_segment)] : drawn;
      r.ambient_temp_k = r.ground_temp_k - kIsaLapseK_m * seg.altitude_m;
      mission = window_mission(previous, seg.segment, s.transition_s + s.window_s);
      previous = seg.segment;
      HeliParams v = plant.params();
      v.rotor.oscillatory_force_n = q.rotor.oscillatory_force_n * r.vibration_scale;
      v.rotor.vibration_amplitude_m = q.rotor.vibration_amplitude_m * r.vibration_scale;
      v.rotor.broadband_sd_m = q.rotor.broadband_sd_m * r.vibration_scale;
      plant.set_params(v);  // from the window's first sample (CVODE reinitialised there)
      // The oil starts the flight at the ambient temperature (cold soak on the ground; the
      // lump's 260 s time constant keeps it near there over a window) and the exchanger sinks
      // to it.
      for (int k = 0; k < kHeliSystems; ++k) plant.set_oil_temperature(k, std::clamp(r.ambient_temp_k, 200.0, 450.0));
      in.fuel_temp_k = std::clamp(r.ambient_temp_k, 200.0, 450.0);
    } else {
      if (f >= fixed_flights) break;
      r.duration_h = s.flight_duration_h;
      r.ground_temp_k = r.ambient_temp_k = sc.condition.temp_k[0];
      r.segment = sc.mission.segments.front().name;
      mission = sc.mission;
      in.fuel_temp_k = sc.fuel_temp_k;
    }
    const double start_fh = fh;
    fh += r.duration_h;
    plant.commit_condition();  // the flight's start temperature
    // Drawn flights: the trim change from the previous flight's segment and the loops' settling
    // are flown first and counted once (usage scale 1 times the acceleration: they happen once,
    // not all flight long);
    // then each window sample stands for (flight duration / window) of the flight's usage.
    const long transition = s.drawn_flights ? std::lround((s.transition_s + (f == 0 ? s.startup_s : 0.0)) / dt) : 0;
    LifeWindow lw;
    lw.flight = f;
    lw.after_install = installed;
    lw.windows = installed ? s.install_windows : s.windows_per_flight;
    lw.usage_h = start_fh;
    lw.duration_h = r.duration_h;
    installed = false;
    const long flown = window * lw.windows;
    slow.usage_scale = s.acceleration;
    plant.set_slow_states(slow);
    for (long i = 0; i < transition + flown; ++i) {
      if (i == transition) {
        slow.usage_scale = s.acceleration * r.duration_h * 3600.0 / (static_cast<double>(flown) * dt);
        plant.set_slow_states(slow);
      }
      // Past the window mission's end its segment continues (HeliMission::command).
      in.command = mission.command(static_cast<double>(i) * dt);
      const HeliSensorFrame& sample = plant.step(in);
      if (observer == nullptr || i < transition) continue;
      const long k = i - transition;
      lw.window = static_cast<int>(k / window);
      observer->on_sample(plant, in, sample, lw, k % window == 0);
      if (k % window == window - 1) observer->on_window_end(lw);
    }
    // Between flights: the slow states move. The temperature is the window's (the lump
    // follows the fast heat, not scaled).
    plant.commit_condition();
    const HeliSlowStates& st = plant.slow_states();
    const HeliCondition& c = plant.condition();
    r.fh = s.drawn_flights ? fh : static_cast<double>(f + 1) * s.flight_duration_h;
    r.hp_clogging = c.hp_clogging[0];
    r.hp_deposit_m3 = st.ledger(0).hp_m3;
    r.pump_worn_m3 = st.pump_worn_m3(0);
    r.seal_worn_m3 = c.seal_worn_m3[0][0];
    r.ledger_balance_m3 = st.ledger(0).balance_m3();
    r.ledger_produced_m3 = st.ledger(0).produced_actuator_m3 + st.ledger(0).produced_pump_m3;
    r.oil_temp_k = c.temp_k[0];
    for (int k = 0; k < kHeliSystems; ++k) {
      if (c.hp_clogging[static_cast<std::size_t>(k)] < s.replace_hp_clogging) continue;
      plant.replace_hp_filter(k);
      if (k == 0) r.hp_replaced = true;
    }
    plant.commit_condition();
    installed = r.hp_replaced;
    out.push_back(r);
    if (observer != nullptr && !observer->on_flight_end(out.back())) break;
  }
  return out;
}

}  // namespace ehsa::plant
