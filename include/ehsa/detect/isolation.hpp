#pragma once
// Fault isolation when several chains alarm (issue 13): which fault explains the features'
// deviations best, with a confidence. A bounded, allocation-free Bayes classifier over fault
// hypotheses with a generalised likelihood ratio for each fault's unknown size.
//
// Inputs: a vector z of M standardised feature deviations, z_m = (feature_m - baseline mean_m) /
// baseline sd_m, the chains' own detector statistics. Each hypothesis h has a signature s_h
// (M values: the deviation of each feature per unit of fault h, the isolation matrix's row;
// measured on the plant, with temperature as a nuisance row if wanted) and a prior pi_h. Under
// h the deviations are z = alpha s_h + n, n ~ N(0, sigma^2 I), with the fault size alpha >= 0
// unknown; its maximum-likelihood value is the projection clamped at zero,
//   alpha_h = max(0, z . s_h / |s_h|^2),
// and the generalised log-likelihood is l_h = -|z - alpha_h s_h|^2 / (2 sigma^2). A hypothesis
// with a zero signature is "no fault" (alpha 0, l = -|z|^2 / (2 sigma^2)). The posterior is
//   P(h | z) = pi_h exp(l_h) / sum_g pi_g exp(l_g)    (log-sum-exp, so it never underflows),
// the isolated fault the largest, its posterior the confidence. The residual of the best
// hypothesis, |z - alpha s|^2 / sigma^2, is chi-square with M - 1 degrees of freedom when the
// hypothesis is right; above `unexplained_chi2` the result is flagged: a fault, or a
// combination, that no row of the matrix describes.
//
// For two faults with orthogonal unit signatures and equal priors, a fault of size a is taken
// for the other with probability int_0^inf phi(t) Phi(t - a) dt, about Phi(-a / sqrt(2)) for
// a >= 2 (tests/detect/test_isolation.cpp checks it by Monte Carlo).
#include <cstddef>
#include <cstdint>

#include "ehsa/core/status.hpp"

namespace ehsa::detect {

inline constexpr std::size_t kMaxIsolationFeatures = 8;
inline constexpr std::size_t kMaxIsolationHypotheses = 8;

struct IsolationConfig {
  std::uint32_t feature_count = 0;     ///< M, 1 .. kMaxIsolationFeatures
  std::uint32_t hypothesis_count = 0;  ///< H, 1 .. kMaxIsolationHypotheses
  /// Row h: the standardised deviation of each feature per unit of fault h (finite, |.| <= 1e6).
  double signature[kMaxIsolationHypotheses][kMaxIsolationFeatures]{};
  double prior[kMaxIsolationHypotheses]{};  ///< > 0 (need not sum to 1)
  double noise_sd = 1.0;                    ///< sigma of the standardised deviations (> 0)
  double unexplained_chi2 = 0.0;            ///< residual above this flags the result (0: never)
};

struct IsolationResult {
  std::uint32_t best = 0;                          ///< index of the most likely hypothesis
  double confidence = 0.0;                         ///< its posterior
  bool unexplained = false;                        ///< its residual exceeds unexplained_chi2
  double residual_chi2 = 0.0;                      ///< |z - alpha s|^2 / sigma^2 of the best
  double posterior[kMaxIsolationHypotheses]{};     ///< P(h | z), sums to 1
  double size[kMaxIsolationHypotheses]{};          ///< alpha_h, the fitted fault sizes (>= 0)
};

// kInvalidArgument / kNotFinite / kCapacityExceeded for a configuration isolate() cannot use.
core::Status validate(const IsolationConfig& config) noexcept;

// z: config.feature_count deviations. kNotFinite (result unchanged) if any is not finite or
// beyond +/-1e150; kInvalidArgument for a configuration validate() refuses or a null z.
core::Status isolate(const IsolationConfig& config, const double* z, IsolationResult& out) noexcept;

}  // namespace ehsa::detect
