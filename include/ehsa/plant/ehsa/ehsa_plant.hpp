#pragma once
// The reference EHSA plant (seed 000 section 3): two-stage flapper-nozzle servo valve, actuator
// chambers with internal leakage (eq. 1), seal friction, 3-DOF mechanics, aerodynamic hinge load
// with Dryden gusts, sampled position loop, LVDT/pressure/current sensors with noise and ADC.
// step() advances exactly one sample period with CVODE (BDF, Newton, dense) to a stop time, so
// the controller, ADC and noise draws run on the fixed grid. It is the EHSA instance of the
// generic driver SampledPlant (sampled_plant.hpp) on EhsaSampledModel, behind a pimpl so this
// header needs neither SUNDIALS nor Eigen.
#include <cstdint>
#include <memory>
#include <vector>

#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/plant/degradation.hpp"
#include "ehsa/plant/ehsa/params.hpp"
#include "ehsa/plant/errors.hpp"
#include "ehsa/plant/integrator.hpp"

namespace ehsa::plant {

struct PlantInputs {
  double pos_cmd_m = 0.0;        ///< rod position command relative to mid-stroke (m)
  double oil_temp_k = 313.15;    ///< oil temperature (K), 40 C
  double supply_pa = 20.7e6;     ///< supply pressure (Pa)
  double return_pa = 0.4e6;      ///< return pressure (Pa)
  double airspeed_m_s = 0.0;     ///< true airspeed (m/s)
  double altitude_m = 0.0;       ///< pressure altitude (m)
  bool on_ground = true;         ///< no aerodynamic load, no gusts
  double ext_force_n = 0.0;      ///< external force on the surface at the rod (N), + extends
  // Open loop (BIT stimuli, valve tests): the current command bypasses the position loop.
  bool open_loop = false;
  double current_cmd_a = 0.0;    ///< used when open_loop (A), limited like the loop output
};

// True (noise-free, continuous) plant states and flows at the end of the last step.
struct PlantTruth {
  double time_s = 0.0;
  double pos_rel_m = 0.0;        ///< rod relative to case (what the LVDT measures) (m)
  double vel_rel_m_s = 0.0;      ///< (m/s)
  double case_pos_m = 0.0, case_vel_m_s = 0.0;
  double rod_pos_m = 0.0, rod_vel_m_s = 0.0;
  double load_pos_m = 0.0, load_vel_m_s = 0.0;
  double spool_m = 0.0, spool_vel_m_s = 0.0;
  double armature_rad = 0.0;
  double flapper_m = 0.0;        ///< flapper displacement at the nozzles (m)
  double coil_current_a = 0.0;   ///< torque-motor current (A)
  double current_cmd_a = 0.0;    ///< controller output held over the sample (A)
  double p1_pa = 0.0, p2_pa = 0.0;
  double pilot_a_pa = 0.0, pilot_b_pa = 0.0;
  double q1_m3_s = 0.0;          ///< valve flow into chamber 1 (m^3/s)
  double q2_m3_s = 0.0;          ///< valve flow into chamber 2 (m^3/s)
  double leak_m3_s = 0.0;        ///< internal leakage 1 -> 2, eq. (1) (m^3/s)
  double supply_flow_m3_s = 0.0; ///< main stage + pilot (m^3/s)
  double pilot_flow_m3_s = 0.0;  ///< pilot stage to return (m^3/s)
  double hydraulic_force_n = 0.0;///< p1 A1 - p2 A2 (N)
  double friction_force_n = 0.0; ///< seal + viscous, opposing relative motion (N)
  double aero_force_n = 0.0;     ///< hinge-moment force at the rod (N)
  double gust_m_s = 0.0;         ///< Dryden vertical gust (m/s)
  double beta1_pa = 0.0, beta2_pa = 0.0; ///< effective bulk moduli (Pa)
  double density_kg_m3 = 0.0;
  double viscosity_m2_s = 0.0;
};

class EhsaPlant {
 public:
  EhsaPlant(const EhsaParams& p, std::uint64_t seed);  // validates, throws ParameterError
  ~EhsaPlant();
  EhsaPlant(const EhsaPlant&) = delete;
  EhsaPlant& operator=(const EhsaPlant&) = delete;
  EhsaPlant(EhsaPlant&&) noexcept;
  EhsaPlant& operator=(EhsaPlant&&) noexcept;

  // Advances exactly one sample period. Throws ParameterError on a NaN/Inf or out-of-range
  // input (naming it) and SolverError if CVODE fails.
  ehsa::core::SensorFrame step(const PlantInputs& in);
  // Validated; applied from the next step by reinitialising CVODE at the current state (a new
  // linear solver or Jacobian source rebuilds it); stats() counts both.
  void set_params(const EhsaParams& p);
  // Progressive profiles, applied at the start of every step at the step's start time. Each
  // path is resolved once here (throws ParameterError: unknown, not a double, out of range, or
  // a field no profile may move: controller.sample_period_s, integrator.*); every sample then
  // checks only the moved value's range and the cross-field rules. A profile faster than one
  // sample period is a step and restarts CVODE (CVodeReInit).
  void set_profiles(std::vector<ParameterProfile> profiles);
  const EhsaParams& params() const;
  // True states at the end of the last step. Flows and forces (one extra right-hand-side
  // evaluation) are filled on the first call after a step: call it from the stepping thread.
  const PlantTruth& truth() const;
  double time_s() const;
  double sample_period_s() const;
  IntegratorStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ehsa::plant
