#pragma once
// The reference EHSA assembled from its components as one ODE for CVODE: servo valve (7
// states), two chambers (p1, p2), 3-DOF mechanics (case = sleeve, rod, surface: position and
// speed). The right-hand side is a template on the scalar: on double for CVODE, on Dual<kN> for
// the exact Jacobian.
#include <array>
#include <string_view>

#include "ehsa/plant/components/actuator.hpp"
#include "ehsa/plant/components/dual.hpp"
#include "ehsa/plant/components/fluid.hpp"
#include "ehsa/plant/components/mechanics.hpp"
#include "ehsa/plant/components/servovalve.hpp"
#include "ehsa/plant/ehsa/params.hpp"
#include "ehsa/plant/integrator.hpp"
#include "ehsa/plant/sample_hold.hpp"

namespace ehsa::plant {

// Quantities held constant over one sample period, and the two that ramp across it.
struct ModelInputs {
  double supply_pa = 20.7e6;
  double return_pa = 0.4e6;
  double temp_k = 313.15;
  // First-order hold (sample_hold.hpp): the DAC/amplifier ramps from the previous sample's
  // command to this one's, so the coil current's derivative has no jump at the sample instants
  // and CVODE needs no restart there; the gust force is drawn once per sample and ramped the
  // same way, which keeps the surface acceleration continuous.
  enum Held : int { kHeldCurrent = 0, kHeldAeroForce, kHeldCount };
  HeldInputs<kHeldCount> held;        ///< current command (A), hinge force at x_load = 0 (N)
  double aero_stiffness_n_m = 0.0;    ///< hinge load: force = held force + stiffness * x_load
  double ext_force_n = 0.0;           ///< on the surface
};

template <class T>
struct ModelAux {
  ServoValveFlows<T> valve;
  SleeveRodForces<T> mech;
  T leak{}, friction{}, hydraulic{}, beta1{}, beta2{}, v1{}, v2{}, aero{};
};

class EhsaModel final : public OdeSystem {
 public:
  static constexpr int kN = 15;
  static constexpr int kStateCount = kN;  // for SampledPlant: CVODE's kernels are built for it
  enum Index : int {
    kCurrent = 0, kTheta, kOmega, kPilotA, kPilotB, kSpool, kSpoolVel,  // servo valve
    kP1, kP2,                                                          // chambers
    kCasePos, kCaseVel, kRodPos, kRodVel, kLoadPos, kLoadVel          // mechanics
  };
  static_assert(kRodVel - kCasePos + 1 == SleeveRodState::kCount, "sleeve-rod states are contiguous");
  using State = std::array<double, kN>;

  // What a parameter change invalidates, per field path (set by dependencies(), applied by
  // refresh()): the fluid state and the valve constants, the valve constants alone, the chamber
  // geometry, the sleeve-rod constants. Fields read live by the RHS (leakage, friction, load
  // mass ...) need nothing.
  enum Deps : unsigned { kDepNone = 0, kDepFluid = 1, kDepValve = 2, kDepGeometry = 4, kDepMechanics = 8 };
  static unsigned dependencies(std::string_view path);

  explicit EhsaModel(const EhsaParams& p);
  void set_params(const EhsaParams& p);  // caller validates
  // Fields written in place (a degradation profile's resolved pointer), then refresh() with
  // their dependencies: cheaper than set_params, which recomputes everything.
  EhsaParams& params_for_update() { return p_; }
  void refresh(unsigned deps);
  void set_inputs(const ModelInputs& in);
  const EhsaParams& params() const { return p_; }
  const ModelInputs& inputs() const { return in_; }
  const FluidState& fluid() const { return fs_; }
  const ServoValveConst& valve() const { return sv_; }
  const SleeveRodConst& mechanics() const { return mech_; }

  // At rest at x0: pilot pressures at their null balance, both chambers at (ps + pr) / 2.
  State rest_state(double supply_pa, double return_pa) const;
  // Per-state magnitude; CVODE's absolute tolerance is abs_tol_fraction times this.
  State state_scale() const;

  int size() const override { return kN; }
  bool rhs(double t, const double* x, double* xdot) override;
  bool jacobian(double t, const double* x, double* jac) override;
  bool has_jacobian() const override { return p_.integrator.analytic_jacobian; }
  // Sparse form (for KLU): the structural non-zeros, found once by a dependency-tracking
  // evaluation of the same RHS template (jacobian_pattern), and the dual Jacobian's values
  // gathered in that order.
  bool has_sparse_jacobian() const override { return true; }
  SparsityPattern jacobian_pattern() const override;
  bool sparse_jacobian(double t, const double* x, double* values) override;

  ModelAux<double> aux(double t, const double* x) const;
  // Amplifier input at time t (first-order hold between the two commands).
  double drive_current(double t) const { return in_.held.at(ModelInputs::kHeldCurrent, t); }
  // Aerodynamic force at x_load = 0 at time t (first-order hold between the gust draws).
  double aero_force(double t) const { return in_.held.at(ModelInputs::kHeldAeroForce, t); }

  template <class T>
  void eval(double t, const T* x, T* dx, ModelAux<T>& aux) const;

 private:
  void update_geometry();
  void update_mechanics();

  EhsaParams p_;
  ModelInputs in_;
  FluidState fs_;
  ServoValveConst sv_;
  SleeveRodConst mech_;
  double fluid_temp_k_ = -1.0, fluid_supply_pa_ = -1.0, fluid_return_pa_ = -1.0;  // cache key of fs_, sv_
  bool fluid_dirty_ = true;  // fs_ and sv_ to recompute at the next set_inputs
  bool valve_dirty_ = true;  // sv_ alone
  double v01_ = 0.0, v02_ = 0.0;
  SparsityPattern pattern_;  // built on first use (jacobian_pattern)
};

template <class T>
void EhsaModel::eval(double t, const T* x, T* dx, ModelAux<T>& aux) const {
  const auto& a = p_.actuator;
  const auto& m = p_.mechanics;
  const T& p1 = x[kP1];
  const T& p2 = x[kP2];
  servovalve_rhs(sv_, drive_current(t), x, in_.supply_pa, in_.return_pa, p1, p2, dx, aux.valve);

  // Chambers: V1 = V01 + A1 x_rel, V2 = V02 - A2 x_rel (x_rel from mid-stroke).
  const SleeveRodMotion<T> rel = sleeve_rod_motion(x + kCasePos);
  aux.v1 = v01_ + a.area_1_m2 * rel.x_rel;
  aux.v2 = v02_ - a.area_2_m2 * rel.x_rel;
  aux.leak = internal_leakage(p_.leakage, p1 - p2);
  aux.beta1 = effective_bulk_modulus(fs_, p1);
  aux.beta2 = effective_bulk_modulus(fs_, p2);
  dx[kP1] = aux.beta1 / aux.v1 * (aux.valve.q1 - aux.leak - a.area_1_m2 * rel.v_rel);
  dx[kP2] = aux.beta2 / aux.v2 * (aux.valve.q2 + aux.leak + a.area_2_m2 * rel.v_rel);

  // Mechanics: case (sleeve) on the airframe mount, rod, rod end to the surface (load port).
  // Seal and viscous friction on the relative speed; end stops on the relative position.
  aux.hydraulic = p1 * a.area_1_m2 - p2 * a.area_2_m2;
  aux.friction = seal_friction(p_.friction, p1, p2, rel.v_rel);
  sleeve_rod_rhs(mech_, FixedFrame{}, x + kCasePos, rel, aux.hydraulic, aux.friction, x[kLoadPos],
                 x[kLoadVel], dx + kCasePos, aux.mech);
  // Surface: hinge load (a force and a spring), external force, its own spring and damper.
  aux.aero = aero_force(t) + in_.aero_stiffness_n_m * x[kLoadPos];
  const T f_load = aux.aero + in_.ext_force_n - m.load_stiffness_n_m * x[kLoadPos] -
                   m.load_damping_n_s_m * x[kLoadVel];
  dx[kLoadPos] = x[kLoadVel];
  dx[kLoadVel] = (aux.mech.rod_end + f_load) / m.load_mass_kg;
}

}  // namespace ehsa::plant
