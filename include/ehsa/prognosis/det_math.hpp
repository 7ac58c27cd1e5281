#pragma once
// Exponentials (and a logarithm) for the particle loops, built from +, * and / only (with -ffp-contract=off the
// results are bit-identical on every IEEE-754 platform, independent of the libm version) and
// cheaper than a libm call. Both are within a few ulp of the exact value (tested against
// glibc's correctly rounded exp in tests/prognosis/test_det_math.cpp).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "ehsa/prognosis/lanes.hpp"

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
// D = double or lanes::V2d (each lane computes what the double version computes).
template <typename D>
inline D exp_reduced_t(D r) noexcept {
  using detail::kInvFact;
  const D r2 = r * r;
  const D r4 = r2 * r2;
  const D r8 = r4 * r4;
  const D p01 = kInvFact[0] + r * kInvFact[1];
  const D p23 = kInvFact[2] + r * kInvFact[3];
  const D p45 = kInvFact[4] + r * kInvFact[5];
  const D p67 = kInvFact[6] + r * kInvFact[7];
  const D p89 = kInvFact[8] + r * kInvFact[9];
  const D p1011 = kInvFact[10] + r * kInvFact[11];
  const D p1213 = kInvFact[12] + r * kInvFact[13];
  const D q0 = p01 + r2 * p23;
  const D q1 = p45 + r2 * p67;
  const D q2 = p89 + r2 * p1011;
  const D lo = q0 + r4 * q1;
  const D hi = q2 + r4 * p1213;
  return lo + r8 * hi;
}
inline double exp_reduced(double r) noexcept { return exp_reduced_t(r); }

// exp(t) for |t| <= 708 (the caller guarantees the range; exp_det checks it). Cody-Waite
// reduction t = k ln2 + r with the fdlibm split of ln2 (k ln2_hi is exact for |k| < 2^20),
// polynomial, then scaling by 2^k through the exponent bits. The integer k is read from the
// bits of the rounded sum t / ln2 + 1.5 * 2^52 (its low bits hold k + 0x4338000000000000), and
// 2^k is built with 64-bit integer adds and shifts only, so a loop over this function
// vectorises (no double -> int64 conversion, which SSE2 lacks).
template <typename D>
inline D exp_in_range_t(D t) noexcept {
  constexpr double kInvLn2 = 1.44269504088896338700e+00;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kRoundMagic = 0x1.8p52;  // adding it rounds to an integer (|x| < 2^51)
  constexpr std::uint64_t kMagicBits = 0x4338000000000000ULL;  // bits of kRoundMagic
  const D shifted = t * kInvLn2 + kRoundMagic;
  const D kf = shifted - kRoundMagic;
  const D r = (t - kf * kLn2Hi) - kf * kLn2Lo;
  // (k + 1023) << 52 with k = shifted_bits - kMagicBits, |k| <= 1022 (wraps harmlessly: only
  // the low 12 bits survive the shift).
  const auto bits = (lanes::bits_of(shifted) - kMagicBits + 1023u) << 52;
  return exp_reduced_t(r) * lanes::from_bits(bits);
}
inline double exp_in_range(double t) noexcept { return exp_in_range_t(t); }

namespace detail {
constexpr double kLn2HiLog = 6.93147180369123816490e-01;  // fdlibm's split of ln 2
constexpr double kLn2LoLog = 1.90821492927058770002e-10;
}  // namespace detail

// ln(v) for positive, finite, normal v (the caller guarantees it). v = 2^e m with
// m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(s), s = (m - 1) / (m + 1), |s| <= 0.1716, by the
// series to s^23 (truncation s^25 / 25 * 2 < 1e-20 relative), e ln 2 in fdlibm's two parts.
// At most 4 ulp from glibc's log over [2^-60, 2^40] (tests/prognosis/test_det_math.cpp).
// D, U = double, std::uint64_t or lanes::V2d, lanes::V2u.
template <typename D, typename U>
inline D log_positive_t(D v) noexcept {
  const U bits = lanes::bits_of(v);
  const U biased = bits >> 52;  // exponent + 1023 (v > 0: no sign bit)
  D m = lanes::from_bits((bits & 0x000FFFFFFFFFFFFFULL) | 0x3FF0000000000000ULL);  // [1, 2)
  D e = lanes::small_uint_to_double(biased) - 1023.0;
  const auto big = m > 1.41421356237309504880;
  m = lanes::select(big, m * 0.5, m);
  e = lanes::select(big, e + 1.0, e);
  const D s = (m - 1.0) / (m + 1.0);
  const D s2 = s * s;
  const D s4 = s2 * s2;
  // 2 (1 + s2/3 + s2^2/5 + ... + s2^11/23), in pairs (Estrin) for a shorter chain.
  const D p0 = 2.0 + s2 * (2.0 / 3.0);
  const D p1 = (2.0 / 5.0) + s2 * (2.0 / 7.0);
  const D p2 = (2.0 / 9.0) + s2 * (2.0 / 11.0);
  const D p3 = (2.0 / 13.0) + s2 * (2.0 / 15.0);
  const D p4 = (2.0 / 17.0) + s2 * (2.0 / 19.0);
  const D p5 = (2.0 / 21.0) + s2 * (2.0 / 23.0);
  const D s8 = s4 * s4;
  const D q0 = p0 + s4 * p1;
  const D q1 = p2 + s4 * p3;
  const D q2 = p4 + s4 * p5;
  const D poly = q0 + s8 * (q1 + s8 * q2);
  return e * detail::kLn2HiLog + (e * detail::kLn2LoLog + s * poly);
}

inline double log_positive(double v) noexcept { return log_positive_t<double, std::uint64_t>(v); }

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
