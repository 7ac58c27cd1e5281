#include "ehsa/plant/components/servovalve.hpp"

#include <cmath>

namespace ehsa::plant {

namespace {
constexpr double kPi = 3.14159265358979323846;
// Pilot orifices are turbulent at every operating point; the smooth root only has to remove
// the infinite slope at zero drop. 0.1 bar keeps its error below 1e-4 % above 10 bar.
constexpr double kPilotTransitionPa = 1.0e4;
constexpr double kNullTempK = 313.15;     // null-shift reference: 40 C
constexpr double kNullSupplyPa = 20.7e6;  // null-shift reference: nominal supply
}  // namespace

ServoValveConst make_servovalve_const(const ServoValveParams& s, const FluidState& fs,
                                      double supply_pa, double return_pa,
                                      double temp_k) {
  ServoValveConst c;
  const double root2_rho = std::sqrt(2.0 / fs.density_kg_m3);
  c.i_null_a = s.null_bias_a + s.null_shift_a_per_k * (temp_k - kNullTempK) +
               s.null_shift_a_per_pa * (supply_pa - kNullSupplyPa);
  c.inv_tau = 1.0 / s.current_time_constant_s;
  // Merritt: K_t proportional to the magnet flux, the magnetic spring K_m to its square.
  c.kt = s.torque_constant_n_m_a * s.magnet_strength;
  c.k_net = s.armature_stiffness_n_m_rad - s.magnetic_spring_n_m_rad * s.magnet_strength * s.magnet_strength;
  c.inv_j = 1.0 / s.armature_inertia_kg_m2;
  c.b_arm = s.armature_damping_n_m_s_rad;
  c.r = s.flapper_length_m;
  c.rb = s.flapper_length_m + s.wire_length_m;
  c.kw = s.wire_stiffness_n_m;
  c.backlash_half = 0.5 * s.feedback_backlash_m;
  c.backlash_eps = 0.05 * c.backlash_half;  // 5 % of the play: sharp, yet smooth for CVODE
  c.k_contact = s.flapper_contact_stiffness_n_m;
  c.xf0 = s.flapper_null_gap_m;
  c.gap_eps = 0.02 * s.flapper_null_gap_m;
  c.an_r = kPi * 0.25 * s.nozzle_diameter_m * s.nozzle_diameter_m * s.flapper_length_m;
  c.c_nozzle = s.nozzle_cd * kPi * s.nozzle_diameter_m * root2_rho;
  c.c_inlet = s.inlet_orifice_cd * kPi * 0.25 * s.inlet_orifice_diameter_m * s.inlet_orifice_diameter_m * root2_rho;
  c.pilot_pt = kPilotTransitionPa;
  c.beta_pilot_over_v =
      effective_bulk_modulus(fs, pilot_null_pressure_pa(c, supply_pa, return_pa)) / s.pilot_volume_m3;
  c.as = kPi * 0.25 * s.spool_diameter_m * s.spool_diameter_m;
  c.inv_ms = 1.0 / s.spool_mass_kg;
  c.bs = s.spool_viscous_n_s_m;
  c.fc = s.spool_coulomb_n;
  c.v_eps = s.spool_friction_velocity_m_s;
  c.clearance = s.radial_clearance_m;
  c.underlap = s.underlap_m;
  // Land resistances (servovalve.hpp, land_flow). At s = 0: pos = c_r / 2, h^3 = (5/4)^(3/2) c_r^3,
  // and R_l = 32 mu / (pi w c_r^2) (Merritt) gives L_e = ((5/4)^(3/2) 8 / (3 pi) - 1/2) c_r.
  const double w = s.area_gradient_m;
  c.land.rl = 12.0 * fs.mu_pa_s / w;
  c.land.rt = fs.density_kg_m3 / (2.0 * s.orifice_cd * s.orifice_cd * w * w);
  c.land.edge = (std::pow(1.25, 1.5) * 8.0 / (3.0 * kPi) - 0.5) * s.radial_clearance_m;
  c.c_flow_force = s.flow_force_coef * s.area_gradient_m;
  return c;
}

double pilot_null_pressure_pa(const ServoValveConst& c, double supply_pa, double return_pa) {
  // c_inlet sqrt(ps - pi) = c_nozzle g0 sqrt(pi - pr), g0 the smoothed null gap.
  const double g0 = soft_pos(c.xf0, c.gap_eps);
  const double k = c.c_nozzle * g0 / c.c_inlet;
  return (supply_pa + k * k * return_pa) / (1.0 + k * k);
}

}  // namespace ehsa::plant
