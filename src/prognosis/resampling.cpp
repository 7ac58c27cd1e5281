#include "ehsa/prognosis/resampling.hpp"

#include "ehsa/prognosis/det_math.hpp"

#include <cmath>
#include <cstdint>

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

// Systematic resampling without a data-dependent inner loop: particle i owns the points
// k with C_{i-1} <= (k + u0) step < C_i, i.e. k in [m(C_{i-1}), m(C_i)) with
// m(c) = clamp(ceil(c / step - u0), 0, n). Each particle with at least one point writes its
// index at its first point; a running maximum fills the rest (indices are non-decreasing in
// k). A zero-weight particle has m(C_i) = m(C_{i-1}) exactly and writes nothing; points left
// over by rounding at the end take the last particle that owns a point.
//
// The cumulative sums C_i are formed in four contiguous blocks, each from its own offset,
// so four add chains run side by side instead of one: C_i = O_b + P_i with P_i the running
// sum inside block b, and O_{b+1} = O_b + P_(last of b) computed by the same operation, so the
// last C of a block equals the next block's offset exactly: C stays non-decreasing across
// the boundaries (rounding is monotone) and every point has exactly one owner.
class SystematicOwner {
 public:
  SystematicOwner(double inv_step, double u0, std::size_t n) noexcept
      : inv_step_(inv_step), u0_(u0), n_(n) {}
  // m(c): the number of points below c.
  std::size_t points_below(double c) const noexcept {
    const double t = c * inv_step_ - u0_;
    // Clamped below at 0 and above at n + 1 (NaN-free: c and the step are finite), so the
    // conversions can go through int64 (one instruction each way on x86-64; unsigned 64-bit
    // conversions take a compare and a branch).
    const double upper = static_cast<double>(n_) + 1.0;
    const double tc = t > 0.0 ? (t < upper ? t : upper) : 0.0;
    const std::int64_t f = static_cast<std::int64_t>(tc);
    const std::int64_t m = f + (static_cast<double>(f) < tc ? 1 : 0);  // ceil(tc)
    const std::size_t mu = static_cast<std::size_t>(m);
    return mu < n_ ? mu : n_;
  }
  // Particle i with cumulative weight c, the previous particle's m in prev (updated).
  void own(std::size_t i, double c, std::size_t& prev, std::size_t* out) const noexcept {
    const std::size_t m = points_below(c);
    const std::size_t slot = prev < n_ ? prev : n_ - 1;
    // Written as a mask so the compiler cannot turn it into a (badly predicted) branch.
    const std::size_t keep_new = static_cast<std::size_t>(0) - static_cast<std::size_t>(m > prev);
    out[slot] = (i & keep_new) | (out[slot] & ~keep_new);
    prev = m;
  }

 private:
  double inv_step_;
  double u0_;
  std::size_t n_;
};

void systematic(const double* w, std::size_t n, double total, double u0,
                std::size_t* out) noexcept {
  const SystematicOwner owner(static_cast<double>(n) / total, u0, n);
  for (std::size_t k = 0; k < n; ++k) out[k] = 0;
  constexpr std::size_t kBlocks = 4;
  const std::size_t len = n / kBlocks;  // blocks 0..2; block 3 also takes the n % 4 rest
  if (len == 0) {
    double c = 0.0;
    std::size_t prev = 0;  // m(C_{-1}) = m(0) = 0 since u0 >= 0
    for (std::size_t i = 0; i < n; ++i) {
      c += w[i];
      owner.own(i, c, prev, out);
    }
  } else {
    const std::size_t last_len = n - (kBlocks - 1) * len;
    // Block sums, in the order the main pass forms its running sums.
    double block_sum[kBlocks] = {0.0, 0.0, 0.0, 0.0};
    for (std::size_t j = 0; j < len; ++j)
      for (std::size_t b = 0; b < kBlocks; ++b) block_sum[b] += w[b * len + j];
    for (std::size_t j = len; j < last_len; ++j) block_sum[kBlocks - 1] += w[(kBlocks - 1) * len + j];
    double offset[kBlocks];
    std::size_t prev[kBlocks];
    offset[0] = 0.0;
    prev[0] = 0;
    for (std::size_t b = 1; b < kBlocks; ++b) {
      offset[b] = offset[b - 1] + block_sum[b - 1];
      prev[b] = owner.points_below(offset[b]);
    }
    double run[kBlocks] = {0.0, 0.0, 0.0, 0.0};
    for (std::size_t j = 0; j < len; ++j) {
      for (std::size_t b = 0; b < kBlocks; ++b) {
        const std::size_t i = b * len + j;
        run[b] += w[i];
        // The block's last C is O_b + block_sum[b] = O_{b+1}, the same rounding.
        owner.own(i, offset[b] + run[b], prev[b], out);
      }
    }
    for (std::size_t j = len; j < last_len; ++j) {
      const std::size_t i = (kBlocks - 1) * len + j;
      run[kBlocks - 1] += w[i];
      owner.own(i, offset[kBlocks - 1] + run[kBlocks - 1], prev[kBlocks - 1], out);
    }
  }
  std::size_t run_max = out[0];
  for (std::size_t k = 1; k < n; ++k) {
    run_max = out[k] > run_max ? out[k] : run_max;
    out[k] = run_max;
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
  const double total = sum_ordered(weights, n);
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
      const double residual_total = sum_ordered(scratch, n);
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
  const double s2 = sum_squares_ordered(weights, n);  // the order the filter's ESS uses
  return s2 > 0.0 ? 1.0 / s2 : 0.0;
}

}  // namespace ehsa::prognosis
