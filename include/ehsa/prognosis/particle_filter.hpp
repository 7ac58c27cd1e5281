#pragma once
// SIR particle filter with long-term failure prediction (seed 001 sec. 6.2, eqs. (16)-(18);
// Orchard & Vachtsevanos 2009; Acuna & Orchard 2018). Allocation-free after construction: every
// buffer is a member sized by the compile-time capacities, so the object is large (see
// sizeof; put it in static storage or inside an owner that is). Never throws; fallible calls
// return core::Status and leave the filter unchanged on bad input.
//
// Model concept (static polymorphism; GrowthModel is the reference implementation):
//   using State = ...;                                   // operator[] over kStateDim doubles
//   static constexpr std::size_t kStateDim;
//   bool configured() const;
//   State sample_initial(core::Rng&) const;
//   State transition(const State&, double dt, core::Rng&) const;   // with process noise
//   optional: void propagate(double* const* comp, size_t n, double dt, core::Rng&) const;
//             // n transitions at once on structure-of-arrays state (comp[d][i]: component d
//             // of particle i), in place, bit-identical to n transition() calls in order
//   double log_likelihood(const State&, double measurement) const; // up to a constant
//   double predicted_measurement(const State&) const;
//   double measurement_variance(double predicted) const;  // r^2 at a predicted measurement
//   double indicator(const State&) const;                // compared with the hazard zone
//   core::Status set_noise_scale(double); double noise_scale() const;  // adaptation hook
//
// Weights: log-domain, normalised by log-sum-exp after every update (eq. (18) in logs:
// log w_t = log w_{t-1} + log p(y_t | x_t) - log sum), so likelihoods far below the double
// range (e.g. all about exp(-1e4)) still give a proper weight set. Only when every log-weight
// is -inf does update() report kDegenerate: the measurement is discarded, the weights are kept
// bit for bit, and the particles stay propagated by dt (a prediction step without the update:
// the set stays at the time of the measurement, which the caller's clock has reached; the
// engine's next update propagates only by the time since this one). Linear weights below
// exp(-708) of the largest are 0 (log_weight() keeps the exact value).
//
// Speed (issue 15): the particles are a structure of arrays, updated in place (one buffer);
// the update runs in passes over them: the model's optional batched propagate(), the
// log-likelihood and its maximum, then one pass that stores the log-weights and their
// exponentials two lanes at a time (lanes.hpp; exp_in_range is branch-free), sums in
// sum_ordered's fixed four-lane order, and resampling as copy counts (resampling.hpp) laid out
// from a copy in the spare log-weight array. The order of every floating-point operation is fixed in the source, so the bits
// are the same on every IEEE-754 target (x86-64 with SSE2 lanes, aarch64 with NEON, the
// Cortex-M7's scalar FPU: tests/golden/determinism_*.txt).
//
// Innovation-based adaptation (outer loop, optional): nu^2 = (y - E[y])^2 / (Var[x] + r^2)
// from the prior (propagated, not yet re-weighted) particle set; its exponential moving
// average should be 1 when the model fits. Above `high` the growth parameter's random-walk sd
// is scaled up by up_factor per update, below `low` down by down_factor, within
// [min_scale, max_scale].
//
// Prediction: the long-term failure prediction lives in Predictor (predictor.hpp), which
// copies the filter's particle set, model and weights when it starts. An engine with several
// filters shares one Predictor (one set of prediction buffers) among them.
//
// Randomness: the filter draws from Rng(seed, stream 0); a prediction started after u updates
// draws from Rng(seed, kPredictionStreamBase + u) (Predictor), so running predictions or not
// never changes the filter's own sequence. Same seed and inputs -> bit-identical outputs.
//
// Memory: ParticleFilter<GrowthModel, 1000> holds one particle buffer (kStateDim arrays of
// doubles), the log-weights, the weights and 16-bit copy counts: 34,344 B on x86-64, with
// Predictor<GrowthModel, 1000, 512> under 64 KiB for a chain (sizeof,
// tests/prognosis/test_predictor.cpp checks the sum). The weights double as the residual
// resampler's scratch; no other scratch is kept.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "ehsa/core/rng.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/prognosis/det_math.hpp"
#include "ehsa/prognosis/lanes.hpp"
#include "ehsa/prognosis/resampling.hpp"

namespace ehsa::prognosis {

namespace detail {
// Optional batched transition of the model concept:
//   void propagate(double* const* comp, std::size_t n, double dt, core::Rng&) const;
// in place on structure-of-arrays state, bit-identical to n calls of transition() in order
// (GrowthModel has one).
template <typename M, typename = void>
struct HasPropagate : std::false_type {};
template <typename M>
struct HasPropagate<M, std::void_t<decltype(std::declval<const M&>().propagate(
                           static_cast<double* const*>(nullptr), std::size_t{0}, 0.0,
                           std::declval<core::Rng&>()))>> : std::true_type {};

// n particles of a structure-of-arrays state (comp[d][i]) advanced by dt: the model's batched
// propagate() when it has one, otherwise one transition() per particle, in order.
template <typename Model>
inline void propagate_soa(const Model& model, double* const* comp, std::size_t n, double dt,
                          core::Rng& rng) noexcept {
  if constexpr (HasPropagate<Model>::value) {
    model.propagate(comp, n, dt, rng);
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      typename Model::State s{};
      for (std::size_t d = 0; d < Model::kStateDim; ++d) s[d] = comp[d][i];
      s = model.transition(s, dt, rng);
      for (std::size_t d = 0; d < Model::kStateDim; ++d) comp[d][i] = s[d];
    }
  }
}
}  // namespace detail

enum class ResamplingPolicy : std::uint8_t {
  kEveryStep,     // resample after every update (plain SIR)
  kWhenEssBelow,  // resample when ESS < ess_threshold * N; otherwise weights are multiplied
};

struct AdaptationConfig {
  bool enabled = false;
  double smoothing = 0.8;    // EWMA factor on nu^2, in [0, 1)
  double high = 2.0;         // EWMA above: innovations persistently large
  double low = 0.5;          // EWMA below: persistently small
  double up_factor = 1.25;   // > 1
  double down_factor = 0.95; // in (0, 1)
  double min_scale = 0.25;
  double max_scale = 16.0;
};

struct FilterConfig {
  std::size_t particle_count = 0;  // 1 .. capacity
  ResamplingScheme scheme = ResamplingScheme::kSystematic;
  ResamplingPolicy policy = ResamplingPolicy::kEveryStep;
  double ess_threshold = 0.5;  // fraction of N, in [0, 1], for kWhenEssBelow
  std::uint64_t seed = 1;
  AdaptationConfig adaptation{};
};

template <typename Model, std::size_t kMaxParticles>
class ParticleFilter {
  static_assert(kMaxParticles >= 1, "capacity must be at least one particle");
  static_assert(kMaxParticles <= kMaxWideResampleParticles, "capacity above the copy counts'");

 public:
  using State = typename Model::State;
  static constexpr std::size_t kDim = Model::kStateDim;
  static constexpr std::size_t kCapacity = kMaxParticles;
  // Random streams: the filter's draws and each prediction's draws (Predictor) are separate
  // sequences of the same seed, so predictions do not change the filter's future.
  static constexpr std::uint64_t kFilterStream = 0;
  static constexpr std::uint64_t kPredictionStreamBase = 0x9000000000000000ULL;

  // Configures and draws the initial particle set from the model's prior.
  core::Status init(const Model& model, const FilterConfig& config) noexcept {
    const core::Status s = check_config(model, config);
    if (s != core::Status::kOk) return s;
    model_ = model;
    config_ = config;
    n_ = config.particle_count;
    rng_.reseed(config.seed, kFilterStream);
    const double log_w = -std::log(static_cast<double>(n_));
    const double w = 1.0 / static_cast<double>(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      put(i, model_.sample_initial(rng_));
      log_w_[i] = log_w;
      w_[i] = w;
    }
    ess_ = static_cast<double>(n_);
    reset_run_state();
    initialized_ = true;
    return core::Status::kOk;
  }

  // Replaces the particle set (e.g. a known test configuration or a restored state).
  // log_weights need not be normalised; they are, here. Needs init() first.
  core::Status set_particles(const State* states, const double* log_weights,
                             std::size_t n) noexcept {
    if (!initialized_) return core::Status::kNotInitialized;
    if (states == nullptr || log_weights == nullptr || n == 0)
      return core::Status::kInvalidArgument;
    if (n > kMaxParticles) return core::Status::kCapacityExceeded;
    double m = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isnan(log_weights[i]) || log_weights[i] == std::numeric_limits<double>::infinity())
        return core::Status::kNotFinite;
      for (std::size_t d = 0; d < kDim; ++d)
        if (!std::isfinite(states[i][d])) return core::Status::kNotFinite;
      if (log_weights[i] > m) m = log_weights[i];
    }
    if (m == -std::numeric_limits<double>::infinity()) return core::Status::kDegenerate;
    n_ = n;
    for (std::size_t i = 0; i < n; ++i) {
      put(i, states[i]);
      log_w_[i] = log_weights[i];
    }
    normalise_log_weights(m);
    return core::Status::kOk;
  }

  // One filter step: propagate by dt, weight by the measurement, maybe resample, adapt.
  core::Status update(double measurement, double dt) noexcept {
    if (!initialized_) return core::Status::kNotInitialized;
    if (!std::isfinite(measurement) || !std::isfinite(dt)) return core::Status::kNotFinite;
    if (!(dt > 0.0)) return core::Status::kInvalidArgument;

    const double neg_inf = -std::numeric_limits<double>::infinity();
    // Local copies: the stores into the particle arrays could alias the members, which
    // would force the generator state and model parameters through memory every particle.
    core::Rng rng = rng_;
    const Model model = model_;
    double* comp[kDim];
    for (std::size_t d = 0; d < kDim; ++d) comp[d] = comp_[d].data();
    detail::propagate_soa(model, comp, n_, dt, rng);
    rng_ = rng;
    // The largest log-weight; nothing is stored yet, so a degenerate update keeps the weights.
    double m0 = neg_inf, m1 = neg_inf;  // two compare chains: the maximum has no order
    std::size_t i = 0;
    for (; i + 2 <= n_; i += 2) {
      const double l0 = log_weight_after(model, i, measurement);
      const double l1 = log_weight_after(model, i + 1, measurement);
      m0 = l0 > m0 ? l0 : m0;
      m1 = l1 > m1 ? l1 : m1;
    }
    if (i < n_) {
      const double l0 = log_weight_after(model, i, measurement);
      m0 = l0 > m0 ? l0 : m0;
    }
    const double m = m0 > m1 ? m0 : m1;
    if (m == neg_inf) {
      ++degenerate_count_;
      return core::Status::kDegenerate;  // the weights are untouched (see the header)
    }
    // Prior predictive moments (propagated particles, previous weights) for the innovation.
    double mean_y = 0.0, mean_y2 = 0.0;
    if (config_.adaptation.enabled) {
      for (std::size_t k = 0; k < n_; ++k) {
        const double yk = model_.predicted_measurement(particle(k));
        mean_y += w_[k] * yk;
        mean_y2 += w_[k] * yk * yk;
      }
    }
    for (std::size_t k = 0; k < n_; ++k) log_w_[k] = log_weight_after(model, k, measurement);
    const bool always = config_.policy == ResamplingPolicy::kEveryStep;
    normalise_log_weights(m, !always);  // resample_now() resets the log-weights and the ESS

    resampled_last_ = always || ess_ < config_.ess_threshold * static_cast<double>(n_);
    if (resampled_last_) resample_now();

    if (config_.adaptation.enabled) adapt(measurement, mean_y, mean_y2);
    ++update_count_;
    return core::Status::kOk;
  }

  // --- observers --------------------------------------------------------------------------
  bool initialized() const noexcept { return initialized_; }
  std::size_t size() const noexcept { return n_; }
  // Particle i (a copy: the set is stored as a structure of arrays).
  State particle(std::size_t i) const noexcept {
    State st{};
    for (std::size_t d = 0; d < kDim; ++d) st[d] = comp_[d][i];
    return st;
  }
  // Component d of every particle (size() values).
  const double* component(std::size_t d) const noexcept { return comp_[d].data(); }
  double weight(std::size_t i) const noexcept { return w_[i]; }
  double log_weight(std::size_t i) const noexcept { return log_w_[i]; }
  double ess() const noexcept { return ess_; }
  bool resampled_last() const noexcept { return resampled_last_; }
  std::uint64_t update_count() const noexcept { return update_count_; }
  std::uint64_t degenerate_count() const noexcept { return degenerate_count_; }
  double innovation_ewma() const noexcept { return innovation_ewma_; }
  double noise_scale() const noexcept { return model_.noise_scale(); }
  const Model& model() const noexcept { return model_; }
  const FilterConfig& config() const noexcept { return config_; }

  // Weighted mean of state component d.
  double mean(std::size_t d) const noexcept {
    double s = 0.0;
    const double* c = comp_[d].data();
    for (std::size_t i = 0; i < n_; ++i) s += w_[i] * c[i];
    return s;
  }
  double variance(std::size_t d) const noexcept {
    const double mu = mean(d);
    double s = 0.0;
    const double* c = comp_[d].data();
    for (std::size_t i = 0; i < n_; ++i) {
      const double e = c[i] - mu;
      s += w_[i] * e * e;
    }
    return s;
  }

 private:
  static core::Status check_config(const Model& model, const FilterConfig& c) noexcept {
    if (!model.configured()) return core::Status::kNotInitialized;
    if (c.particle_count == 0) return core::Status::kInvalidArgument;
    if (c.particle_count > kMaxParticles) return core::Status::kCapacityExceeded;
    if (!std::isfinite(c.ess_threshold) || c.ess_threshold < 0.0 || c.ess_threshold > 1.0)
      return core::Status::kInvalidArgument;
    if (c.scheme != ResamplingScheme::kSystematic && c.scheme != ResamplingScheme::kStratified &&
        c.scheme != ResamplingScheme::kResidual && c.scheme != ResamplingScheme::kMultinomial)
      return core::Status::kInvalidArgument;
    const AdaptationConfig& a = c.adaptation;
    if (a.enabled) {
      if (!(a.smoothing >= 0.0 && a.smoothing < 1.0) || !(a.low > 0.0 && a.low < a.high) ||
          !(a.up_factor > 1.0) || !(a.down_factor > 0.0 && a.down_factor < 1.0) ||
          !(a.min_scale > 0.0 && a.min_scale <= 1.0 && a.max_scale >= 1.0) ||
          !std::isfinite(a.high) || !std::isfinite(a.up_factor) || !std::isfinite(a.max_scale))
        return core::Status::kInvalidArgument;
    }
    return core::Status::kOk;
  }

  void reset_run_state() noexcept {
    resampled_last_ = false;
    update_count_ = 0;
    degenerate_count_ = 0;
    innovation_ewma_ = 1.0;
  }

  void put(std::size_t i, const State& st) noexcept {
    for (std::size_t d = 0; d < kDim; ++d) comp_[d][i] = st[d];
  }

  // Unnormalised log-weight of propagated particle i: NaN (and a model's +inf) likelihoods
  // count as impossible.
  double log_weight_after(const Model& model, std::size_t i, double y) const noexcept {
    const double lw = log_w_[i] + model.log_likelihood(particle(i), y);
    return lw > -std::numeric_limits<double>::infinity() &&
                   lw < std::numeric_limits<double>::infinity()
               ? lw
               : -std::numeric_limits<double>::infinity();
  }

  // log_w_ holds unnormalised log-weights with maximum m (finite): log-sum-exp normalisation.
  // One exp per particle (exp_in_range: no libm call, platform-independent bits), two lanes at
  // a time (lanes.hpp: each lane the same bits as the scalar expression); the log of the sum
  // once; sums in sum_ordered's fixed order. A weight below exp(-708) of the largest one (-inf
  // included) is set to 0 in w_ (it could not be drawn by any resampler at n <= 1e300 anyway);
  // log_w_ keeps its exact value.
  // with_log_weights = false (a resampling follows, which resets log_w_, w_ and ess_): w_ is
  // left unnormalised (the resamplers scale by the sum) and the log-weights and ESS skipped.
  void normalise_log_weights(double m, bool with_log_weights = true) noexcept {
    const double floor = m - 708.0;
    std::size_t i = 0;
    for (; i + 2 <= n_; i += 2) {
      const lanes::V2d t = lanes::load(&log_w_[i]);
      const auto in = t >= floor;
      const lanes::V2d c = lanes::select(in, t, lanes::broadcast(floor));
      const lanes::V2d keep = lanes::select(in, lanes::broadcast(1.0), lanes::broadcast(0.0));
      lanes::store(&w_[i], exp_in_range_t(c - m) * keep);
    }
    if (i < n_) {
      const double t = log_w_[i];
      w_[i] = exp_in_range((t >= floor ? t : floor) - m) * (t >= floor ? 1.0 : 0.0);
    }
    if (!with_log_weights) return;
    const double s = sum_ordered(w_.data(), n_);  // >= 1: the maximum contributes exp(0)
    const double log_s = std::log(s);
    const double inv_s = 1.0 / s;
    for (std::size_t k = 0; k < n_; ++k) {
      w_[k] *= inv_s;
      log_w_[k] = log_w_[k] - m - log_s;
    }
    ess_ = 1.0 / sum_squares_ordered(w_.data(), n_);
  }

  void resample_now() noexcept {
    // Cannot fail: n_ >= 1 and the weights have a positive sum. The weights and log-weights
    // are reset below, so until then they are scratch: w_ for the residual scheme's residuals,
    // log_w_ for a copy of one state component at a time, laid back out by the copy counts
    // (the old gather into a second particle buffer, without the buffer).
    (void)resample_counts(config_.scheme, w_.data(), n_, rng_, counts_.data(), w_.data());
    for (std::size_t d = 0; d < kDim; ++d) {
      double* const copy = log_w_.data();
      for (std::size_t k = 0; k < n_; ++k) copy[k] = comp_[d][k];
      apply_counts(counts_.data(), n_, copy, comp_[d].data());
    }
    const double log_w = -std::log(static_cast<double>(n_));
    const double w = 1.0 / static_cast<double>(n_);
    for (std::size_t k = 0; k < n_; ++k) {
      log_w_[k] = log_w;
      w_[k] = w;
    }
    ess_ = static_cast<double>(n_);
  }

  void adapt(double y, double mean_y, double mean_y2) noexcept {
    const AdaptationConfig& a = config_.adaptation;
    double var = mean_y2 - mean_y * mean_y;
    if (var < 0.0) var = 0.0;
    const double e = y - mean_y;
    const double nu2 = e * e / (var + model_.measurement_variance(mean_y));
    if (!std::isfinite(nu2)) return;
    innovation_ewma_ = a.smoothing * innovation_ewma_ + (1.0 - a.smoothing) * nu2;
    double scale = model_.noise_scale();
    if (innovation_ewma_ > a.high) scale *= a.up_factor;
    else if (innovation_ewma_ < a.low) scale *= a.down_factor;
    if (scale > a.max_scale) scale = a.max_scale;
    if (scale < a.min_scale) scale = a.min_scale;
    (void)model_.set_noise_scale(scale);  // finite and > 0 by the clamps
  }

  Model model_{};
  FilterConfig config_{};
  core::Rng rng_{};
  std::size_t n_ = 0;
  // comp_[d][i]; two slack entries for apply_counts() (resampling.hpp).
  std::array<std::array<double, kMaxParticles + kResampleSlack>, kDim> comp_{};
  std::array<double, kMaxParticles> log_w_{};
  std::array<double, kMaxParticles> w_{};
  // 16-bit copy counts up to 65535 particles (resampling.hpp), 32-bit above.
  using Count = std::conditional_t<(kMaxParticles <= kMaxResampleParticles), ParticleCount,
                                   WideParticleCount>;
  std::array<Count, kMaxParticles> counts_{};
  double ess_ = 0.0;
  bool initialized_ = false;
  bool resampled_last_ = false;
  std::uint64_t update_count_ = 0;
  std::uint64_t degenerate_count_ = 0;
  double innovation_ewma_ = 1.0;
};

}  // namespace ehsa::prognosis
