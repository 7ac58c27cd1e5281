// The generic sampled-plant driver on a model that is not the EHSA: a 2-state first-order lag
// with its integral, its own parameter struct and field table, one held input and one noisy
// sensor. It checks what SampledPlant owns for every model: the sample grid and the
// first-order hold (against the closed form), the compiled CVODE path at the model's state
// count, profiles resolved through another field table, restarts and rebuilds as counted, the
// seeded generator and truth on demand.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "ehsa/plant/errors.hpp"
#include "ehsa/plant/sampled_plant.hpp"

using namespace ehsa::plant;

namespace toy {

struct LagParams {
  double tau_s = 0.02;            ///< lag time constant (s)
  double gain = 2.0;              ///< static gain (-)
  double noise_sd = 0.0;          ///< sensor noise (output unit)
  double sample_period_s = 1e-3;  ///< (s)
  IntegratorParams integrator;
};

template <class P, class V>
void visit_lag(P& p, V& v) {
  v("lag.tau_s", p.tau_s, ParamInfo{1e-4, 10.0, "s", "E"});
  v("lag.gain", p.gain, ParamInfo{-10.0, 10.0, "-", "E"});
  v("sensor.noise_sd", p.noise_sd, ParamInfo{0.0, 1.0, "-", "E"});
  v("sample_period_s", p.sample_period_s, ParamInfo{1e-5, 0.1, "s", "E"});
  v("integrator.max_order", p.integrator.max_order, ParamInfo{1, 5, "-", "E"});
}
// Found by argument-dependent lookup from the driver's profile resolution.
template <class V>
void visit_params(LagParams& p, V&& v) { visit_lag(p, v); }
template <class V>
void visit_params(const LagParams& p, V&& v) { visit_lag(p, v); }

// y' = (g u(t) - y) / tau, z' = y; u held first-order across each sample.
class LagOde final : public OdeSystem {
 public:
  static constexpr int kStateCount = 2;
  HeldInputs<1> held;
  double inv_tau = 50.0, gain = 2.0;
  bool analytic = true;

  int size() const override { return kStateCount; }
  bool rhs(double t, const double* x, double* dx) override {
    dx[0] = (gain * held.at(0, t) - x[0]) * inv_tau;
    dx[1] = x[0];
    return true;
  }
  bool jacobian(double, const double*, double* j) override {
    j[0] = -inv_tau;  // (0, 0)
    j[1] = 1.0;       // (1, 0)
    j[2] = 0.0;
    j[3] = 0.0;
    return true;
  }
  bool has_jacobian() const override { return analytic; }
};

struct LagInputs {
  double u_cmd = 0.0;
};
struct LagFrame {
  double time_s;
  double y;
};
struct LagTruth {
  double time_s = 0.0, y = 0.0, z = 0.0, u = 0.0;
  double y_rate = 0.0;  ///< completed on demand
};

class LagModel {
 public:
  using Params = LagParams;
  using Inputs = LagInputs;
  using Frame = LagFrame;
  using Truth = LagTruth;
  using Ode = LagOde;
  static constexpr int kHeldCount = 1;
  static constexpr std::uint64_t kRngStream = 7;
  static constexpr unsigned kDepTau = 1;

  explicit LagModel(const LagParams& p) : p_(p) { refresh(kDepTau); }
  LagOde& ode() { return ode_; }
  const LagParams& params() const { return p_; }
  LagParams& params_for_update() { return p_; }
  void set_params(const LagParams& p) {
    p_ = p;
    refresh(kDepTau);
  }
  unsigned profile_dependencies(std::string_view path) const {
    if (path == "sample_period_s") throw ParameterError(std::string(path), 0.0, "profile target (the grid)");
    return path == "lag.tau_s" ? kDepTau : 0u;
  }
  void refresh(unsigned deps) {
    if (deps & kDepTau) ode_.inv_tau = 1.0 / p_.tau_s;
    ode_.analytic = p_.integrator.analytic_jacobian;
  }
  void validate_cross_fields() const { ++cross_checks; }
  double sample_period_s() const { return p_.sample_period_s; }
  const IntegratorParams& integrator_params() const { return p_.integrator; }
  std::array<double, 2> initial_state() { return {0.0, 0.0}; }
  std::array<double, 2> state_scale() const { return {1.0, 1.0}; }
  void check_inputs(const LagInputs& in) const {
    if (!std::isfinite(in.u_cmd)) throw ParameterError("input.u_cmd", in.u_cmd, "finiteness");
  }
  std::array<double, 1> begin_sample(const LagInputs& in, const SampleWindow&, ehsa::core::Rng&) {
    return {in.u_cmd};
  }
  void load_inputs(const LagInputs&, const HeldInputs<1>& held) {
    ode_.held = held;
    ode_.gain = p_.gain;  // read live
  }
  void fill_truth_states(const double* x, double t, const HeldInputs<1>& held, LagTruth& tr) const {
    tr.time_s = t;
    tr.y = x[0];
    tr.z = x[1];
    tr.u = held.value[0].cur;
  }
  void complete_truth(const double* x, double t, LagTruth& tr) const {
    ++completions;
    tr.y_rate = (ode_.gain * ode_.held.at(0, t) - x[0]) * ode_.inv_tau;
  }
  LagFrame sample(const LagInputs&, const LagTruth& tr, ehsa::core::Rng& rng) {
    return {tr.time_s, tr.y + p_.noise_sd * rng.normal()};
  }

  mutable int completions = 0;
  mutable int cross_checks = 0;

 private:
  LagParams p_;
  LagOde ode_;
};

using LagPlant = SampledPlant<LagModel>;

// Exact sample update of y' = (g u - y) / tau for u ramping from a to b over dt: the
// particular solution g (u(t) - tau (b - a) / dt) plus the decaying homogeneous part.
double exact_step(double y0, double a, double b, double g, double tau, double dt) {
  const double r = (b - a) / dt;
  const double yp0 = g * (a - tau * r), yp1 = g * (b - tau * r);
  return yp1 + (y0 - yp0) * std::exp(-dt / tau);
}

LagParams tight() {
  LagParams p;
  p.integrator.rel_tol = 1e-10;
  p.integrator.abs_tol_fraction = 1e-12;
  p.integrator.max_order = 5;
  p.integrator.max_steps_per_sample = 100000;
  return p;
}

}  // namespace toy

using namespace toy;

// Steps and ramps of the command: each sample's output is the closed form of the lag driven by
// the command ramped from the previous sample's value (the first-order hold), within the
// integration tolerance (1e-10 relative, a few steps per sample: 1e-8 of the unit command);
// the grid is k dt exactly and the solve runs on the compiled kernels for 2 states.
TEST(SampledPlantTest, AToyLagModelFollowsTheClosedFormOfItsHeldInput) {
  LagPlant plant(tight(), 1);
  const LagParams p = tight();
  double y = 0.0, u_prev = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double u = k < 100 ? 1.0 : (k < 250 ? 1.0 - 0.01 * (k - 100) : -0.3);
    const LagFrame f = plant.step(LagInputs{u});
    y = exact_step(y, u_prev, u, p.gain, p.tau_s, p.sample_period_s);
    u_prev = u;
    ASSERT_NEAR(f.y, y, 1e-8) << "sample " << k;
    ASSERT_EQ(f.time_s, k * p.sample_period_s + p.sample_period_s);  // the stop time t_k + dt
  }
  EXPECT_EQ(plant.stats().samples, 400);
  EXPECT_EQ(plant.truth().u, -0.3);
  // z integrates y: its truth is finite and the held input is the last command.
  EXPECT_TRUE(std::isfinite(plant.truth().z));
}

// Profiles through the toy's own field table: a ramp on the time constant (the model's
// derived 1/tau recomputed every sample it moves, no restart), a step on the gain (one
// CVodeReInit), the grid refused; set_params reinitialises, a new Jacobian source rebuilds.
TEST(SampledPlantTest, ProfilesAndNewParametersOnAnotherModelRestartCvodeAsCounted) {
  LagPlant plant(LagParams{}, 1);
  EXPECT_THROW(plant.set_profiles({{"sample_period_s", 1e-3, 2e-3, 0.0, 1.0, kShapeLinear}}), ParameterError);
  EXPECT_THROW(plant.set_profiles({{"integrator.max_order", 1, 2, 0.0, 1.0, kShapeLinear}}), ParameterError);
  plant.set_profiles({{"lag.tau_s", 0.02, 0.04, 0.05, 0.15, kShapeLinear},
                      {"lag.gain", 2.0, 1.0, 0.2, 0.2, kShapeLinear}});
  for (int k = 0; k < 600; ++k) {
    plant.step(LagInputs{1.0});
    const double t0 = k * 1e-3;
    ASSERT_EQ(plant.params().tau_s, profile_value({"lag.tau_s", 0.02, 0.04, 0.05, 0.15, kShapeLinear}, t0));
    ASSERT_EQ(plant.model().ode().inv_tau, 1.0 / plant.params().tau_s);
  }
  EXPECT_EQ(plant.params().gain, 1.0);
  EXPECT_EQ(plant.stats().reinits, 1);  // the gain step; the tau ramp needs none
  EXPECT_EQ(plant.stats().rebuilds, 0);
  EXPECT_GT(plant.model().cross_checks, 90);  // every sample the ramp moved tau
  EXPECT_NEAR(plant.truth().y, 1.0, 1e-3);    // settled on the new gain (10 time constants)

  LagParams q = plant.params();
  q.tau_s = 0.01;
  plant.set_params(q);
  plant.step(LagInputs{1.0});
  EXPECT_EQ(plant.stats().reinits, 2);
  q.integrator.analytic_jacobian = false;
  plant.set_params(q);
  plant.step(LagInputs{1.0});
  EXPECT_EQ(plant.stats().rebuilds, 1);
  EXPECT_EQ(plant.stats().samples, 602);
}

// The generator is the plant's (seeded, one stream, drawn by the model in a fixed order) and
// the derived truth is computed only when read.
TEST(SampledPlantTest, SameSeedGivesTheSameFramesAndTruthIsCompletedOnDemand) {
  LagParams p;
  p.noise_sd = 0.01;
  LagPlant a(p, 9), b(p, 9), c(p, 10);
  bool differs = false;
  for (int k = 0; k < 50; ++k) {
    const double fa = a.step(LagInputs{0.5}).y, fb = b.step(LagInputs{0.5}).y, fc = c.step(LagInputs{0.5}).y;
    ASSERT_EQ(fa, fb);
    differs = differs || fa != fc;
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(a.model().completions, 0);
  const double rate = a.truth().y_rate;
  (void)a.truth();
  EXPECT_EQ(a.model().completions, 1);
  EXPECT_NEAR(rate, (p.gain * 0.5 - a.truth().y) / p.tau_s, 1e-12);
}
