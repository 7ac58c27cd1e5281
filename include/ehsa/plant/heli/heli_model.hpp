#pragma once
// The assembled helicopter hydraulic system ODE (seed 001 Fig. 1-3, HELICOPTER.md 1.1, 2.1):
// two hydraulic systems (hydraulic_system.hpp), three MRA tandem actuators on the swash plate
// and the TRA on the tail-rotor pitch linkage (tandem_actuator.hpp), valve a of every actuator
// on HS01 and valve b on HS02 (the UH-60 assignment), sleeves on the vibrating airframe.
//
// First assembly (what is not here yet is listed in the plant README): the line lumps' volumes
// sit in the supply and return galleries but their resistances are not modelled, the Jacobian
// is a coloured difference quotient on the structural pattern (factored by KLU,
// heli_cvode_options), not yet per-component duals, the inputs (currents, rotor load) are
// ramped over a sample and the frame motion is continuous (FrameSegment), and the slow
// states (wear, debris, clogging, temperature) enter as per-sample constants through
// HeliModel::set_condition.
#include <array>
#include <vector>

#include "ehsa/plant/components/tandem_actuator.hpp"
#include "ehsa/plant/heli/hydraulic_system.hpp"
#include "ehsa/plant/heli/params.hpp"
#include "ehsa/plant/integrator.hpp"
#include "ehsa/plant/sample_hold.hpp"

namespace ehsa::plant {

inline constexpr int kHeliSystems = 2;
inline constexpr int kHeliActuators = 4;  ///< MRA1, MRA2, MRA3 (swash plate), TRA
inline constexpr int kHeliTra = 3;

struct HeliLayout {
  static constexpr int kSystem0 = 0;
  static constexpr int kActuator0 = kHeliSystems * HydraulicSystemState::kCount;
  static constexpr int kSwash = kActuator0 + kHeliActuators * TandemState::kCount;
  static constexpr int kLinkage = kSwash + 6;  ///< TRA linkage position, speed
  static constexpr int kCount = kLinkage + 2;
  static constexpr int system(int k) { return kSystem0 + k * HydraulicSystemState::kCount; }
  static constexpr int actuator(int j) { return kActuator0 + j * TandemState::kCount; }
};

// Per-sample inputs of the ODE.
// Currents and the plate load are ramped from their previous sample's values to these over
// the sample (first-order hold, as the EHSA's command and gust: a step every 1 ms would kick
// the lightly damped joint and rod-end modes and cost CVODE 40 steps per sample). The hold is
// SampledPlant's HeldInputs (sample_hold.hpp): held.value[i].prev at the sample start, .cur at
// its end, held.window the sample.
struct HeliOdeInputs {
  static constexpr int kHeldCurrentA = 0;                        ///< + j: valve a (HS01) of actuator j (A)
  static constexpr int kHeldCurrentB = kHeliActuators;           ///< + j: valve b (HS02) (A)
  static constexpr int kHeldPlateForce = 2 * kHeliActuators;     ///< rotor load on the plate (N)
  static constexpr int kHeldPlateLon = kHeldPlateForce + 1;      ///< (N m)
  static constexpr int kHeldPlateLat = kHeldPlateForce + 2;      ///< (N m)
  static constexpr int kHeldCount = kHeldPlateForce + 3;
  HeldInputs<kHeldCount> held = [] {
    HeldInputs<kHeldCount> h;
    h.value[kHeldPlateForce] = {30.0e3, 30.0e3};
    return h;
  }();
  double tra_force_n = 3.0e3;                      ///< steady tail-rotor pitch-link load
  FrameSegment frame;                              ///< airframe motion over the sample (at rest by default)
  double current_a(int j) const { return held.value[static_cast<std::size_t>(kHeldCurrentA + j)].cur; }
  double current_b(int j) const { return held.value[static_cast<std::size_t>(kHeldCurrentB + j)].cur; }
};

// Degradation and temperature per sample (the slow states), per system / seal.
struct HeliCondition {
  std::array<double, kHeliSystems> temp_k{313.15, 313.15};
  std::array<double, kHeliSystems> hp_clogging{0.0, 0.0};
  std::array<double, kHeliSystems> lp_clogging{0.0, 0.0};
  std::array<double, kHeliSystems> pump_wear_depth_m{0.0, 0.0};
  std::array<std::array<double, 3>, kHeliActuators> seal_worn_m3{};  ///< piston A, gland, piston B
  std::array<std::array<double, 2>, kHeliActuators> null_bias_a{};   ///< valve a, valve b
};

// Algebraic quantities of one evaluation (for truth and tests), on the evaluation's scalar.
template <class T>
struct HeliAux {
  std::array<HydraulicSystemFlows<T>, kHeliSystems> sys;
  std::array<TandemOutputs<T>, kHeliActuators> act;
  std::array<T, kHeliSystems> users_supply{}, users_return{};
};

class HeliModel : public OdeSystem {
 public:
  static constexpr int kStateCount = HeliLayout::kCount;
  explicit HeliModel(const HeliParams& p);

  int size() const override { return kStateCount; }
  bool rhs(double t, const double* x, double* dx) override;
  // Jacobian by forward difference quotients on the structural pattern, coloured (Curtis,
  // Powell and Reid 1974): columns that share no row are perturbed together, so one RHS
  // evaluation gives a whole colour group (jacobian_colours() groups, against 112 columns).
  // Increment sqrt(eps) max(|x_j|, scale_j) as CVODE's; preallocated buffers. Each value is
  // bit-identical to the column-by-column quotient (dq_jacobian_dense): a row that depends on
  // one column of a group is computed from the same inputs as with that column alone.
  bool jacobian(double t, const double* x, double* jac) override;  // dense, column-major
  bool has_jacobian() const override { return true; }
  bool has_sparse_jacobian() const override { return true; }
  // The union of the RHS's dependencies on Structural<112> at the rest state and in each value
  // branch (every rod on either end stop, every flapper on either nozzle).
  SparsityPattern jacobian_pattern() const override { return pattern_; }
  bool sparse_jacobian(double t, const double* x, double* values) override;
  // The reference: one RHS per column, every entry of the dense matrix (column-major).
  bool dq_jacobian_dense(double t, const double* x, double* jac);
  int jacobian_colours() const { return static_cast<int>(colour_start_.size()) - 1; }
  // Right-hand-side evaluations since construction, CVODE's and the difference quotients'.
  long rhs_evaluations() const { return rhs_evals_; }

  void set_inputs(const HeliOdeInputs& in) { in_ = in; }
  void set_condition(const HeliCondition& c);
  // Pressurised rest: supply at the dead-head pressure with the yoke at its steady de-stroke,
  // chambers at mid pressure, rods centred, plate and linkage at their static deflection.
  std::vector<double> rest_state() const;
  std::vector<double> state_scale() const;

  const HeliParams& params() const { return p_; }
  const HydraulicSystemConst& system(int k) const { return sys_[static_cast<std::size_t>(k)]; }
  const TandemConst& actuator(int j) const { return act_[static_cast<std::size_t>(j)]; }
  const SwashPlateParams& swash() const { return swash_; }

  using Aux = HeliAux<double>;
  void evaluate(double t, const double* x, double* dx, Aux& aux) const;

 private:
  HeliParams p_;
  HeliCondition cond_;
  HeliOdeInputs in_;
  std::array<HydraulicSystemConst, kHeliSystems> sys_;
  std::array<TandemConst, kHeliActuators> act_;
  std::array<FluidState, kHeliSystems> fluid_;
  SwashPlateParams swash_;
  template <class T>
  void eval(double t, const T* x, T* dx, HeliAux<T>& aux) const;
  SparsityPattern structural_pattern() const;
  void colour_columns();

  std::vector<double> scale_, xp_, f0_, f1_, values_;  // Jacobian scratch, sized at construction
  SparsityPattern pattern_;
  std::vector<int> colour_start_, colour_cols_;  // column groups (CSR)
  long rhs_evals_ = 0;
};

// The helicopter's integrator configuration, in one place for every driver of HeliModel
// (HeliSimulation, the generic SampledPlant): tolerances from p.integrator scaled by the model's
// state scales, order and step limits, stability-limit detection and the LU-setup gamma
// threshold, and the linear solver: KLU on the model's pattern (jacobian_pattern,
// sparse_jacobian) when the build has sunlinsol_klu, else Eigen's dynamic dense LU on the same
// coloured difference quotients scattered into the dense matrix.
CvodeOptions heli_cvode_options(const HeliParams& p, const HeliModel& m);

}  // namespace ehsa::plant
