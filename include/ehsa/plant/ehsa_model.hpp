#pragma once
// The reference EHSA assembled from its components as one ODE for CVODE: servo valve (7
// states), two chambers (p1, p2), 3-DOF mechanics (case, rod, surface: position and speed).
// The right-hand side is a template on the scalar: on double for CVODE, on Dual<kN> for the
// exact Jacobian.
#include <array>

#include "ehsa/plant/actuator.hpp"
#include "ehsa/plant/dual.hpp"
#include "ehsa/plant/fluid.hpp"
#include "ehsa/plant/integrator.hpp"
#include "ehsa/plant/loads.hpp"
#include "ehsa/plant/params.hpp"
#include "ehsa/plant/servovalve.hpp"

namespace ehsa::plant {

// Quantities held constant over one sample period.
struct ModelInputs {
  double supply_pa = 20.7e6;
  double return_pa = 0.4e6;
  double temp_k = 313.15;
  // Controller output: the DAC/amplifier ramps from the previous sample's command to this
  // one over the sample (first-order hold), so the coil current's derivative has no jump at
  // the sample instants and CVODE needs no restart there.
  double i_cmd_a = 0.0;        ///< command of this sample (A)
  double i_cmd_prev_a = 0.0;   ///< command of the previous sample (A)
  double t0_s = 0.0;           ///< start of the sample (s)
  double dt_s = 1.0e-3;        ///< sample period (s)
  double ext_force_n = 0.0;    ///< on the surface
  AeroLoad aero{};             ///< hinge load at the rod: force + stiffness * x_load
  double aero_force_prev_n = 0.0;  ///< previous sample's aero force: ramped like the current
};

template <class T>
struct ModelAux {
  ServoValveFlows<T> valve;
  T leak{}, friction{}, hydraulic{}, beta1{}, beta2{}, v1{}, v2{}, aero{};
};

class EhsaModel final : public OdeSystem {
 public:
  static constexpr int kN = 15;
  enum Index : int {
    kCurrent = 0, kTheta, kOmega, kPilotA, kPilotB, kSpool, kSpoolVel,  // servo valve
    kP1, kP2,                                                          // chambers
    kCasePos, kCaseVel, kRodPos, kRodVel, kLoadPos, kLoadVel          // mechanics
  };
  using State = std::array<double, kN>;

  explicit EhsaModel(const EhsaParams& p);
  void set_params(const EhsaParams& p);  // caller validates
  void set_inputs(const ModelInputs& in);
  const EhsaParams& params() const { return p_; }
  const ModelInputs& inputs() const { return in_; }
  const FluidState& fluid() const { return fs_; }
  const ServoValveConst& valve() const { return sv_; }

  // At rest at x0: pilot pressures at their null balance, both chambers at (ps + pr) / 2.
  State rest_state(double supply_pa, double return_pa) const;
  // Per-state magnitude; CVODE's absolute tolerance is abs_tol_fraction times this.
  State state_scale() const;

  int size() const override { return kN; }
  bool rhs(double t, const double* x, double* xdot) override;
  bool jacobian(double t, const double* x, double* jac) override;
  bool has_jacobian() const override { return p_.integrator.analytic_jacobian; }

  ModelAux<double> aux(double t, const double* x) const;
  // Amplifier input at time t (first-order hold between the two commands).
  double drive_current(double t) const {
    double s = (t - in_.t0_s) / in_.dt_s;
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    return in_.i_cmd_prev_a + (in_.i_cmd_a - in_.i_cmd_prev_a) * s;
  }
  // Aerodynamic force at time t: the gust is drawn once per sample, and ramping between the
  // draws keeps the surface acceleration continuous at the sample instants.
  double aero_force(double t) const {
    double s = (t - in_.t0_s) / in_.dt_s;
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    return in_.aero_force_prev_n + (in_.aero.force_n - in_.aero_force_prev_n) * s;
  }

  template <class T>
  void eval(double t, const T* x, T* dx, ModelAux<T>& aux) const;

 private:
  EhsaParams p_;
  ModelInputs in_;
  FluidState fs_;
  ServoValveConst sv_;
  double fluid_temp_k_ = -1.0, fluid_supply_pa_ = -1.0;  // cache key of fs_
  bool fluid_dirty_ = true;
  double half_stroke_ = 0.025, v01_ = 0.0, v02_ = 0.0;
};

template <class T>
void EhsaModel::eval(double t, const T* x, T* dx, ModelAux<T>& aux) const {
  const auto& a = p_.actuator;
  const auto& m = p_.mechanics;
  const T& p1 = x[kP1];
  const T& p2 = x[kP2];
  servovalve_rhs(sv_, drive_current(t), x, p1, p2, dx, aux.valve);

  // Chambers: V1 = V01 + A1 x_rel, V2 = V02 - A2 x_rel (x_rel from mid-stroke).
  const T x_rel = x[kRodPos] - x[kCasePos];
  const T v_rel = x[kRodVel] - x[kCaseVel];
  aux.v1 = v01_ + a.area_1_m2 * x_rel;
  aux.v2 = v02_ - a.area_2_m2 * x_rel;
  aux.leak = internal_leakage(p_.leakage, p1 - p2);
  aux.beta1 = effective_bulk_modulus(fs_, p1);
  aux.beta2 = effective_bulk_modulus(fs_, p2);
  dx[kP1] = aux.beta1 / aux.v1 * (aux.valve.q1 - aux.leak - a.area_1_m2 * v_rel);
  dx[kP2] = aux.beta2 / aux.v2 * (aux.valve.q2 + aux.leak + a.area_2_m2 * v_rel);

  // Mechanics. Actuator force on the rod (reaction on the case): pressures, seal and viscous
  // friction on the relative speed, end stops on the relative position.
  aux.hydraulic = p1 * a.area_1_m2 - p2 * a.area_2_m2;
  aux.friction = seal_friction(p_.friction, p1, p2, v_rel);
  const T f_act = aux.hydraulic - aux.friction + end_stop_force(m, half_stroke_, x_rel, v_rel);
  const T f_rod_end = m.rod_end_stiffness_n_m * (x[kRodPos] - x[kLoadPos]) +
                      m.rod_end_damping_n_s_m * (x[kRodVel] - x[kLoadVel]);
  aux.aero = aero_force(t) + in_.aero.stiffness_n_m * x[kLoadPos];
  const T f_load = aux.aero + in_.ext_force_n - m.load_stiffness_n_m * x[kLoadPos] -
                   m.load_damping_n_s_m * x[kLoadVel];
  dx[kCasePos] = x[kCaseVel];
  dx[kCaseVel] = (-f_act - m.mount_stiffness_n_m * x[kCasePos] -
                  m.mount_damping_n_s_m * x[kCaseVel]) / m.case_mass_kg;
  dx[kRodPos] = x[kRodVel];
  dx[kRodVel] = (f_act - f_rod_end) / m.rod_mass_kg;
  dx[kLoadPos] = x[kLoadVel];
  dx[kLoadVel] = (f_rod_end + f_load) / m.load_mass_kg;
}

}  // namespace ehsa::plant
