#pragma once
// Exponentials for the particle loops, built from + and * only (with -ffp-contract=off the
// results are bit-identical on every IEEE-754 platform, independent of the libm version) and
// cheaper than a libm call. Both are within a few ulp of the exact value (tested against
// glibc's correctly rounded exp in tests/prognosis/test_det_math.cpp).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace ehsa::prognosis {

namespace detail {
// Taylor coefficients 1/k! as double constants.
constexpr double kInvFact[] = {1.0,
                               1.0,
                               1.0 / 2.0,
                               1.0 / 6.0,
                               1.0 / 24.0,
                               1.0 / 120.0,
                               1.0 / 720.0,
                               1.0 / 5040.0,
                               1.0 / 40320.0,
                               1.0 / 362880.0,
                               1.0 / 3628800.0,
                               1.0 / 39916800.0,
                               1.0 / 479001600.0,
                               1.0 / 6227020800.0};
}  // namespace detail

// exp(r) for |r| <= ln(2) / 2 by the degree-13 Taylor polynomial (truncation
// 0.347^14 / 14! < 5e-18 relative), in Estrin's scheme for a short dependency chain.
inline double exp_reduced(double r) noexcept {
  using detail::kInvFact;
  const double r2 = r * r;
  const double r4 = r2 * r2;
  const double r8 = r4 * r4;
  const double p01 = kInvFact[0] + r * kInvFact[1];
  const double p23 = kInvFact[2] + r * kInvFact[3];
  const double p45 = kInvFact[4] + r * kInvFact[5];
  const double p67 = kInvFact[6] + r * kInvFact[7];
  const double p89 = kInvFact[8] + r * kInvFact[9];
  const double p1011 = kInvFact[10] + r * kInvFact[11];
  const double p1213 = kInvFact[12] + r * kInvFact[13];
  const double q0 = p01 + r2 * p23;
  const double q1 = p45 + r2 * p67;
  const double q2 = p89 + r2 * p1011;
  const double lo = q0 + r4 * q1;
  const double hi = q2 + r4 * p1213;
  return lo + r8 * hi;
}

// exp(t) for |t| <= 708 (the caller guarantees the range; exp_det checks it). Cody-Waite
// reduction t = k ln2 + r with the fdlibm split of ln2 (k ln2_hi is exact for |k| < 2^20),
// polynomial, then scaling by 2^k through the exponent bits. The integer k is read from the
// bits of the rounded sum t / ln2 + 1.5 * 2^52 (its low bits hold k + 0x4338000000000000), and
// 2^k is built with 64-bit integer adds and shifts only, so a loop over this function
// vectorises (no double -> int64 conversion, which SSE2 lacks).
inline double exp_in_range(double t) noexcept {
  constexpr double kInvLn2 = 1.44269504088896338700e+00;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kRoundMagic = 0x1.8p52;  // adding it rounds to an integer (|x| < 2^51)
  constexpr std::uint64_t kMagicBits = 0x4338000000000000ULL;  // bits of kRoundMagic
  const double shifted = t * kInvLn2 + kRoundMagic;
  const double kf = shifted - kRoundMagic;
  const double r = (t - kf * kLn2Hi) - kf * kLn2Lo;
  std::uint64_t shifted_bits;
  std::memcpy(&shifted_bits, &shifted, sizeof shifted_bits);
  // (k + 1023) << 52 with k = shifted_bits - kMagicBits, |k| <= 1022 (wraps harmlessly: only
  // the low 12 bits survive the shift).
  const std::uint64_t bits = (shifted_bits - kMagicBits + 1023u) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return exp_reduced(r) * scale;
}

// exp(t) on the whole double range: exp_in_range for |t| <= 708; outside (overflow, subnormal
// results, NaN) it defers to std::exp, which is exact enough there and rare in a filter
// (weights that small are 0 in effect).
inline double exp_det(double t) noexcept {
  if (!(std::fabs(t) <= 708.0)) return std::exp(t);
  return exp_in_range(t);
}

// exp(z) for the per-step growth factor exp(a dt), where |z| is usually small: |z| <= 1/8 by
// the polynomial directly (no reduction), otherwise exp_det.
constexpr double kExpSmallLimit = 0.125;
inline double exp_small(double z) noexcept {
  if (!(std::fabs(z) <= kExpSmallLimit)) return exp_det(z);
  return exp_reduced(z);
}

// Sums in a fixed order that does not depend on the compiler or the platform: element i
// goes to partial sum i mod 4, in index order; then (s0 + s1) + (s2 + s3). Four independent
// add chains instead of one: about four times the throughput of a serial sum, and the
// compiler may put the four lanes into vector registers without changing a bit.
namespace detail {
template <typename Term>
inline double sum4(const double* v, std::size_t n, Term term) noexcept {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  const std::size_t rest = n % 4;
  const std::size_t full = n - rest;
  for (std::size_t i = 0; i < full; i += 4) {
    s[0] += term(v[i]);
    s[1] += term(v[i + 1]);
    s[2] += term(v[i + 2]);
    s[3] += term(v[i + 3]);
  }
  if (rest > 0) s[0] += term(v[full]);
  if (rest > 1) s[1] += term(v[full + 1]);
  if (rest > 2) s[2] += term(v[full + 2]);
  return (s[0] + s[1]) + (s[2] + s[3]);
}
}  // namespace detail

inline double sum_ordered(const double* v, std::size_t n) noexcept {
  return detail::sum4(v, n, [](double x) noexcept { return x; });
}

// sum v_i^2 in the order of sum_ordered.
inline double sum_squares_ordered(const double* v, std::size_t n) noexcept {
  return detail::sum4(v, n, [](double x) noexcept { return x * x; });
}

}  // namespace ehsa::prognosis
