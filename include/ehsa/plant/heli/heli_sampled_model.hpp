#pragma once
// The helicopter system as a sampled model for SampledPlant (sampled_plant.hpp lists the
// hooks): HeliModel as the ODE; on the sample grid the four position loops with force
// equalisation, the seeded rotor loads and frame vibration, the sensors (heli_sensors.hpp),
// and the slow states (slow_states.hpp) when they advance. HeliPlant is
// SampledPlant<HeliSampledModel> behind a pimpl. Include only where sampled_plant.hpp may be.
//
// Integrator: the model's own options (cvode_options() = heli_cvode_options(): tolerances from
// integrator.*, KLU on the model's 682-entry pattern with the coloured difference-quotient
// Jacobian) and the run-time-length kernels (kFixedSizeKernels = false).
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "ehsa/core/rng.hpp"
#include "ehsa/plant/components/rotor_loads.hpp"
#include "ehsa/plant/heli/heli_model.hpp"
#include "ehsa/plant/heli/heli_plant.hpp"
#include "ehsa/plant/heli/heli_sensors.hpp"
#include "ehsa/plant/heli/slow_states.hpp"
#include "ehsa/plant/integrator.hpp"
#include "ehsa/plant/sample_hold.hpp"

namespace ehsa::plant {

class HeliSampledModel {
 public:
  using Params = HeliParams;
  using Inputs = HeliInputs;
  using Frame = HeliSensorFrame;
  using Truth = HeliTruth;
  using Ode = HeliModel;
  static constexpr int kHeldCount = HeliOdeInputs::kHeldCount;
  static constexpr std::uint64_t kRngStream = 0x4e11ULL;
  static constexpr bool kFixedSizeKernels = false;
  static constexpr bool kHoldStartsAtFirstTarget = true;
  static constexpr unsigned kDepCondition = 1u;

  explicit HeliSampledModel(const HeliParams& p);

  HeliModel& ode() { return ode_; }
  const HeliModel& ode() const { return ode_; }
  const HeliParams& params() const { return p_; }
  HeliParams& params_for_update() { return p_; }
  double sample_period_s() const { return p_.controller.sample_period_s; }
  const IntegratorParams& integrator_params() const { return p_.integrator; }
  CvodeOptions cvode_options() const;

  void set_params(const HeliParams& p);
  // condition.* only (ParameterError otherwise).
  unsigned profile_dependencies(std::string_view path) const;
  void refresh(unsigned deps);
  void validate_cross_fields() const;

  std::vector<double> initial_state();
  void check_inputs(const HeliInputs& in) const;
  std::array<double, kHeldCount> begin_sample(const HeliInputs& in, const SampleWindow& w, ehsa::core::Rng& rng);
  void load_inputs(const HeliInputs& in, const HeldInputs<kHeldCount>& held);
  // Non-const (the driver calls it on its own model): one evaluation of the algebraic flows at
  // the sample's end serves the truth, the slow states and the sensors.
  void fill_truth_states(const double* x, double t_s, const HeldInputs<kHeldCount>& held, HeliTruth& t);
  void complete_truth(const double*, double, HeliTruth&) const {}
  HeliSensorFrame sample(const HeliInputs& in, const HeliTruth& truth, ehsa::core::Rng& rng);

  // Slow states and condition (HeliPlant's API).
  void set_condition(const HeliCondition& c);
  void set_slow_state_settings(const HeliSlowStateSettings& s) { slow_settings_ = s; }
  void commit_condition();
  void set_oil_temperature(int system, double temp_k);
  void replace_hp_filter(int system);
  const HeliCondition& condition() const { return cond_; }
  const HeliSlowStates& slow_states() const { return slow_; }
  const std::array<double, kHeliActuators>& dp_a() const { return dp_a_; }
  const std::array<double, kHeliActuators>& dp_b() const { return dp_b_; }

 private:
  HeliCondition condition_now() const;
  void apply_condition();

  HeliParams p_;
  HeliModel ode_;
  HeliSensors sensors_;
  HeliSlowStates slow_;
  HeliSlowStateSettings slow_settings_;
  HeliCondition cond_;
  std::optional<RotorLoadGenerator> loads_;  // built at the first loaded sample (draws its phases)
  FrameSegment frame_;
  HeliOdeInputs ode_in_;
  double fuel_temp_k_ = 313.15;
  std::array<double, HeliModel::kStateCount> x_{};  // state at the last sample instant
  std::array<double, HeliModel::kStateCount> dx_{};
  HeliModel::Aux aux_{};                             // its algebraic flows
  std::array<double, kHeliActuators> measured_{};   // rod LVDT readings of the last sample
  std::array<double, kHeliActuators> dp_a_{}, dp_b_{};
};

}  // namespace ehsa::plant
