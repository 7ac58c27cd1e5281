#pragma once
// Forward-mode dual numbers with N fixed derivative slots. The plant's right-hand side is
// written once as a template on its scalar; instantiated on Dual<N> it yields the exact
// Jacobian (derivatives of the very expressions CVODE integrates, no truncation error), which
// CVODE receives as its analytic Jacobian. Only the operations the model uses are defined.
#include <cmath>

#include "ehsa/plant/components/smooth.hpp"

namespace ehsa::plant {

template <int N>
struct Dual {
  double v = 0.0;     ///< value
  double d[N] = {};   ///< partial derivatives

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: constants promote implicitly, as in arithmetic
  static Dual variable(double value, int slot) {
    Dual r(value);
    r.d[slot] = 1.0;
    return r;
  }
};

template <int N>
double value_of(const Dual<N>& x) { return x.v; }

// r = a x + b y (value and derivatives given separately): the building block of every op.
template <int N>
Dual<N> chain(double v, double a, const Dual<N>& x) {
  Dual<N> r(v);
  for (int i = 0; i < N; ++i) r.d[i] = a * x.d[i];
  return r;
}
template <int N>
Dual<N> chain(double v, double a, const Dual<N>& x, double b, const Dual<N>& y) {
  Dual<N> r(v);
  for (int i = 0; i < N; ++i) r.d[i] = a * x.d[i] + b * y.d[i];
  return r;
}

template <int N> Dual<N> operator+(const Dual<N>& x, const Dual<N>& y) { return chain(x.v + y.v, 1.0, x, 1.0, y); }
template <int N> Dual<N> operator-(const Dual<N>& x, const Dual<N>& y) { return chain(x.v - y.v, 1.0, x, -1.0, y); }
template <int N> Dual<N> operator*(const Dual<N>& x, const Dual<N>& y) { return chain(x.v * y.v, y.v, x, x.v, y); }
template <int N> Dual<N> operator/(const Dual<N>& x, const Dual<N>& y) {
  const double q = x.v / y.v;
  return chain(q, 1.0 / y.v, x, -q / y.v, y);
}
template <int N> Dual<N> operator-(const Dual<N>& x) { return chain(-x.v, -1.0, x); }
template <int N> Dual<N> operator+(const Dual<N>& x, double c) { return chain(x.v + c, 1.0, x); }
template <int N> Dual<N> operator+(double c, const Dual<N>& x) { return chain(x.v + c, 1.0, x); }
template <int N> Dual<N> operator-(const Dual<N>& x, double c) { return chain(x.v - c, 1.0, x); }
template <int N> Dual<N> operator-(double c, const Dual<N>& x) { return chain(c - x.v, -1.0, x); }
template <int N> Dual<N> operator*(const Dual<N>& x, double c) { return chain(x.v * c, c, x); }
template <int N> Dual<N> operator*(double c, const Dual<N>& x) { return chain(x.v * c, c, x); }
template <int N> Dual<N> operator/(const Dual<N>& x, double c) { return chain(x.v / c, 1.0 / c, x); }
template <int N> Dual<N> operator/(double c, const Dual<N>& x) {
  const double q = c / x.v;
  return chain(q, -q / x.v, x);
}
template <int N> Dual<N>& operator+=(Dual<N>& x, const Dual<N>& y) { return x = x + y; }
template <int N> Dual<N>& operator-=(Dual<N>& x, const Dual<N>& y) { return x = x - y; }

template <int N> Dual<N> sqrt(const Dual<N>& x) {
  const double s = std::sqrt(x.v);
  return chain(s, 0.5 / s, x);
}
template <int N> Dual<N> exp(const Dual<N>& x) {
  const double e = std::exp(x.v);
  return chain(e, e, x);
}
template <int N> Dual<N> log(const Dual<N>& x) { return chain(std::log(x.v), 1.0 / x.v, x); }

}  // namespace ehsa::plant
