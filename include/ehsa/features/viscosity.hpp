#pragma once
// Oil viscosity ratio for temperature compensation of features (seed 001 eq. (19): F_fo1 is
// scaled by mu_40 / mu(T)). Vogel fit of MIL-PRF-5606 kinematic viscosity (PHYSICS.md [E]):
//   ln(nu_cSt) = A + B / (T_K - C),  A = -1.1404, B = 621.95 K, C = 148.59 K
// The density change over the range (about 8e-4 1/K) is left out: it moves the ratio by less
// than 5 % between 0 and 70 C and cancels in any feature that is also normalised by its
// baseline. No allocation, no exceptions.
#include <cmath>
#include <limits>

namespace ehsa::features {

struct VogelFit {
  double a = -1.1404;   ///< (ln cSt)
  double b_k = 621.95;  ///< (K)
  double c_k = 148.59;  ///< (K)
};

// MIL-PRF-83282 (the helicopter's fluid, HELICOPTER.md 7): a Vogel fit through the plant's
// Walther fit (fluid.cpp: log10 log10(nu_cSt + 0.7) = 8.9675 - 3.5662 log10 T) at -20, 40 and
// 100 C. Its ratio to 40 C is within 1.8 % of the Walther fit's from -20 to 120 C (worst near
// -5 C; 16 % at -40 C). The 5606 default is wrong for this oil by a factor 1.67 at 0 C and 0.76 at 80 C
// (tests/plant/heli/test_fo1_feature.cpp).
inline constexpr VogelFit kVogelMil83282{-2.3528, 782.15, 156.46};

// Kinematic viscosity (m^2/s) at temperature_k; NaN outside (c_k, inf).
inline double vogel_viscosity_m2_s(double temperature_k, const VogelFit& fit = VogelFit{}) noexcept {
  if (!(temperature_k > fit.c_k)) return std::numeric_limits<double>::quiet_NaN();
  return 1e-6 * std::exp(fit.a + fit.b_k / (temperature_k - fit.c_k));
}

// nu(40 C) / nu(T): multiply a quantity proportional to viscosity by this to refer it to 40 C.
inline double viscosity_ratio_to_40c(double temperature_k, const VogelFit& fit = VogelFit{}) noexcept {
  constexpr double kT40 = 313.15;
  return std::exp(fit.b_k / (kT40 - fit.c_k) - fit.b_k / (temperature_k - fit.c_k));
}

// Walther's law, log10 log10(nu_cSt + 0.7) = a - b log10 T (ASTM D341; the plant's 83282 fit is
// a = 8.9675, b = 3.5662): nu(40 C) / nu(T). NaN for a non-positive temperature.
// Walther's nu (cSt) at temperature_k.
inline double walther_nu_cst(double temperature_k, double a, double b) noexcept {
  return std::pow(10.0, std::pow(10.0, a - b * std::log10(temperature_k))) - 0.7;
}
// The same ratio on a nu(40 C) computed once (walther_nu_cst(313.15, a, b)): the same result.
inline double walther_viscosity_ratio_to_40c(double temperature_k, double a, double b, double nu40_cst) noexcept {
  if (!(temperature_k > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return nu40_cst / walther_nu_cst(temperature_k, a, b);
}
inline double walther_viscosity_ratio_to_40c(double temperature_k, double a, double b) noexcept {
  return walther_viscosity_ratio_to_40c(temperature_k, a, b, walther_nu_cst(313.15, a, b));
}

// rho(40 C) / rho(T) for rho = rho_0 (1 - alpha (T - 288.15 K)): turns a kinematic viscosity
// ratio into the dynamic one, mu_40 / mu(T) = nu_40 / nu(T) * rho_40 / rho(T).
inline double density_ratio_to_40c(double temperature_k, double alpha_1_k) noexcept {
  constexpr double kRefK = 288.15;
  return (1.0 - alpha_1_k * (313.15 - kRefK)) / (1.0 - alpha_1_k * (temperature_k - kRefK));
}

}  // namespace ehsa::features
