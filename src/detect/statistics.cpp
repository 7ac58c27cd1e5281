#include "ehsa/detect/statistics.hpp"

#include <cmath>
#include <limits>

namespace ehsa::detect {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kSqrt2Pi = 2.50662827463100050242;

// Online log-sum-exp: acc * exp(m) is the running sum of exp(term).
struct LogSum {
  double m = -std::numeric_limits<double>::infinity();
  double acc = 0.0;
  void add(double term) noexcept {
    if (term <= m) {
      acc += std::exp(term - m);
    } else {
      acc = acc * std::exp(m - term) + 1.0;
      m = term;
    }
  }
  double value() const noexcept { return acc == 0.0 ? 0.0 : acc * std::exp(m); }
};
}  // namespace

double binomial_cdf(long k, long n, double p) noexcept {
  if (!(p >= 0.0 && p <= 1.0) || n < 0) return kNaN;
  if (k < 0) return 0.0;
  if (k >= n) return 1.0;
  if (p == 0.0) return 1.0;  // K = 0 surely, and k >= 0
  if (p == 1.0) return 0.0;  // K = n surely, and k < n
  const double log_p = std::log(p);
  const double log_q = std::log1p(-p);
  const double log_odds = log_p - log_q;
  // Mode of the pmf: terms rise up to it and fall after it. If k is below the mode the lower
  // tail (i <= k) is the small one; otherwise the upper tail (i > k) is, and P = 1 - upper.
  const double mode = std::floor(static_cast<double>(n + 1) * p);
  const bool sum_lower = static_cast<double>(k) < mode;
  // log pmf(0) = n log(1 - p); log pmf(i + 1) = log pmf(i) + log((n - i) / (i + 1)) + log_odds.
  double log_pmf = static_cast<double>(n) * log_q;
  LogSum tail;
  for (long i = 0; i <= n; ++i) {
    if (sum_lower ? (i <= k) : (i > k)) tail.add(log_pmf);
    if (sum_lower && i >= k) break;
    if (i < n) {
      log_pmf += std::log(static_cast<double>(n - i) / static_cast<double>(i + 1)) + log_odds;
    }
  }
  const double t = tail.value();
  if (sum_lower) return t < 1.0 ? t : 1.0;
  const double c = 1.0 - t;
  return c > 0.0 ? c : 0.0;
}

double normal_cdf(double x) noexcept { return 0.5 * std::erfc(-x / kSqrt2); }

double normal_quantile(double p) noexcept {
  if (!(p > 0.0 && p < 1.0)) return kNaN;
  // Acklam (2003) coefficients, relative error 1.15e-9 before refinement.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double p_low = 0.02425;
  double x = 0.0;
  if (p < p_low) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= 1.0 - p_low) {
    const double q = p - 0.5;
    const double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  // One Halley step on f(x) = Phi(x) - p (third-order: 1e-9 -> below 1e-16 relative).
  const double e = normal_cdf(x) - p;
  const double u = e * kSqrt2Pi * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double empirical_quantile_sorted(const double* x, std::size_t n, double q) noexcept {
  if (n == 0 || !(q >= 0.0 && q <= 1.0)) return kNaN;
  const double h = static_cast<double>(n + 1) * q;  // 1-based fractional rank
  if (h <= 1.0) return x[0];
  if (h >= static_cast<double>(n)) return x[n - 1];
  const double j = std::floor(h);
  const std::size_t lo = static_cast<std::size_t>(j) - 1;  // 0-based index of x_(j)
  return x[lo] + (h - j) * (x[lo + 1] - x[lo]);
}

}  // namespace ehsa::detect
