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
  kResidual,     // floor(n w_i) copies, the rest multinomial on the residuals
  kMultinomial,  // n independent draws (sorted by exponential spacings, O(n))
};

// weights: n >= 1 values >= 0 with a positive sum (normalisation is not required: the walk is
// scaled by the sum). out_indices: n entries. scratch: n doubles (used by kResidual only; may
// be null for the others). Returns kInvalidArgument for n == 0 or a non-positive sum.
core::Status resample(ResamplingScheme scheme, const double* weights, std::size_t n,
                      core::Rng& rng, std::size_t* out_indices, double* scratch) noexcept;

// Effective sample size 1 / sum w_i^2 of normalised weights.
double effective_sample_size(const double* weights, std::size_t n) noexcept;

}  // namespace ehsa::prognosis
