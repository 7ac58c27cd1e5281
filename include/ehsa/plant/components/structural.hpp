#pragma once
// A scalar that carries, beside its value, the set of state variables it depends on: a
// component or model RHS templated on the scalar, evaluated once on Structural<N>, yields the
// structural non-zeros of its Jacobian (the CSC pattern a sparse LU such as KLU factors).
// Unlike a dual number, a product with a zero value keeps the dependency, so the pattern holds
// for every state; only value branches (end stops, contact) decide which terms exist, and a
// model evaluates each branch once (EhsaModel::jacobian_pattern).
#include <bitset>
#include <cmath>

#include "ehsa/plant/components/smooth.hpp"

namespace ehsa::plant {

template <int N>
struct Structural {
  double v = 0.0;        ///< value, computed as on double
  std::bitset<N> deps;   ///< variables it depends on

  Structural() = default;
  Structural(double value) : v(value) {}  // NOLINT: constants promote implicitly
  Structural(double value, const std::bitset<N>& d) : v(value), deps(d) {}
  static Structural variable(double value, int slot) {
    Structural r(value);
    r.deps.set(static_cast<std::size_t>(slot));
    return r;
  }
};

template <int N>
double value_of(const Structural<N>& x) { return x.v; }

template <int N> Structural<N> operator+(const Structural<N>& x, const Structural<N>& y) { return {x.v + y.v, x.deps | y.deps}; }
template <int N> Structural<N> operator-(const Structural<N>& x, const Structural<N>& y) { return {x.v - y.v, x.deps | y.deps}; }
template <int N> Structural<N> operator*(const Structural<N>& x, const Structural<N>& y) { return {x.v * y.v, x.deps | y.deps}; }
template <int N> Structural<N> operator/(const Structural<N>& x, const Structural<N>& y) { return {x.v / y.v, x.deps | y.deps}; }
template <int N> Structural<N> operator-(const Structural<N>& x) { return {-x.v, x.deps}; }
template <int N> Structural<N> operator+(const Structural<N>& x, double c) { return {x.v + c, x.deps}; }
template <int N> Structural<N> operator+(double c, const Structural<N>& x) { return {c + x.v, x.deps}; }
template <int N> Structural<N> operator-(const Structural<N>& x, double c) { return {x.v - c, x.deps}; }
template <int N> Structural<N> operator-(double c, const Structural<N>& x) { return {c - x.v, x.deps}; }
template <int N> Structural<N> operator*(const Structural<N>& x, double c) { return {x.v * c, x.deps}; }
template <int N> Structural<N> operator*(double c, const Structural<N>& x) { return {c * x.v, x.deps}; }
template <int N> Structural<N> operator/(const Structural<N>& x, double c) { return {x.v / c, x.deps}; }
template <int N> Structural<N> operator/(double c, const Structural<N>& x) { return {c / x.v, x.deps}; }
template <int N> Structural<N>& operator+=(Structural<N>& x, const Structural<N>& y) { return x = x + y; }
template <int N> Structural<N>& operator-=(Structural<N>& x, const Structural<N>& y) { return x = x - y; }
template <int N> Structural<N> sqrt(const Structural<N>& x) { return {std::sqrt(x.v), x.deps}; }
template <int N> Structural<N> exp(const Structural<N>& x) { return {std::exp(x.v), x.deps}; }
template <int N> Structural<N> log(const Structural<N>& x) { return {std::log(x.v), x.deps}; }

}  // namespace ehsa::plant
