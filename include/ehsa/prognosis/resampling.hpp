#pragma once
// Resampling schemes of the SIR particle filter (seed 001 sec. 6.2; Douc, Cappe & Moulines
// 2005 for the four schemes). Each draws n indices from normalised weights by walking the
// cumulative sum with a non-decreasing sequence of points u_k in [0, total): particle i is
// chosen when C_{i-1} <= u_k < C_i (0-based, C_{-1} = 0), so particle 0 is chosen whenever a
// point falls in [0, w_0) and a zero-weight particle is never chosen. Allocation-free: the
// caller owns the output and scratch arrays.
#include <cstddef>
#include <cstdint>

#include "ehsa/core/rng.hpp"
#include "ehsa/core/status.hpp"

namespace ehsa::prognosis {

enum class ResamplingScheme : std::uint8_t {
  kSystematic,   // one uniform: u_k = (k + U) / n                        (default)
  kStratified,   // one uniform per stratum: u_k = (k + U_k) / n
  kResidual,     // floor(n w_i) copies, the rest systematic on the residuals
  kMultinomial,  // n independent draws (sorted by exponential spacings, O(n))
};

// Copy counts: particle i is kept counts[i] times (sum n). 16-bit up to n = 65535, so a
// filter's copy counts cost 2 bytes a particle (issue 15's memory budget), not an 8-byte
// index; 32-bit for larger sets (reference runs with 10^6 particles).
using ParticleCount = std::uint16_t;
using WideParticleCount = std::uint32_t;
constexpr std::size_t kMaxResampleParticles = 65535;       // with ParticleCount
constexpr std::size_t kMaxWideResampleParticles = 1u << 30;  // with WideParticleCount

// weights: n >= 1 values >= 0 with a positive sum (normalisation is not required: the walk is
// scaled by the sum). counts: n entries, written. scratch: n doubles (used by kResidual only;
// may be null for the others; may be the weights array itself, which it then overwrites).
// Returns kInvalidArgument for n == 0, n above the count type's limit or a non-positive sum.
core::Status resample_counts(ResamplingScheme scheme, const double* weights, std::size_t n,
                             core::Rng& rng, ParticleCount* counts, double* scratch) noexcept;
core::Status resample_counts(ResamplingScheme scheme, const double* weights, std::size_t n,
                             core::Rng& rng, WideParticleCount* counts,
                             double* scratch) noexcept;

// Lays a resampled state component out: dst[k] = src[i] for the counts[i] slots of particle
// i, in index order (the gather through the non-decreasing index list). Nearly branch-free:
// every particle stores two copies at its first slot, whether it has 0, 1 or 2 (the extra
// stores land on slots that a later particle, their owner, overwrites, or on the two slack
// entries); only counts above 2 take a loop. dst: n + 2 entries (kResampleSlack), not
// overlapping src.
constexpr std::size_t kResampleSlack = 2;
void apply_counts(const ParticleCount* counts, std::size_t n, const double* src,
                  double* dst) noexcept;
void apply_counts(const WideParticleCount* counts, std::size_t n, const double* src,
                  double* dst) noexcept;

// Effective sample size 1 / sum w_i^2 of normalised weights.
double effective_sample_size(const double* weights, std::size_t n) noexcept;

}  // namespace ehsa::prognosis
