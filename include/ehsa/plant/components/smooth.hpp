#pragma once
// Smooth replacements for |x|, sgn(x) and sqrt(|x|) sgn(x): CVODE's Newton iteration and error
// control need continuous derivatives, and an infinite slope at dp = 0 forces tiny steps.
#include <cmath>

namespace ehsa::plant {

// Value of a scalar (double here; dual.hpp adds the Dual overload) for branch decisions.
inline double value_of(double x) { return x; }

// max(x, 0) blended over a width e: 0.5 (x + sqrt(x^2 + e^2)). Equals e / 2 at x = 0, tends
// to x for x >> e and to e^2 / (4 |x|) for x << -e.
template <class T>
T soft_pos(const T& x, double e) {
  using std::sqrt;
  return 0.5 * (x + sqrt(x * x + e * e));
}

// sgn(v) blended over a width e: v / sqrt(v^2 + e^2) (cheaper than tanh, same role).
template <class T>
T soft_sign(const T& v, double e) {
  using std::sqrt;
  return v / sqrt(v * v + e * e);
}

// sqrt(|dp|) sgn(dp) made smooth: dp / (dp^2 + p_t^2)^(1/4). Exact as |dp| / p_t -> inf with
// relative error (1 + p_t^2 / dp^2)^(-1/4) - 1, about -p_t^2 / (4 dp^2) (-0.25 % at 10 p_t);
// linear (laminar-like) with slope 1 / sqrt(p_t) for |dp| << p_t.
template <class T>
T signed_root(const T& dp, double p_t) {
  using std::sqrt;
  return dp / sqrt(sqrt(dp * dp + p_t * p_t));
}

}  // namespace ehsa::plant
