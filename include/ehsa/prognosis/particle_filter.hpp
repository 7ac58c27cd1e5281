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
//   optional: void propagate(const State* src, State* dst, size_t n, double dt, core::Rng&,
//             double* scratch) const;  // n transitions at once, bit-identical to them
//   double log_likelihood(const State&, double measurement) const; // up to a constant
//   double predicted_measurement(const State&) const;
//   double measurement_variance(double predicted) const;  // r^2 at a predicted measurement
//   double indicator(const State&) const;                // compared with the hazard zone
//   core::Status set_noise_scale(double); double noise_scale() const;  // adaptation hook
//
// Weights: log-domain, normalised by log-sum-exp after every update (eq. (18) in logs:
// log w_t = log w_{t-1} + log p(y_t | x_t) - log sum), so likelihoods far below the double
// range (e.g. all about exp(-1e4)) still give a proper weight set. Only when every log-weight
// is -inf does update() report kDegenerate (and keep the previous particle set). Linear
// weights below exp(-708) of the largest are 0 (log_weight() keeps the exact value).
//
// Speed: the update runs in passes over the particle arrays so that the arithmetic vectorises
// (the model's optional batched propagate(), a branch-free exponential, sums in
// sum_ordered's fixed four-lane order); the order of every floating-point operation is fixed
// in the source, so the bits are the same on every IEEE-754 target (x86-64 with SSE2 lanes,
// aarch64, the Cortex-M7's scalar FPU: tests/golden/determinism_*.txt).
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
// Memory: ParticleFilter<GrowthModel, 1000> holds two particle buffers, log-weights, weights,
// scratch and indices (sizeof, tests/prognosis/test_particle_filter.cpp prints it); the
// prediction's buffers are in Predictor.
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
#include "ehsa/prognosis/resampling.hpp"

namespace ehsa::prognosis {

namespace detail {
// Optional batched transition of the model concept:
//   void propagate(const State* src, State* dst, std::size_t n, double dt, core::Rng&,
//                  double* scratch /* n doubles */) const;
// bit-identical to n calls of transition() in order (GrowthModel has one).
template <typename M, typename = void>
struct HasPropagate : std::false_type {};
template <typename M>
struct HasPropagate<M, std::void_t<decltype(std::declval<const M&>().propagate(
                           static_cast<const typename M::State*>(nullptr),
                           static_cast<typename M::State*>(nullptr), std::size_t{0}, 0.0,
                           std::declval<core::Rng&>(), static_cast<double*>(nullptr)))>>
    : std::true_type {};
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

 public:
  using State = typename Model::State;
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
    cur_ = 0;
    const double log_w = -std::log(static_cast<double>(n_));
    const double w = 1.0 / static_cast<double>(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      particles_[0][i] = model_.sample_initial(rng_);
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
      for (std::size_t d = 0; d < Model::kStateDim; ++d)
        if (!std::isfinite(states[i][d])) return core::Status::kNotFinite;
      if (log_weights[i] > m) m = log_weights[i];
    }
    if (m == -std::numeric_limits<double>::infinity()) return core::Status::kDegenerate;
    n_ = n;
    cur_ = 0;
    for (std::size_t i = 0; i < n; ++i) {
      particles_[0][i] = states[i];
      tmp_[i] = log_weights[i];
    }
    normalise_from_tmp(m);
    return core::Status::kOk;
  }

  // One filter step: propagate by dt, weight by the measurement, maybe resample, adapt.
  core::Status update(double measurement, double dt) noexcept {
    if (!initialized_) return core::Status::kNotInitialized;
    if (!std::isfinite(measurement) || !std::isfinite(dt)) return core::Status::kNotFinite;
    if (!(dt > 0.0)) return core::Status::kInvalidArgument;

    const std::size_t nxt = 1 - cur_;
    State* src = particles_[cur_].data();
    State* dst = particles_[nxt].data();
    const double neg_inf = -std::numeric_limits<double>::infinity();
    const double pos_inf = std::numeric_limits<double>::infinity();
    // Local copies: the stores into the particle arrays could alias the members, which
    // would force the generator state and model parameters through memory every particle.
    core::Rng rng = rng_;
    const Model model = model_;
    if constexpr (detail::HasPropagate<Model>::value) {
      model.propagate(src, dst, n_, dt, rng, tmp_.data());
    } else {
      for (std::size_t i = 0; i < n_; ++i) dst[i] = model.transition(src[i], dt, rng);
    }
    for (std::size_t i = 0; i < n_; ++i) {
      double lw = log_w_[i] + model.log_likelihood(dst[i], measurement);
      // NaN (and a model's +inf) likelihoods count as impossible.
      if (!(lw > neg_inf && lw < pos_inf)) lw = neg_inf;
      tmp_[i] = lw;
    }
    const double m = max_of(tmp_.data(), n_);
    rng_ = rng;
    if (m == neg_inf) {
      ++degenerate_count_;
      return core::Status::kDegenerate;  // particles_[cur_] and the weights are untouched
    }
    // Prior predictive moments (propagated particles, previous weights) for the innovation.
    double mean_y = 0.0, mean_y2 = 0.0;
    if (config_.adaptation.enabled) {
      for (std::size_t i = 0; i < n_; ++i) {
        const double yi = model_.predicted_measurement(dst[i]);
        mean_y += w_[i] * yi;
        mean_y2 += w_[i] * yi * yi;
      }
    }
    cur_ = nxt;
    const bool always = config_.policy == ResamplingPolicy::kEveryStep;
    normalise_from_tmp(m, !always);  // resample_now() resets the log-weights and the ESS

    resampled_last_ = always || ess_ < config_.ess_threshold * static_cast<double>(n_);
    if (resampled_last_) resample_now();

    if (config_.adaptation.enabled) adapt(measurement, mean_y, mean_y2);
    ++update_count_;
    return core::Status::kOk;
  }

  // --- observers --------------------------------------------------------------------------
  bool initialized() const noexcept { return initialized_; }
  std::size_t size() const noexcept { return n_; }
  const State& particle(std::size_t i) const noexcept { return particles_[cur_][i]; }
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
    for (std::size_t i = 0; i < n_; ++i) s += w_[i] * particles_[cur_][i][d];
    return s;
  }
  double variance(std::size_t d) const noexcept {
    const double mu = mean(d);
    double s = 0.0;
    for (std::size_t i = 0; i < n_; ++i) {
      const double e = particles_[cur_][i][d] - mu;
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

  // tmp_ holds unnormalised log-weights with maximum m (finite): log-sum-exp normalisation.
  // One exp per particle (exp_in_range: no libm call, platform-independent bits) in a
  // branch-free loop that vectorises; the log of the sum once; sums in sum_ordered's fixed
  // order. A weight below exp(-708) of the largest one (-inf included) is set to 0 in w_
  // (it could not be drawn by any resampler at n <= 1e300 anyway); log_w_ keeps its exact
  // value. The clamp is at a run-time value (m - 708): at a literal the compiler would fold
  // the clamped lanes' exponential into a constant and a branch, and not vectorise.
  // with_log_weights = false (a resampling follows, which resets log_w_, w_ and ess_): w_ is
  // left unnormalised (the resamplers scale by the sum) and the log-weights and ESS skipped.
  void normalise_from_tmp(double m, bool with_log_weights = true) noexcept {
    const double floor = m - 708.0;
    for (std::size_t i = 0; i < n_; ++i) {
      const double c = tmp_[i] >= floor ? tmp_[i] : floor;
      const double keep = tmp_[i] >= floor ? 1.0 : 0.0;
      w_[i] = exp_in_range(c - m) * keep;
    }
    if (!with_log_weights) return;
    const double s = sum_ordered(w_.data(), n_);  // >= 1: the maximum contributes exp(0)
    const double log_s = std::log(s);
    const double inv_s = 1.0 / s;
    for (std::size_t i = 0; i < n_; ++i) {
      w_[i] *= inv_s;
      log_w_[i] = tmp_[i] - m - log_s;
    }
    ess_ = 1.0 / sum_squares_ordered(w_.data(), n_);
  }

  // Largest of v[0..n) (no NaN there), by two interleaved compare chains: the maximum does not
  // depend on the order.
  static double max_of(const double* v, std::size_t n) noexcept {
    double m0 = -std::numeric_limits<double>::infinity(), m1 = m0;
    std::size_t i = 0;
    for (; i + 2 <= n; i += 2) {
      m0 = v[i] > m0 ? v[i] : m0;
      m1 = v[i + 1] > m1 ? v[i + 1] : m1;
    }
    if (i < n) m0 = v[i] > m0 ? v[i] : m0;
    return m0 > m1 ? m0 : m1;
  }

  void resample_now() noexcept {
    // Cannot fail: n_ >= 1 and the weights are normalised with a positive sum.
    (void)resample(config_.scheme, w_.data(), n_, rng_, idx_.data(), tmp_.data());
    const std::size_t nxt = 1 - cur_;
    const State* src = particles_[cur_].data();
    State* dst = particles_[nxt].data();
    for (std::size_t k = 0; k < n_; ++k) dst[k] = src[idx_[k]];
    cur_ = nxt;
    const double log_w = -std::log(static_cast<double>(n_));
    const double w = 1.0 / static_cast<double>(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      log_w_[i] = log_w;
      w_[i] = w;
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
  std::size_t cur_ = 0;
  std::array<std::array<State, kMaxParticles>, 2> particles_{};
  std::array<double, kMaxParticles> log_w_{};
  std::array<double, kMaxParticles> w_{};
  std::array<double, kMaxParticles> tmp_{};
  std::array<std::size_t, kMaxParticles> idx_{};
  double ess_ = 0.0;
  bool initialized_ = false;
  bool resampled_last_ = false;
  std::uint64_t update_count_ = 0;
  std::uint64_t degenerate_count_ = 0;
  double innovation_ewma_ = 1.0;
};

}  // namespace ehsa::prognosis
