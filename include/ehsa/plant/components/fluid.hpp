#pragma once
// Hydraulic fluid properties (PHYSICS.md "Hydraulic fluid"): viscosity fits of MIL-PRF-5606
// (Vogel) and MIL-PRF-83282 (Walther), density with thermal expansion and compressibility,
// liquid bulk modulus versus pressure and temperature, effective bulk modulus with entrained
// air (Merritt-style mixture) and wall compliance.
#include <cmath>

#include "ehsa/plant/components/component_params.hpp"
#include "ehsa/plant/components/smooth.hpp"

namespace ehsa::plant {

// MIL-PRF-83282's Walther constants (below), for the features that refer to 40 C with the
// fluid's own law.
inline constexpr double kWalther83282A = 8.9675;
inline constexpr double kWalther83282B = 3.5662;

// Kinematic viscosity (m^2/s) at temperature T (K): 5606 Vogel fit ln(nu_cSt) = -1.1404 +
// 621.95 / (T - 148.59); 83282 Walther fit log10(log10(nu_cSt + 0.7)) = 8.9675 - 3.5662 log10 T.
double kinematic_viscosity_m2_s(int fluid_type, double temp_k);
// Density at 15 C and atmospheric pressure (kg/m^3): 5606 865, 83282 845 [R].
double reference_density_kg_m3(int fluid_type);
// rho = rho0 [1 - a_T (T - 288.15) + p / beta_l(p, T)].
double density_kg_m3(const FluidParams& f, double temp_k, double pressure_pa);
// Liquid bulk modulus beta_l = (b0 + K' p) exp(-lambda (T - T0)) (Pa).
double liquid_bulk_modulus_pa(const FluidParams& f, double temp_k, double pressure_pa);
// Air-liquid mixture: x = R (p0 / p)^(1/n); beta_eff = beta_l (1 + x) / (1 + x beta_l / (n p)).
double mixture_bulk_modulus_pa(double beta_l_pa, double pressure_pa, double air_content,
                               double air_ref_pressure_pa, double polytropic_index);

// Per-sample fluid state: everything that depends on temperature only (temperature changes
// slowly, so these are computed once per sample, not in the right-hand side).
struct FluidState {
  double temp_k = 313.15;
  double density_kg_m3 = 865.0;     ///< at the sample's mean system pressure
  double nu_m2_s = 1.4e-5;          ///< kinematic viscosity
  double mu_pa_s = 1.2e-2;          ///< dynamic viscosity
  double beta_temp_factor = 1.0;    ///< exp(-lambda (T - T0))
  double b0_pa = 1.45e9;
  double k_prime = 8.0;
  double air_content = 0.001;
  double air_p0_pa = 1.0e5;
  double inv_n = 1.0 / 1.4;
  double n = 1.4;
  double inv_wall_pa = 1.0 / 5.0e10;
  double min_pressure_pa = 1.0e4;
};
FluidState make_fluid_state(const FluidParams& f, double temp_k, double mean_pressure_pa);

// Effective bulk modulus of a chamber at pressure p: mixture law with the liquid modulus at p,
// then the wall in series, 1/beta_e = 1/beta_eff + 1/beta_wall. The pressure enters the air law
// through a smooth floor (FluidParams::min_pressure_pa) so cavitating chambers stay finite.
template <class T>
T effective_bulk_modulus(const FluidState& fs, const T& p) {
  using std::exp;
  using std::log;
  const T pe = soft_pos(p, fs.min_pressure_pa);
  const T beta_l = (fs.b0_pa + fs.k_prime * pe) * fs.beta_temp_factor;
  T beta_eff = beta_l;
  if (fs.air_content > 0.0) {
    // (p0 / p)^(1/n): one exp/log pair; for n = 1 (isothermal) the power is a division.
    const T ratio = fs.air_p0_pa / pe;
    const T x = fs.n == 1.0 ? fs.air_content * ratio : fs.air_content * exp(fs.inv_n * log(ratio));
    beta_eff = beta_l * (1.0 + x) / (1.0 + x * beta_l / (fs.n * pe));
  }
  return 1.0 / (1.0 / beta_eff + fs.inv_wall_pa);
}

}  // namespace ehsa::plant
