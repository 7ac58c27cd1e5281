#include "ehsa/prognosis/resampling.hpp"

#include "ehsa/prognosis/det_math.hpp"
#include "ehsa/prognosis/lanes.hpp"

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
// m(c) = clamp(ceil(c / step - u0), 0, n), so its copy count is m(C_i) - m(C_{i-1}): one
// subtraction a particle, no branch. A zero-weight particle has m(C_i) = m(C_{i-1}) exactly
// and gets none; points left over by rounding at the end go to the last particle that owns a
// point.
//
// The cumulative sums C_i are formed in four contiguous blocks, each from its own offset,
// so four add chains run side by side instead of one: C_i = O_b + P_i with P_i the running
// sum inside block b, and O_{b+1} = O_b + P_(last of b) computed by the same operation, so the
// last C of a block equals the next block's offset exactly: C stays non-decreasing across
// the boundaries (rounding is monotone) and every point has exactly one owner.
class SystematicOwner {
 public:
  // m points with spacing 1 / inv_step from u0 / inv_step (m = n_ below).
  SystematicOwner(double inv_step, double u0, std::size_t m) noexcept
      : inv_step_(inv_step), u0_(u0), n_(m) {}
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
  // Particle i with cumulative weight c owns the points [prev, m(c)): its count (added to the
  // count already there when kAdd), prev updated.
  template <bool kAdd, typename Count>
  void own(std::size_t i, double c, std::size_t& prev, Count* counts) const noexcept {
    const std::size_t m = points_below(c);
    const std::size_t base = kAdd ? counts[i] : 0;
    counts[i] = static_cast<Count>(base + (m - prev));  // m >= prev: C is non-decreasing
    prev = m;
  }

 private:
  double inv_step_;
  double u0_;
  std::size_t n_;
};

// m points over the n weights (m = n for the systematic scheme; the rest after the floors for
// the residual one, which adds them to the counts there: kAdd).
template <bool kAdd, typename Count>
void systematic(const double* w, std::size_t n, double total, double u0, std::size_t m,
                Count* out) noexcept {
  const SystematicOwner owner(static_cast<double>(m) / total, u0, m);
  std::size_t owned = 0;  // m(C_{n-1}): the counts telescope
  constexpr std::size_t kBlocks = 4;
  const std::size_t len = n / kBlocks;  // blocks 0..2; block 3 also takes the n % 4 rest
  if (len == 0) {
    double c = 0.0;
    std::size_t prev = 0;  // m(C_{-1}) = m(0) = 0 since u0 >= 0
    for (std::size_t i = 0; i < n; ++i) {
      c += w[i];
      owner.own<kAdd>(i, c, prev, out);
    }
    owned = prev;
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
        owner.own<kAdd>(i, offset[b] + run[b], prev[b], out);
      }
    }
    for (std::size_t j = len; j < last_len; ++j) {
      const std::size_t i = (kBlocks - 1) * len + j;
      run[kBlocks - 1] += w[i];
      owner.own<kAdd>(i, offset[kBlocks - 1] + run[kBlocks - 1], prev[kBlocks - 1], out);
    }
    owned = prev[kBlocks - 1];
  }
  // Rounding can leave the last points (u_k at the very end of the sum) unowned: they go to
  // the last particle with weight, whose interval ends the sum.
  if (owned < m) {
    std::size_t last = n - 1;
    while (last > 0 && !(w[last] > 0.0)) --last;
    out[last] = static_cast<Count>(out[last] + (m - owned));
  }
}

// The next len (<= kSpacingBlock) exponential spacings -ln U into e: the uniforms drawn in
// order (the generator is serial), their logarithms two lanes at a time (log_positive_t: each
// lane the scalar function's bits).
constexpr std::size_t kSpacingBlock = 64;
void exponential_spacings(core::Rng& rng, std::size_t len, double* e) noexcept {
  for (std::size_t j = 0; j < len; ++j) e[j] = rng.uniform_open();
  std::size_t j = 0;
  for (; j + 2 <= len; j += 2)
    lanes::store(e + j, -log_positive_t<lanes::V2d, lanes::V2u>(lanes::load(e + j)));
  if (j < len) e[j] = -log_positive(e[j]);
}

// m sorted uniforms on [0, total) from exponential spacings: u_(k) = (E_1 + ... + E_k) / S with
// S = E_1 + ... + E_{m+1} (Devroye 1986, ch. V.2). The total S is found on a copy of the
// generator, then the same draws are replayed, so no buffer of m is needed (a block of 64 on
// the stack). Both passes add the spacings one by one in draw order, so S is the replay's
// last partial sum plus E_{m+1}, bit for bit.
template <typename Count>
void multinomial_walk(const double* w, std::size_t n, std::size_t m, double total, core::Rng& rng,
                      Count* counts) noexcept {
  double e[kSpacingBlock];
  core::Rng probe = rng;
  double s = 0.0;
  for (std::size_t k = 0; k <= m; k += kSpacingBlock) {
    const std::size_t len = m + 1 - k < kSpacingBlock ? m + 1 - k : kSpacingBlock;
    exponential_spacings(probe, len, e);
    for (std::size_t j = 0; j < len; ++j) s += e[j];
  }
  CumulativeWalk walk(w, n);
  double cum = 0.0;
  const double scale = total / s;
  for (std::size_t k = 0; k < m; k += kSpacingBlock) {
    const std::size_t len = m - k < kSpacingBlock ? m - k : kSpacingBlock;
    exponential_spacings(rng, len, e);
    for (std::size_t j = 0; j < len; ++j) {
      cum += e[j];
      ++counts[walk.select(cum * scale)];
    }
  }
  rng = probe;  // consume E_{m+1} as well, exactly as the probe did
}

template <typename Count>
core::Status resample_counts_t(ResamplingScheme scheme, const double* weights, std::size_t n,
                               std::size_t max_n, core::Rng& rng, Count* counts,
                               double* scratch) noexcept {
  if (n == 0 || n > max_n || weights == nullptr || counts == nullptr)
    return core::Status::kInvalidArgument;
  if (scheme == ResamplingScheme::kResidual && scratch == nullptr)
    return core::Status::kInvalidArgument;
  const double total = sum_ordered(weights, n);
  if (!(total > 0.0) || !std::isfinite(total)) return core::Status::kInvalidArgument;
  const double step = total / static_cast<double>(n);
  switch (scheme) {
    case ResamplingScheme::kSystematic:
      // u0 in [0, 1): the first point can be 0, so particle 0 is reachable.
      systematic<false>(weights, n, total, rng.uniform(), n, counts);
      return core::Status::kOk;
    case ResamplingScheme::kStratified: {
      for (std::size_t i = 0; i < n; ++i) counts[i] = 0;
      CumulativeWalk walk(weights, n);
      for (std::size_t k = 0; k < n; ++k)
        ++counts[walk.select((static_cast<double>(k) + rng.uniform()) * step)];
      return core::Status::kOk;
    }
    case ResamplingScheme::kMultinomial:
      for (std::size_t i = 0; i < n; ++i) counts[i] = 0;
      multinomial_walk(weights, n, n, total, rng, counts);
      return core::Status::kOk;
    case ResamplingScheme::kResidual: {
      // floor(n w_i) copies, then the rest by systematic sampling on the residuals
      // r_i = n w_i - floor(n w_i) (sum: the rest), so E[copies_i] = n w_i exactly
      // (filterpy#290 draws the rest on w_i - floor(n w_i), which over-draws the heavy
      // particles; test_resampling.cpp checks the expectation). Systematic, not multinomial,
      // for the rest: one uniform and no logarithm or data-dependent walk (issue 15: 28 ns a
      // particle with the multinomial rest), and no more variance than multinomial.
      const double per_weight = static_cast<double>(n) / total;  // n w_i = weights[i] * this
      std::size_t filled = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double expected = weights[i] * per_weight;  // read before scratch[i] is written
        // floor by truncation (expected >= 0 and <= n about): SSE2 has no rounding instruction,
        // std::floor would be a call a particle.
        std::size_t c = static_cast<std::size_t>(static_cast<std::int64_t>(expected));
        // Rounding can only push the total of floors above n by accumulation: clamp.
        const std::size_t room = n - filled;
        c = c < room ? c : room;
        counts[i] = static_cast<Count>(c);
        filled += c;
        const double r = expected - static_cast<double>(static_cast<std::int64_t>(c));
        scratch[i] = r > 0.0 ? r : 0.0;
      }
      const std::size_t rest = n - filled;
      if (rest == 0) return core::Status::kOk;
      const double residual_total = sum_ordered(scratch, n);
      if (residual_total > 0.0) {
        systematic<true>(scratch, n, residual_total, rng.uniform(), rest, counts);
      } else {
        // Only by rounding (the residuals sum to rest > 0 in exact arithmetic): the particle
        // with the most copies takes the rest.
        std::size_t top = 0;
        for (std::size_t i = 1; i < n; ++i) top = counts[i] > counts[top] ? i : top;
        counts[top] = static_cast<Count>(counts[top] + rest);
      }
      return core::Status::kOk;
    }
  }
  return core::Status::kInvalidArgument;
}

template <typename Count>
void apply_counts_t(const Count* counts, std::size_t n, const double* src, double* dst) noexcept {
  // The last store to slot p is its owner's: a later particle's stores start at or after
  // its own first slot, which is past p.
  std::size_t pos = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = counts[i];
    const double x = src[i];
    dst[pos] = x;
    dst[pos + 1] = x;
    for (std::size_t k = 2; k < c; ++k) dst[pos + k] = x;
    pos += c;
  }
}

}  // namespace

core::Status resample_counts(ResamplingScheme scheme, const double* weights, std::size_t n,
                             core::Rng& rng, ParticleCount* counts, double* scratch) noexcept {
  return resample_counts_t(scheme, weights, n, kMaxResampleParticles, rng, counts, scratch);
}
core::Status resample_counts(ResamplingScheme scheme, const double* weights, std::size_t n,
                             core::Rng& rng, WideParticleCount* counts,
                             double* scratch) noexcept {
  return resample_counts_t(scheme, weights, n, kMaxWideResampleParticles, rng, counts, scratch);
}
void apply_counts(const ParticleCount* counts, std::size_t n, const double* src,
                  double* dst) noexcept {
  apply_counts_t(counts, n, src, dst);
}
void apply_counts(const WideParticleCount* counts, std::size_t n, const double* src,
                  double* dst) noexcept {
  apply_counts_t(counts, n, src, dst);
}

double effective_sample_size(const double* weights, std::size_t n) noexcept {
  const double s2 = sum_squares_ordered(weights, n);  // the order the filter's ESS uses
  return s2 > 0.0 ? 1.0 / s2 : 0.0;
}

}  // namespace ehsa::prognosis
