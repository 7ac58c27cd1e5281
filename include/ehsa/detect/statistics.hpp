#pragma once
// Distribution functions the detector needs, in plain double arithmetic with no allocation.
#include <cstddef>

namespace ehsa::detect {

// P(K <= k) for K ~ Binomial(n, p). Log-domain pmf recurrence (no factorials, no lgamma, which
// is not thread-safe in glibc) with the smaller tail summed and complemented, so the result
// keeps its relative accuracy in the tail that matters and nothing overflows for any n.
// k < 0 -> 0; k >= n -> 1; p outside [0, 1] or NaN -> NaN.
double binomial_cdf(long k, long n, double p) noexcept;

// Standard normal cdf Phi(x) = erfc(-x / sqrt 2) / 2.
double normal_cdf(double x) noexcept;
// Phi^-1(p) for 0 < p < 1 (Acklam's rational approximation, refined by one Halley step on
// erfc, giving ~1 ulp); p outside (0, 1) or NaN -> NaN.
double normal_quantile(double p) noexcept;

// Empirical quantile of sorted values x[0] <= ... <= x[n-1], Hyndman & Fan (1996) type 6:
// h = (n + 1) q, linear between order statistics x_(floor h) and x_(floor h + 1) (1-based),
// clamped to [x_(1), x_(n)]. Type 6 because E[F(x_(j))] = j / (n + 1) for i.i.d. continuous
// data: a new healthy value exceeds the type-6 q-quantile with probability close to 1 - q, the
// p0 the binomial test assumes. n == 0 -> NaN.
double empirical_quantile_sorted(const double* x, std::size_t n, double q) noexcept;

}  // namespace ehsa::detect
