#pragma once
// Seed 001's helicopter hydraulic system as a sampled plant: HeliModel (112 states) on the
// generic driver SampledPlant (sampled_plant.hpp) through HeliSampledModel
// (heli_sampled_model.hpp), behind a pimpl as EhsaPlant, so this header needs neither SUNDIALS
// nor Eigen. One step() advances exactly one sample period: the driver applies profiles
// (on the condition.* fields), the model runs its four position loops (on the rod LVDT
// readings or the true strokes, controller.loop_feedback) with force equalisation and draws
// the rotor loads and frame vibration, the driver holds the valve currents and the plate load
// first-order across the sample and integrates, then the truth is filled (every sample) and
// the sensors are read. The slow states (seal and pump wear, debris, deposits and clogging,
// oil temperature) advance per sample outside CVODE when set_slow_states() asks for it.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "ehsa/plant/degradation.hpp"
#include "ehsa/plant/errors.hpp"
#include "ehsa/plant/heli/heli_model.hpp"
#include "ehsa/plant/heli/heli_sensors.hpp"
#include "ehsa/plant/heli/params.hpp"
#include "ehsa/plant/integrator.hpp"

namespace ehsa::plant {

class HeliSlowStates;

struct HeliCommand {
  double heave_m = 0.0;   ///< collective at the swash plate (rod-end heights by the mixing)
  double lon_rad = 0.0;   ///< longitudinal cyclic (plate pitch)
  double lat_rad = 0.0;   ///< lateral cyclic (plate roll)
  double tra_m = 0.0;     ///< tail-rotor actuator stroke
};

// Inputs of one sample: the flight-control command and what the flight imposes on the plant.
struct HeliInputs {
  HeliCommand command;
  double fuel_temp_k = 313.15;  ///< heat-exchanger sink (K), used when the slow states advance
  // N_b/rev rotor load modulation and frame vibration drawn from the plant's generator; off:
  // the steady rotor and tail loads only, frame at rest (ground runs at flat pitch).
  bool loads_on = true;
};

// True values at the end of the last step.
struct HeliSystemTruth {
  double supply_pa = 0.0, outlet_pa = 0.0, filter_in_pa = 0.0, return_pa = 0.0;
  double reservoir_m3 = 0.0;          ///< reservoir fluid volume
  double destroke_rad = 0.0;          ///< pump yoke angle
  double hp_flow_m3_s = 0.0, hp_dp_pa = 0.0;  ///< HP filter element (eq. 8 + 15 at the clogging)
  double lp_flow_m3_s = 0.0, lp_dp_pa = 0.0;  ///< LP filter with its bypass
  double delivery_m3_s = 0.0, case_drain_m3_s = 0.0, relief_m3_s = 0.0;
  // Degradation: the condition the ODE integrates with from this instant on.
  double oil_temp_k = 0.0;
  double hp_clogging = 0.0, lp_clogging = 0.0;
  double pump_wear_depth_m = 0.0;
  double pump_leak_m3_s_pa = 0.0;     ///< K_leak at the wear and temperature
  // The slow states' ledger (zero while they do not advance).
  double hp_deposit_m3 = 0.0, lp_deposit_m3 = 0.0, fines_m3 = 0.0, removed_hp_m3 = 0.0;
  double pump_worn_m3 = 0.0;
  double ledger_balance_m3 = 0.0;     ///< produced - (captured + removed + fines): round-off
};
struct HeliActuatorTruth {
  double stroke_m = 0.0, stroke_vel_m_s = 0.0;   ///< rod relative to sleeve
  std::array<double, 4> chamber_pa{};
  std::array<double, 2> spool_m{};               ///< valve a, valve b
  std::array<double, 2> current_cmd_a{};         ///< loop outputs held over the sample
  double rod_end_force_n = 0.0;
  std::array<double, 3> seal_worn_m3{};          ///< piston A, gland, piston B
  std::array<double, 3> leak_m3_s_pa{};          ///< leak coefficients, eq. (12): piston A, gland, piston B
};
struct HeliTruth {
  double time_s = 0.0;
  std::array<double, HeliModel::kStateCount> x{};  ///< every state, HeliLayout
  double heave_m = 0.0, lon_rad = 0.0, lat_rad = 0.0;  ///< swash plate
  std::array<HeliActuatorTruth, kHeliActuators> actuator{};
  std::array<HeliSystemTruth, kHeliSystems> system{};
};

// How the slow states move (HELICOPTER.md 2.3, 3.7).
struct HeliSlowStateSettings {
  bool advance = false;        ///< advance wear, debris, clogging and temperature every sample
  // Each sample's wear and debris stand for this many samples of use (a flight window scaled
  // to its flight, times an accelerated history's wear multiplier).
  double usage_scale = 1.0;
  // Flight windows: the ODE keeps its condition until commit_condition() (the slow states are
  // frozen for the fast plant inside a window, their integrals still accumulate).
  bool hold_condition = false;
};

class HeliPlant {
 public:
  HeliPlant(const HeliParams& p, std::uint64_t seed);  // validates, throws ParameterError
  ~HeliPlant();
  HeliPlant(const HeliPlant&) = delete;
  HeliPlant& operator=(const HeliPlant&) = delete;
  HeliPlant(HeliPlant&&) noexcept;
  HeliPlant& operator=(HeliPlant&&) noexcept;

  // Advances exactly one sample period. Throws ParameterError on a NaN/Inf or out-of-range
  // input or profile value (naming it) and SolverError if CVODE fails.
  HeliSensorFrame step(const HeliInputs& in);
  // Validated; applied from the next step by reinitialising CVODE at the current state.
  void set_params(const HeliParams& p);
  // Profiles on condition.* fields (clogging, wear, temperature, null-bias ramps), resolved
  // once here (ParameterError naming the path and the limit); other fields change with
  // set_params. A ramp needs no restart; a profile faster than one sample restarts CVODE.
  void set_profiles(std::vector<ParameterProfile> profiles);
  // The condition fields written at once, no restart (their change per call is meant to be a
  // slow state's, below the integrator tolerance): what flight windows and callers holding
  // their own slow states use.
  void set_condition(const HeliCondition& c);
  void set_slow_states(const HeliSlowStateSettings& s);
  // The slow states' condition handed to the ODE now (flight windows: at the window's end).
  void commit_condition();
  // The thermal lump of `system` (0 or 1) set to temp_k (a flight's start after a cold soak);
  // the ODE sees it at once unless the condition is held.
  void set_oil_temperature(int system, double temp_k);
  // HP filter element of `system` (0 or 1) replaced: deposit removed, pump wear kept.
  void replace_hp_filter(int system);

  const HeliParams& params() const;
  const HeliTruth& truth() const;
  const HeliCondition& condition() const;  ///< the ODE's condition now
  const HeliSlowStates& slow_states() const;
  const HeliModel& model() const;
  const std::vector<double>& state() const;
  // Chamber dP of each half that the equalisation fed back at the last sample's start.
  const std::array<double, kHeliActuators>& dp_a() const;
  const std::array<double, kHeliActuators>& dp_b() const;
  double time_s() const;
  double sample_period_s() const;
  long samples() const;
  IntegratorStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// HeliCondition <-> the condition.* parameter group.
HeliCondition condition_of(const HeliConditionParams& c);
HeliConditionParams condition_params_of(const HeliCondition& c);

}  // namespace ehsa::plant
