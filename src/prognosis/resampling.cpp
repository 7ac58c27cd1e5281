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

double sum(const double* w, std::size_t n) noexcept {
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += w[i];
  return s;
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
      const double u0 = rng.uniform();  // [0, 1): u can be 0, so particle 0 is reachable
      CumulativeWalk walk(weights, n);
      for (std::size_t k = 0; k < n; ++k)
        out[k] = walk.select((static_cast<double>(k) + u0) * step);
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
