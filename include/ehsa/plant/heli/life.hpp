#pragma once
// Life histories through flight windows (HELICOPTER.md 3.7): each flight is represented by a
// short window of the fast plant (HeliPlant, one mission segment with enough flow), the slow
// states frozen for the ODE inside the window (hold_condition); the window's wear, debris and
// sliding integrals are scaled to the flight's duration (usage_scale) and handed to the ODE at
// its end, so 500 FH cost minutes of CPU instead of hours. One plant runs across the windows
// (no start-up transient per flight); the slow states move only between windows.
//
// Drawn flights (3.7 campaign steps 1-2, the default): per history a generator of its own
// (stream kLifeFlightStream + history, so a history's flights never depend on which other
// histories run or on the number of jobs) draws for every flight its duration (uniform over
// [min, max] FH), the ground temperature (normal, clipped), one mission segment from the pool
// (hover, cruise, manoeuvre turn; each with its altitude) and the vibration level (a factor on
// the N_b/rev load, the frame sine and the broadband motion); the segment's window follows a
// short transition from the previous flight's trim, counted once (transition_s). The temperature at the segment's
// altitude follows the ISA lapse (6.5 K/km); it is the heat exchanger's sink and the oil's start
// temperature for the flight. Accelerated histories multiply the wear (acceleration). The HP
// element is replaced when its clogging reaches replace_hp_clogging: the deposit leaves the
// ledger as removed, the pump's worn volume stays.
#include <cstdint>
#include <string>
#include <vector>

#include "ehsa/plant/heli/mission.hpp"
#include "ehsa/plant/heli/params.hpp"

namespace ehsa::plant {

inline constexpr std::uint64_t kLifeFlightStream = 0xf117ULL;
inline constexpr double kIsaLapseK_m = 0.0065;  ///< troposphere lapse rate (K/m) [R] ISA

// One entry of the segment pool: a mission segment and the altitude it is flown at.
struct PoolSegment {
  MissionSegment segment;
  double altitude_m = 0.0;
};
// The reference pool: hover (150 m), forward-flight cruise (1000 m), manoeuvre turn (600 m) [E].
std::vector<PoolSegment> reference_segment_pool();
// `from`'s trim (held from t = 0, no activity of its own) blended into `to` over a raised cosine
// of ramp_s, `to` then held for hold_s (past it, it continues: HeliMission::command). The flights'
// windows and the campaign's reference runs start this way.
HeliMission segment_transition(const MissionSegment& from, const MissionSegment& to, double ramp_s,
                               double hold_s = 1e9);

struct LifeSettings {
  double flight_hours = 500.0;     ///< total FH of the history
  double window_s = 0.5;           ///< fast-plant window per flight
  double acceleration = 1.0;       ///< wear multiplier (accelerated histories)
  std::uint64_t seed = 1;
  std::uint64_t history = 0;       ///< index of the history: its own flight and plant streams
  bool drawn_flights = true;       ///< false: fixed flights of flight_duration_h on `scenario`
  // Fixed flights
  double flight_duration_h = 1.5;  ///< one flight [E] HELICOPTER.md 3.7: 1-2.5 FH
  const char* scenario = "forward-flight";  ///< the window's mission: its usage stands for the whole flight
  // Drawn flights [E] HELICOPTER.md 3.7
  double min_flight_h = 1.0, max_flight_h = 2.5;
  double ground_temp_mean_k = 288.15, ground_temp_sd_k = 10.0;  ///< ISA sea level, +/- 10 K
  double ground_temp_min_k = 233.15, ground_temp_max_k = 323.15;  ///< -40 C .. +50 C clip
  double vibration_min = 0.7, vibration_max = 1.3;  ///< factor on the rotor's vibration and N_b/rev load
  std::vector<PoolSegment> pool = reference_segment_pool();
  double replace_hp_clogging = 0.9;  ///< c_EoL (HELICOPTER.md 7): HP element replaced at this clogging
  // Before each drawn window: the 50 ms trim change from the previous segment and the loops'
  // settling (time constant 40 ms), flown with their usage counted once, not scaled to the
  // flight (scaled with it, the transitions added 40 % to MRA1's piston-seal wear over 15 drawn
  // FH at 0.2 s windows).
  double transition_s = 0.1;
  // Drawn flights: the history's first flight flies this much more before its first window,
  // unobserved, its usage counted once as the transition's: the plant leaves its rest state
  // (pressurised, at the first segment's trim, loads off) for the flight. Flown observed, that
  // start-up put HS01's control chamber below zero and its pump on the relief valve for 0.6 s of
  // the first baseline window (seed 4, history 0). The cause, P_c's absolute tolerance wider
  // than its cavitation gate, is fixed in HeliModel::state_scale (include/ehsa/plant/README.md);
  // the start-up stays, so that no window sees the loops leave the rest state.
  double startup_s = 1.0;
  // Feature windows (HELICOPTER.md 3.7 step 3): each flight's fast-plant time is this many
  // windows of window_s, back to back, the flight's usage spread over all of them; the first
  // flight after each HP element installation (the first flight of the history included) flies
  // install_windows instead, the detector's baseline on a clean element (its 100 windows). With
  // an observer, each window's samples and its end are reported (LifeObserver).
  int windows_per_flight = 1;
  int install_windows = 1;
  // The pool entry every drawn flight's windows fly (-1: the drawn segment). A feature that
  // needs flow (the filter's, HELICOPTER.md 3.7 step 3: "segments with enough flow") reads the
  // flight's manoeuvre; the drawn segment and its draws stay in the record. The windows' usage
  // stands for the flight's, so the flight's wear is then the manoeuvre's: the filter's debris
  // comes from the pump (constant sliding at constant shaft speed), the seals' wear rises.
  int window_segment = -1;
};

struct FlightRecord {
  double fh = 0.0;                 ///< flight hours at the end of the flight
  double duration_h = 0.0;         ///< this flight
  double ground_temp_k = 0.0;      ///< drawn (fixed flights: the scenario's oil temperature)
  double ambient_temp_k = 0.0;     ///< at the segment's altitude, ISA lapse
  double vibration_scale = 1.0;
  std::string segment;             ///< the pool segment flown (fixed: the scenario's first)
  double hp_clogging = 0.0;        ///< HS01
  double hp_deposit_m3 = 0.0;      ///< HS01 solid deposit
  double pump_worn_m3 = 0.0;       ///< pump 1
  double seal_worn_m3 = 0.0;       ///< MRA1 piston seal A
  double ledger_balance_m3 = 0.0;  ///< HS01 produced - (HP + removed + LP + fines), round-off
  double ledger_produced_m3 = 0.0; ///< HS01 produced (seals + pump)
  double oil_temp_k = 0.0;
  bool hp_replaced = false;        ///< HS01's HP element replaced after this flight
};

class HeliPlant;
struct HeliInputs;
struct HeliSensorFrame;

// Where a window sample sits in the life.
struct LifeWindow {
  long flight = 0;           ///< 0-based
  int window = 0;            ///< within the flight, 0-based
  int windows = 1;           ///< this flight's window count
  double usage_h = 0.0;      ///< FH at the flight's start: the slow states the window flies on
  double duration_h = 0.0;   ///< the flight's duration (FH)
  bool after_install = false;  ///< the first flight on a new HP element (HS01)
};

// What a campaign sees of a life while it is flown: every fast-plant sample of each feature
// window (not the transitions), each window's end, and each flight's record once the slow states
// moved. on_flight_end returning false ends the life after that flight (e.g. at the truth end of
// life); the record is kept.
class LifeObserver {
 public:
  virtual ~LifeObserver() = default;
  virtual void on_sample(const HeliPlant& plant, const HeliInputs& in, const HeliSensorFrame& s,
                         const LifeWindow& w, bool first_of_window) = 0;
  virtual void on_window_end(const LifeWindow& w) = 0;
  virtual bool on_flight_end(const FlightRecord& r) = 0;
};

// Runs the history; one record per flight. Throws SolverError if CVODE fails and
// ParameterError for settings out of range.
std::vector<FlightRecord> run_life(const HeliParams& p, const LifeSettings& s,
                                   LifeObserver* observer = nullptr);

}  // namespace ehsa::plant
