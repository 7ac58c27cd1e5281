#pragma once
// The helicopter system's sensors (seed 001 sec. 2 legacy set, sec. 6.3 solution 01's
// additions; HELICOPTER.md 1.1 "Sensors", 1.4 "PCM"): per actuator the rod LVDT, the two spool
// LVDTs (demodulation low-pass), the two valve currents and the four chamber pressures, and
// the chamber dP of each half (solution 01); per system the supply transducer (8, downstream of
// the HP filter), the HP filter's differential transducer (finding 7), the virtual flow sensor
// (its orifice dP and the flow from the offline map Q = C_d A sqrt(2 dP / rho(T))), the tank
// temperature (9), the low-pressure switch (1600 psi falling [S-ext: H-60]), the HP filter
// indicator (70 psid, thermal lockout) and the reservoir level switches. Each analogue reading
// goes through noise + ADC with a validity flag (sensors.hpp).
#include <array>

#include "ehsa/core/rng.hpp"
#include "ehsa/plant/components/sensors.hpp"
#include "ehsa/plant/heli/heli_model.hpp"

namespace ehsa::plant {

struct HeliActuatorReadings {
  double rod_m = 0.0;
  std::array<double, 2> spool_m{};     ///< valve a, valve b
  std::array<double, 2> current_a{};
  std::array<double, 4> chamber_pa{};
  std::array<double, 2> chamber_dp_pa{};  ///< p1 - p2, p3 - p4
  bool valid = true;                      ///< every channel inside its ADC range
  // Each channel inside its own ADC range (a saturated transducer invalidates its own reading,
  // not its neighbours').
  bool rod_valid = true;
  std::array<bool, 2> spool_valid{true, true};
  std::array<bool, 2> current_valid{true, true};
  std::array<bool, 4> chamber_valid{true, true, true, true};
  std::array<bool, 2> chamber_dp_valid{true, true};
};

struct HeliSystemReadings {
  double supply_pa = 0.0;
  double filter_dp_pa = 0.0;
  double orifice_dp_pa = 0.0;
  double flow_m3_s = 0.0;           ///< virtual flow sensor
  double oil_temp_k = 0.0;
  bool low_pressure = false;        ///< pressure switch 6
  bool filter_indicator = false;    ///< HP dP indicator (on/off)
  int reservoir_level = kLevelNormal;
  bool valid = true;                ///< every channel inside its ADC range
  bool supply_valid = true, filter_dp_valid = true, orifice_dp_valid = true, oil_temp_valid = true;
  bool flow_valid = true;           ///< the orifice dP and the temperature its map uses
};

struct HeliSensorFrame {
  double t_s = 0.0;
  std::array<HeliActuatorReadings, kHeliActuators> actuator;
  std::array<HeliSystemReadings, kHeliSystems> system;
};

// The virtual flow sensor's offline map (m^3/s): C_d A sqrt(2 dP / rho(T)), dP clipped at 0.
double virtual_flow_m3_s(double cd_area_m2, double dp_pa, double density_kg_m3);

inline constexpr double kLowPressureSwitchPa = 1600.0 * 6894.757;  ///< falling [S-ext: H-60]

class HeliSensors {
 public:
  explicit HeliSensors(const HeliParams& p);
  // Readings at the end of a sample from the state x, the model's flows there, the currents
  // the loops commanded and the condition (temperatures). Draws from rng in a fixed order.
  HeliSensorFrame sample(const HeliModel& model, const double* x, double t, const HeliOdeInputs& in,
                         const HeliCondition& cond, ehsa::core::Rng& rng);
  // The same with the model's algebraic quantities at x already evaluated (the plant's truth).
  HeliSensorFrame sample(const HeliModel& model, const double* x, const HeliModel::Aux& aux, double t,
                         const HeliOdeInputs& in, const HeliCondition& cond, ehsa::core::Rng& rng);
  // New parameters (ranges, noise, LVDT filters); the filters keep their states.
  void set_params(const HeliParams& p);

 private:
  void configure();
  HeliParams p_;
  std::array<SecondOrderLowPass, kHeliActuators> rod_;
  std::array<std::array<SecondOrderLowPass, 2>, kHeliActuators> spool_;
  bool primed_ = false;
};

}  // namespace ehsa::plant
