#pragma once
// Exponentials for the particle loops, built from + and * only (with -ffp-contract=off the
// results are bit-identical on every IEEE-754 platform, independent of the libm version) and
// cheaper than a libm call. Both are within a few ulp of the exact value (tested against
// glibc's correctly rounded exp in tests/prognosis/test_det_math.cpp).
#include <cmath>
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

// exp(t) on the whole double range. |t| <= 708: Cody-Waite reduction t = k ln2 + r with the
// fdlibm split of ln2 (k ln2_hi is exact for |k| < 2^20), polynomial, then scaling by 2^k
// through the exponent bits. Outside (overflow, subnormal results, NaN) it defers to
// std::exp, which is exact enough there and rare in a filter (weights that small are 0 in
// effect).
inline double exp_det(double t) noexcept {
  if (!(std::fabs(t) <= 708.0)) return std::exp(t);
  constexpr double kInvLn2 = 1.44269504088896338700e+00;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kRoundMagic = 0x1.8p52;  // adding it rounds to an integer (|x| < 2^51)
  const double kf = (t * kInvLn2 + kRoundMagic) - kRoundMagic;
  const double r = (t - kf * kLn2Hi) - kf * kLn2Lo;
  const std::int64_t k = static_cast<std::int64_t>(kf);  // |k| <= 1022
  const std::uint64_t bits = static_cast<std::uint64_t>(k + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return exp_reduced(r) * scale;
}

// exp(z) for the per-step growth factor exp(a dt), where |z| is usually small: |z| <= 1/8 by
// the polynomial directly (no reduction), otherwise exp_det.
inline double exp_small(double z) noexcept {
  if (!(std::fabs(z) <= 0.125)) return exp_det(z);
  return exp_reduced(z);
}

}  // namespace ehsa::prognosis
