#pragma once
// Long-term failure prediction from a particle filter's posterior (seed 001 sec. 6.2; Acuna &
// Orchard 2018), in slices bounded per call. Allocation-free: every buffer is a member sized by
// the compile-time capacities. Never throws; fallible calls return core::Status.
//
// start() copies the filter's particle set, weights and model (with its noise scale at that
// moment); the filter may then go on updating. Each particle of the copy is propagated with the
// model (process noise included, no measurements) for up to horizon_steps; with m_i(0) = w_i,
//   P(T = k) = sum_i m_i(k) h(x_i(k)),  m_i(k+1) = m_i(k) (1 - h(x_i(k)))
// which is sum_i w_i h_i(k) prod_{j<k} (1 - h_i(j)); k = 0 is the hazard at the current time.
// sum_i m_i(K + 1) is the mass beyond the horizon. Particles with m_i = 0 are no longer
// propagated: at the end of every step the live ones are moved to the front, in their order
// (a stable compaction), so each step is one pass over a contiguous structure of arrays
// through the model's batched propagate() (issue 15), and the pmf sums and random draws run
// over the live particles in the filter's order, exactly as a loop that skips dead ones.
// continue_prediction(budget) visits at most `budget` (live particle, step) pairs and returns
// kBudgetExhausted until done; the order of operations and random draws does not depend on
// the split, so the result is bit-identical to an unsplit run.
//
// Randomness: a prediction started after the filter's u-th update draws from
// Rng(filter seed, ParticleFilter::kPredictionStreamBase + u), so the result depends only on
// the filter's state, never on when (or by whom) the prediction is run. That is what lets an
// engine with several filters share one Predictor: a queued prediction started later from an
// unchanged filter gives the same bits.
//
// Memory: Predictor<GrowthModel, 1000, 512> holds the particle copy (kStateDim arrays), the
// alive masses, the pmf and the summary: 31,032 B on x86-64 (sizeof, test_predictor.cpp).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "ehsa/core/rng.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/prognosis/hazard_zone.hpp"
#include "ehsa/prognosis/particle_filter.hpp"
#include "ehsa/prognosis/rul_summary.hpp"

namespace ehsa::prognosis {

struct PredictionConfig {
  HazardZone hazard{};
  double dt = 0.0;                // prediction step (> 0), the unit of the RUL
  std::size_t horizon_steps = 0;  // 1 .. the predictor's horizon capacity
  RulSummaryConfig summary{};
};

template <typename Model, std::size_t kMaxParticles, std::size_t kMaxHorizon = 512>
class Predictor {
  static_assert(kMaxParticles >= 1, "capacity must be at least one particle");
  static_assert(kMaxHorizon >= 1, "horizon capacity must be at least one step");

 public:
  using State = typename Model::State;
  static constexpr std::size_t kDim = Model::kStateDim;
  static constexpr std::size_t kCapacity = kMaxParticles;
  static constexpr std::size_t kHorizonCapacity = kMaxHorizon;

  // Starts a prediction from the filter's current posterior (any filter type with the
  // ParticleFilter observers: initialized(), size(), particle(i), weight(i), model(), config(),
  // update_count(), kPredictionStreamBase). On success a prediction in progress is abandoned
  // (and the pmf of the last completed one is overwritten); a refused start changes nothing.
  template <typename Filter>
  core::Status start(const Filter& filter, const PredictionConfig& config) noexcept {
    if (!filter.initialized()) return core::Status::kNotInitialized;
    if (filter.size() > kMaxParticles) return core::Status::kCapacityExceeded;
    if (!config.hazard.configured() || !std::isfinite(config.dt) || !(config.dt > 0.0) ||
        config.horizon_steps == 0)
      return core::Status::kInvalidArgument;
    if (config.horizon_steps > kMaxHorizon) return core::Status::kCapacityExceeded;
    const core::Status s = validate(config.summary);
    if (s != core::Status::kOk) return s;
    config_ = config;
    model_ = filter.model();
    rng_.reseed(filter.config().seed, Filter::kPredictionStreamBase + filter.update_count());
    // Only particles with mass enter (a zero-weight one would never be propagated).
    live_ = 0;
    for (std::size_t i = 0; i < filter.size(); ++i) {
      const double w = filter.weight(i);
      if (!(w > 0.0)) continue;
      const State st = filter.particle(i);
      for (std::size_t d = 0; d < kDim; ++d) comp_[d][live_] = st[d];
      alive_mass_[live_] = w;
      ++live_;
    }
    for (std::size_t k = 0; k <= config.horizon_steps; ++k) pmf_[k] = 0.0;
    step_ = 0;
    index_ = 0;
    active_ = true;
    done_ = false;
    return core::Status::kOk;
  }

  // Visits at most `budget` (particle, step) pairs; kBudgetExhausted until the prediction is
  // complete, then kOk (and rul() is valid). *used (optional) receives the pairs visited.
  core::Status continue_prediction(std::size_t budget, std::size_t* used = nullptr) noexcept {
    if (used != nullptr) *used = 0;
    if (!active_) return done_ ? core::Status::kOk : core::Status::kNotReady;
    if (budget == 0) return core::Status::kInvalidArgument;
    const std::size_t given = budget;
    const HazardZone& hz = config_.hazard;
    const double dt = config_.dt;
    const std::size_t horizon = config_.horizon_steps;
    // Local copies for the inner loop: the stores into the particle arrays could alias the
    // members, which would force the generator state through memory every particle.
    core::Rng rng = rng_;
    const Model model = model_;
    while (step_ <= horizon && live_ > 0) {
      const std::size_t i0 = index_;
      const std::size_t i1 = live_ - i0 < budget ? live_ : i0 + budget;
      if (step_ > 0) {
        double* comp[kDim];
        for (std::size_t d = 0; d < kDim; ++d) comp[d] = comp_[d].data() + i0;
        detail::propagate_soa(model, comp, i1 - i0, dt, rng);
      }
      double p_k = pmf_[step_];
      for (std::size_t i = i0; i < i1; ++i) {
        const double mass = alive_mass_[i];
        const double h = hz.probability(model.indicator(particle(i)));
        p_k += mass * h;
        alive_mass_[i] = mass * (1.0 - h);
      }
      pmf_[step_] = p_k;
      budget -= i1 - i0;
      if (i1 < live_) {  // budget ran out inside this step
        index_ = i1;
        rng_ = rng;
        if (used != nullptr) *used = given - budget;
        return core::Status::kBudgetExhausted;
      }
      compact_live();
      index_ = 0;
      ++step_;
      if (live_ > 0 && budget == 0 && step_ <= horizon) {
        rng_ = rng;
        if (used != nullptr) *used = given;
        return core::Status::kBudgetExhausted;
      }
    }
    rng_ = rng;
    if (used != nullptr) *used = given - budget;
    double beyond = 0.0;
    for (std::size_t i = 0; i < live_; ++i) beyond += alive_mass_[i];
    active_ = false;
    done_ = true;
    return summarize_failure_pmf(pmf_.data(), horizon + 1, beyond, dt, config_.summary, rul_);
  }

  // start() and continue_prediction() to the end in one call.
  template <typename Filter>
  core::Status predict(const Filter& filter, const PredictionConfig& config) noexcept {
    const core::Status s = start(filter, config);
    if (s != core::Status::kOk) return s;
    return continue_prediction(std::numeric_limits<std::size_t>::max());
  }

  // Abandons a prediction in progress. rul() keeps the last completed summary; the pmf, dt()
  // and pmf_size() belong to the abandoned prediction's start (read them only when done()).
  void cancel() noexcept { active_ = false; }

  bool active() const noexcept { return active_; }
  bool done() const noexcept { return done_; }
  const RulSummary& rul() const noexcept { return rul_; }
  // P(T = k), k = 0 .. horizon_steps (valid once done()).
  std::size_t pmf_size() const noexcept { return config_.horizon_steps + 1; }
  double pmf(std::size_t k) const noexcept { return pmf_[k]; }
  const double* pmf_data() const noexcept { return pmf_.data(); }
  double dt() const noexcept { return config_.dt; }

 private:
  State particle(std::size_t i) const noexcept {
    State st{};
    for (std::size_t d = 0; d < kDim; ++d) st[d] = comp_[d][i];
    return st;
  }
  // Keeps the particles with mass left (> 0; a NaN mass is dead too), in order, at the front.
  void compact_live() noexcept {
    std::size_t j = 0;
    for (std::size_t i = 0; i < live_; ++i) {
      if (!(alive_mass_[i] > 0.0)) continue;
      if (j != i) {
        alive_mass_[j] = alive_mass_[i];
        for (std::size_t d = 0; d < kDim; ++d) comp_[d][j] = comp_[d][i];
      }
      ++j;
    }
    live_ = j;
  }

  PredictionConfig config_{};
  Model model_{};
  core::Rng rng_{};
  std::array<std::array<double, kMaxParticles>, kDim> comp_{};  // live particles first
  std::array<double, kMaxParticles> alive_mass_{};
  std::array<double, kMaxHorizon + 1> pmf_{};
  std::size_t live_ = 0;   // particles with mass, at the front of comp_ and alive_mass_
  std::size_t step_ = 0;
  std::size_t index_ = 0;  // the next live particle of step_ (a slice ended inside the step)
  bool active_ = false;
  bool done_ = false;
  RulSummary rul_{};
};

}  // namespace ehsa::prognosis
