#pragma once
// The sampled-plant driver (ARCHITECTURE.md "The shape for two systems"): one step() advances
// exactly one sample period of a model's ODE with CVODE to a stop time, so the model's discrete
// parts (controller, load draws, sensor sampling and noise) run on a fixed grid. The driver
// owns what every sampled model needs the same way:
//   - the sample grid (time of sample k is k dt, never accumulated) and the stop time;
//   - the first-order hold of the quantities handed to the ODE (sample_hold.hpp): rolled at
//     every sample instant, ramped across the window;
//   - the seeded random generator (one stream per plant; the model draws from it in a fixed
//     order, so the same seed gives the same bits);
//   - the CVODE integrator, built once for the model's state count (compiled kernels and
//     DenseLu<Model::kStateCount>, unless the model's hooks below choose otherwise), reinitialised (CVodeReInit) when new parameters are applied
//     and rebuilt only when the linear solver or the Jacobian source changes;
//   - parameter profiles (degradation.hpp), resolved to a field pointer once, written every
//     sample with only the changed value's range and the model's cross-field rules checked;
//   - truth (states every sample; derived flows and forces on demand) and statistics.
//
// The model M supplies (EhsaSampledModel is the EHSA's; a helicopter model supplies the same):
//   types Params, Inputs, Frame, Truth, Ode (an OdeSystem with kStateCount); kHeldCount;
//   kRngStream; explicit M(const Params&); Ode& ode(); const Params& params() const;
//   Params& params_for_update(); void set_params(const Params&) (validated: the caller
//   checks); unsigned profile_dependencies(std::string_view path) const (throws
//   ParameterError for a field no profile may move); void refresh(unsigned deps);
//   void validate_cross_fields() const; double sample_period_s() const;
//   const IntegratorParams& integrator_params() const;
//   std::array<double, N> initial_state(); std::array<double, N> state_scale() const;
//   void check_inputs(const Inputs&) const;
//   std::array<double, kHeldCount> begin_sample(const Inputs&, const SampleWindow&, core::Rng&);
//   void load_inputs(const Inputs&, const HeldInputs<kHeldCount>&);
//   void fill_truth_states(const double* x, double t, const HeldInputs<kHeldCount>&, Truth&) const;
//   void complete_truth(const double* x, double t, Truth&) const;
//   Frame sample(const Inputs&, const Truth&, core::Rng&).
// Optional hooks (detected at compile time; without them the driver does what it always did):
//   CvodeOptions cvode_options() const: the model's own integrator configuration (tolerances,
//     linear solver: a large sparse model chooses KLU here) in place of
//     make_cvode_options(integrator_params(), state_scale());
//   static constexpr bool kFixedSizeKernels: false builds the integrator with the run-time-length
//     kernels and Eigen's blocked dynamic LU instead of fixed_size_kernels<N>() and DenseLu<N>
//     (at ~100 states the unrolled fixed-size code is the slower);
//   static constexpr bool kHoldStartsAtFirstTarget: true starts every held value of the first
//     sample at its own target (no ramp from zero: a 30 kN rotor load is not applied as a ramp
//     over the first millisecond).
// Include this header only where cvode_kernels.hpp may be (it needs SUNDIALS' headers): the
// plant library's sources and tests. Public plant classes hold it behind a pimpl (EhsaPlant).
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "ehsa/core/rng.hpp"
#include "ehsa/plant/cvode_kernels.hpp"
#include "ehsa/plant/degradation.hpp"
#include "ehsa/plant/integrator.hpp"
#include "ehsa/plant/sample_hold.hpp"

namespace ehsa::plant {

namespace detail {
template <class M, class = void>
struct HasCvodeOptions : std::false_type {};
template <class M>
struct HasCvodeOptions<M, std::void_t<decltype(std::declval<const M&>().cvode_options())>> : std::true_type {};
template <class M, class = void>
struct FixedSizeKernelsOf : std::true_type {};
template <class M>
struct FixedSizeKernelsOf<M, std::void_t<decltype(M::kFixedSizeKernels)>> : std::bool_constant<M::kFixedSizeKernels> {};
template <class M, class = void>
struct HoldStartsAtFirstTarget : std::false_type {};
template <class M>
struct HoldStartsAtFirstTarget<M, std::void_t<decltype(M::kHoldStartsAtFirstTarget)>>
    : std::bool_constant<M::kHoldStartsAtFirstTarget> {};
}  // namespace detail

template <class M>
class SampledPlant {
 public:
  using Model = M;
  using Params = typename M::Params;
  using Inputs = typename M::Inputs;
  using Frame = typename M::Frame;
  using Truth = typename M::Truth;
  using Ode = typename M::Ode;
  static constexpr int kStateCount = Ode::kStateCount;
  static constexpr int kHeldCount = M::kHeldCount;

  // `p` validated by the caller.
  SampledPlant(const Params& p, std::uint64_t seed) : m_(p), rng_(seed, M::kRngStream) {
    const auto x0 = m_.initial_state();
    integrator_ = build(std::vector<double>(x0.begin(), x0.end()), 0.0);
    m_.fill_truth_states(x0.data(), 0.0, hold_, truth_);
  }
  SampledPlant(const SampledPlant&) = delete;
  SampledPlant& operator=(const SampledPlant&) = delete;

  // Advances exactly one sample period. Throws ParameterError on a rejected input or profile
  // value and SolverError if CVODE fails.
  Frame step(const Inputs& in) {
    apply_pending();
    m_.check_inputs(in);
    const double dt = m_.sample_period_s();
    const double t0 = t_of(k_);
    if (!profiles_.empty()) apply_profiles(t0);
    hold_.window = SampleWindow{t0, dt};
    const std::array<double, kHeldCount> targets = m_.begin_sample(in, hold_.window, rng_);
    for (int j = 0; j < kHeldCount; ++j) hold_.value[static_cast<std::size_t>(j)].next(targets[static_cast<std::size_t>(j)]);
    if constexpr (detail::HoldStartsAtFirstTarget<M>::value) {
      if (k_ == 0)
        for (HeldValue& h : hold_.value) h.prev = h.cur;
    }
    m_.load_inputs(in, hold_);
    integrator_->advance_to(t0 + dt);
    ++k_;
    m_.fill_truth_states(integrator_->state().data(), integrator_->time_s(), hold_, truth_);
    truth_complete_ = false;
    return m_.sample(in, truth_, rng_);
  }

  // Validated by the caller; applied at the start of the next step.
  void set_params(const Params& p) { pending_ = p; }

  // Resolves every profile's path once (throws ParameterError naming it: no such field, not a
  // double, a field no profile may move, from/to out of range, times, shape); on a throw the
  // previous profiles stay.
  void set_profiles(const std::vector<ParameterProfile>& profiles) {
    std::vector<ResolvedProfile> resolved;
    resolved.reserve(profiles.size());
    for (const ParameterProfile& prof : profiles) {
      const ParamField f = find_double_field(m_.params_for_update(), prof.path);
      check_profile_against(prof, f.info);
      resolved.push_back(ResolvedProfile{prof, f.field, f.info, m_.profile_dependencies(prof.path)});
    }
    profiles_ = std::move(resolved);
  }

  const Params& params() const { return m_.params(); }
  // True states at the end of the last step; derived flows and forces (one extra right-hand
  // side evaluation) on the first call after a step: call it from the stepping thread.
  const Truth& truth() const {
    if (!truth_complete_) {
      m_.complete_truth(integrator_->state().data(), integrator_->time_s(), truth_);
      truth_complete_ = true;
    }
    return truth_;
  }
  double time_s() const { return integrator_->time_s(); }
  // The integrator's state at the end of the last step (the model's layout).
  const std::vector<double>& state() const { return integrator_->state(); }
  double sample_period_s() const { return m_.sample_period_s(); }
  long samples() const { return k_; }

  IntegratorStats stats() const {
    const CvodeStats st = integrator_->stats();
    IntegratorStats s;
    s.steps = base_.steps + st.steps;
    s.rhs_evals = base_.rhs_evals + st.rhs_evals + st.rhs_evals_ls;
    s.jac_evals = base_.jac_evals + st.jac_evals;
    s.lin_setups = base_.lin_setups + st.lin_setups;
    s.error_test_failures = base_.error_test_failures + st.error_test_failures;
    s.nonlinear_failures = base_.nonlinear_failures + st.nonlinear_failures;
    s.samples = k_;
    s.reinits = reinits_;
    s.rebuilds = rebuilds_;
    return s;
  }

  M& model() { return m_; }
  const M& model() const { return m_; }

 private:
  struct ResolvedProfile {
    ParameterProfile profile;
    double* field;     // into the model's parameters (they never move)
    ParamInfo info;
    unsigned deps;     // what the model recomputes when the field changes
  };

  double t_of(long sample) const { return static_cast<double>(sample) * m_.sample_period_s(); }

  CvodeOptions options() const {
    if constexpr (detail::HasCvodeOptions<M>::value) {
      return m_.cvode_options();
    } else {
      const auto scale = m_.state_scale();
      return make_cvode_options(m_.integrator_params(), scale.data(), kStateCount);
    }
  }

  std::unique_ptr<CvodeIntegrator> build(const std::vector<double>& x, double t) {
    if constexpr (detail::FixedSizeKernelsOf<M>::value) {
      return std::make_unique<CvodeIntegrator>(m_.ode(), x, t, options(),
                                               &fixed_size_kernels<kStateCount>());
    } else {
      return std::make_unique<CvodeIntegrator>(m_.ode(), x, t, options(), nullptr);
    }
  }

  // CVODE's counters restart at a reinit or rebuild: carry them over.
  void bank_stats() {
    const CvodeStats st = integrator_->stats();
    base_.steps += st.steps;
    base_.rhs_evals += st.rhs_evals + st.rhs_evals_ls;
    base_.jac_evals += st.jac_evals;
    base_.lin_setups += st.lin_setups;
    base_.error_test_failures += st.error_test_failures;
    base_.nonlinear_failures += st.nonlinear_failures;
  }

  // A parameter jump is a discontinuity of the right-hand side: restart the BDF history from
  // the current state (CVodeReInit: the same trajectory as a new integrator from there).
  void restart(double t) {
    bank_stats();
    integrator_->reinit(integrator_->state(), t);
    ++reinits_;
  }

  void apply_pending() {
    if (!pending_) return;
    const double t_now = t_of(k_);
    const double period_before = m_.sample_period_s();
    const IntegratorParams before = m_.integrator_params();
    m_.set_params(*pending_);
    pending_.reset();
    const IntegratorParams& after = m_.integrator_params();
    if (after.linear_solver != before.linear_solver || after.analytic_jacobian != before.analytic_jacobian) {
      // The linear solver and the Jacobian source are attached at construction.
      bank_stats();
      integrator_ = build(integrator_->state(), t_now);
      ++rebuilds_;
    } else {
      integrator_->set_options(options());
      restart(t_now);
    }
    if (m_.sample_period_s() != period_before) {
      // Re-express time on the new grid: k samples of the new period from the current time.
      k_ = static_cast<long>(std::llround(t_now / m_.sample_period_s()));
    }
  }

  // Profiles on the plant's clock at the step's start. A ramp is applied sample by sample
  // without a restart (the staircase is finer than the integration tolerance, as held inputs
  // are); a profile faster than one period is a step, applied with a restart.
  void apply_profiles(double t0) {
    unsigned deps = 0;
    bool changed = false, jump = false;
    for (ResolvedProfile& r : profiles_) {
      const double v = profile_value(r.profile, t0);
      if (v == *r.field) continue;
      check_param_value(r.profile.path, v, r.info);
      *r.field = v;
      deps |= r.deps;
      changed = true;
      if (r.profile.t1_s - r.profile.t0_s < m_.sample_period_s()) jump = true;
    }
    if (!changed) return;
    m_.validate_cross_fields();
    m_.refresh(deps);
    if (jump) restart(t0);
  }

  M m_;
  ehsa::core::Rng rng_;
  std::unique_ptr<CvodeIntegrator> integrator_;
  std::optional<Params> pending_;
  std::vector<ResolvedProfile> profiles_;
  HeldInputs<kHeldCount> hold_;
  long k_ = 0;  // samples taken
  mutable Truth truth_;
  mutable bool truth_complete_ = false;
  CvodeStats base_;  // counters carried over reinitialisations and rebuilds
  long reinits_ = 0, rebuilds_ = 0;
};

}  // namespace ehsa::plant
