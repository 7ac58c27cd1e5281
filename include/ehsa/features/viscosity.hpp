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

}  // namespace ehsa::features
