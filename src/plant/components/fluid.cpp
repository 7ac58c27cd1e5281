#include "ehsa/plant/components/fluid.hpp"

#include <cmath>

namespace ehsa::plant {

namespace {
constexpr double kCst = 1.0e-6;        // m^2/s per cSt
constexpr double kDensityRefK = 288.15; // density reference temperature, 15 C [R]
}  // namespace

double kinematic_viscosity_m2_s(int fluid_type, double temp_k) {
  if (fluid_type == kFluidMil83282) {
    const double loglog = kWalther83282A - kWalther83282B * std::log10(temp_k);
    return (std::pow(10.0, std::pow(10.0, loglog)) - 0.7) * kCst;
  }
  return std::exp(-1.1404 + 621.95 / (temp_k - 148.59)) * kCst;
}

double reference_density_kg_m3(int fluid_type) {
  return fluid_type == kFluidMil83282 ? 845.0 : 865.0;
}

double liquid_bulk_modulus_pa(const FluidParams& f, double temp_k, double pressure_pa) {
  return (f.bulk_modulus_ref_pa + f.bulk_modulus_pressure_coef * pressure_pa) *
         std::exp(-f.bulk_modulus_temp_coef_1_k * (temp_k - f.bulk_modulus_ref_temp_k));
}

double density_kg_m3(const FluidParams& f, double temp_k, double pressure_pa) {
  return reference_density_kg_m3(f.type) *
         (1.0 - f.thermal_expansion_1_k * (temp_k - kDensityRefK) +
          pressure_pa / liquid_bulk_modulus_pa(f, temp_k, pressure_pa));
}

double mixture_bulk_modulus_pa(double beta_l_pa, double pressure_pa, double air_content,
                               double air_ref_pressure_pa, double polytropic_index) {
  const double x = air_content * std::pow(air_ref_pressure_pa / pressure_pa, 1.0 / polytropic_index);
  return beta_l_pa * (1.0 + x) / (1.0 + x * beta_l_pa / (polytropic_index * pressure_pa));
}

FluidState make_fluid_state(const FluidParams& f, double temp_k, double mean_pressure_pa) {
  FluidState fs;
  fs.temp_k = temp_k;
  fs.density_kg_m3 = density_kg_m3(f, temp_k, mean_pressure_pa);
  fs.nu_m2_s = kinematic_viscosity_m2_s(f.type, temp_k);
  fs.mu_pa_s = fs.nu_m2_s * fs.density_kg_m3;
  fs.beta_temp_factor = std::exp(-f.bulk_modulus_temp_coef_1_k * (temp_k - f.bulk_modulus_ref_temp_k));
  fs.b0_pa = f.bulk_modulus_ref_pa;
  fs.k_prime = f.bulk_modulus_pressure_coef;
  fs.air_content = f.air_content;
  fs.air_p0_pa = f.air_ref_pressure_pa;
  fs.n = f.polytropic_index;
  fs.inv_n = 1.0 / f.polytropic_index;
  fs.inv_wall_pa = 1.0 / f.wall_bulk_modulus_pa;
  fs.min_pressure_pa = f.min_pressure_pa;
  return fs;
}

}  // namespace ehsa::plant
