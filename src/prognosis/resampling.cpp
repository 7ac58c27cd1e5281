#include "ehsa/prognosis/resampling.hpp"

#include <cmath>

namespace ehsa::prognosis {
namespace {

// Walks the cumulative weights with the next point u (non-decreasing between calls).
class CumulativeWalk {
 public:
  CumulativeWalk(const double* w, std::size_t n) noexcept : w_(w), n_(n), c_(w[0]) {}
  std::size_t select(double u) noexcept {
    while (u >= c_ && i_ + 1 < n_) {
      ++i_;
      c_ += w_[i_];
    }
    // Only reached with a zero weight when rounding put u at the very end of the sum: step
    // back to the last particle that carries mass (never choose a zero-weight particle).
    std::size_t j = i_;
    while (j > 0 && !(w_[j] > 0.0)) --j;
    return j;
  }

 private:
  const double* w_;
  std::size_t n_;
  std::size_t i_ = 0;
  double c_;
};

// Four partial sums: breaks the serial add chain (4 cycles per element) into four.
double sum(const double* w, std::size_t n) noexcept {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    s[0] += w[i];
    s[1] += w[i + 1];
    s[2] += w[i + 2];
    s[3] += w[i + 3];
  }
  for (; i < n; ++i) s[0] += w[i];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

// Systematic resampling without a data-dependent inner loop: particle i owns the points
// k with C_{i-1} <= (k + u0) step < C_i, i.e. k in [m(C_{i-1}), m(C_i)) with
// m(c) = clamp(ceil(c / step - u0), 0, n). Each particle with at least one point writes its
// index at its first point; a running maximum fills the rest (indices are non-decreasing in
// k). A zero-weight particle has m(C_i) = m(C_{i-1}) exactly and writes nothing; points left
// over by rounding at the end take the last particle that owns a point.
void systematic(const double* w, std::size_t n, double total, double u0,
                std::size_t* out) noexcept {
  const double inv_step = static_cast<double>(n) / total;
  for (std::size_t k = 0; k < n; ++k) out[k] = 0;
  double c = 0.0;
  std::size_t prev = 0;  // m(C_{-1}) = m(0) = 0 since u0 >= 0
  for (std::size_t i = 0; i < n; ++i) {
    c += w[i];
    const double t = c * inv_step - u0;
    const double tc = t > 0.0 ? t : 0.0;
    std::size_t m = static_cast<std::size_t>(tc);
    m += static_cast<double>(m) < tc ? 1 : 0;
    m = m < n ? m : n;
    const std::size_t slot = prev < n ? prev : n - 1;
    // Written as a mask so the compiler cannot turn it into a (badly predicted) branch.
    const std::size_t keep_new = static_cast<std::size_t>(0) - static_cast<std::size_t>(m > prev);
    out[slot] = (i & keep_new) | (out[slot] & ~keep_new);
    prev = m;
  }
  std::size_t run = out[0];
  for (std::size_t k = 1; k < n; ++k) {
    run = out[k] > run ? out[k] : run;
    out[k] = run;
  }
}

// m sorted uniforms on [0, total) from exponential spacings: u_(k) = (E_1 + ... + E_k) / S with
// S = E_1 + ... + E_{m+1} (Devroye 1986, ch. V.2). The total S is found on a copy of the
// generator, then the same draws are replayed, so no buffer is needed.
void multinomial_walk(const double* w, std::size_t n, std::size_t m, double total, core::Rng& rng,
                      std::size_t* out) noexcept {
  core::Rng probe = rng;
  double s = 0.0;
  for (std::size_t k = 0; k <= m; ++k) s -= std::log(probe.uniform_open());
  CumulativeWalk walk(w, n);
  double cum = 0.0;
  const double scale = total / s;
  for (std::size_t k = 0; k < m; ++k) {
    cum -= std::log(rng.uniform_open());
    out[k] = walk.select(cum * scale);
  }
  rng = probe;  // consume E_{m+1} as well, exactly as the probe did
}

}  // namespace

core::Status resample(ResamplingScheme scheme, const double* weights, std::size_t n,
                      core::Rng& rng, std::size_t* out, double* scratch) noexcept {
  if (n == 0 || weights == nullptr || out == nullptr) return core::Status::kInvalidArgument;
  const double total = sum(weights, n);
  if (!(total > 0.0) || !std::isfinite(total)) return core::Status::kInvalidArgument;
  const double step = total / static_cast<double>(n);
  switch (scheme) {
    case ResamplingScheme::kSystematic: {
      // u0 in [0, 1): the first point can be 0, so particle 0 is reachable.
      systematic(weights, n, total, rng.uniform(), out);
      return core::Status::kOk;
    }
    case ResamplingScheme::kStratified: {
      CumulativeWalk walk(weights, n);
      for (std::size_t k = 0; k < n; ++k)
        out[k] = walk.select((static_cast<double>(k) + rng.uniform()) * step);
      return core::Status::kOk;
    }
    case ResamplingScheme::kMultinomial:
      multinomial_walk(weights, n, n, total, rng, out);
      return core::Status::kOk;
    case ResamplingScheme::kResidual: {
      if (scratch == nullptr) return core::Status::kInvalidArgument;
      const double nd = static_cast<double>(n);
      std::size_t filled = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double expected = weights[i] / total * nd;
        double copies = std::floor(expected);
        // Rounding can only push the total of floors above n by accumulation: clamp.
        const double room = static_cast<double>(n - filled);
        if (copies > room) copies = room;
        const std::size_t c = static_cast<std::size_t>(copies);
        for (std::size_t j = 0; j < c; ++j) out[filled++] = i;
        scratch[i] = expected - copies;
        if (scratch[i] < 0.0) scratch[i] = 0.0;
      }
      const std::size_t rest = n - filled;
      if (rest == 0) return core::Status::kOk;
      const double residual_total = sum(scratch, n);
      if (!(residual_total > 0.0)) {
        // Only by rounding: fill with the walk over the original weights.
        multinomial_walk(weights, n, rest, total, rng, out + filled);
      } else {
        multinomial_walk(scratch, n, rest, residual_total, rng, out + filled);
      }
      return core::Status::kOk;
    }
  }
  return core::Status::kInvalidArgument;
}

double effective_sample_size(const double* weights, std::size_t n) noexcept {
  double s2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) s2 += weights[i] * weights[i];
  return s2 > 0.0 ? 1.0 / s2 : 0.0;
}

}  // namespace ehsa::prognosis
