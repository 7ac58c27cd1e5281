#pragma once
// Parameter structs of the components (PHYSICS.md "Reference EHSA" and "Hydraulic fluid"; seed
// 000 section 3): every field SI with a unit suffix, the default member initialisers the
// reference values, tagged as in PHYSICS.md ([S] published, [R] textbook, [E] engineering
// estimate, [D] derived from other rows). An assembly aggregates them into its own parameter
// struct and field table (EhsaParams and visit_params() in ehsa/params.hpp), so a second model
// (seed 001's tandem actuators, pumps, filters) reuses the same structs, one per instance.

namespace ehsa::plant {

enum FluidType : int { kFluidMil5606 = 0, kFluidMil83282 = 1 };
inline constexpr const char* kFluidTypeNames[] = {"MIL-PRF-5606", "MIL-PRF-83282"};

struct FluidParams {
  int type = kFluidMil5606;                  ///< FluidType index [S]
  double air_content = 0.001;                ///< entrained air volume fraction R at air_ref_pressure (-) [E]
  double air_ref_pressure_pa = 1.0e5;        ///< pressure at which R is given (Pa) [R]
  double polytropic_index = 1.4;             ///< air compression exponent n (-) [R]
  double bulk_modulus_ref_pa = 1.45e9;       ///< liquid bulk modulus b0 at ref temperature, p = 0 (Pa) [E]
  double bulk_modulus_pressure_coef = 8.0;   ///< K' in beta_l = (b0 + K' p) exp(-lambda dT) (-) [E]
  double bulk_modulus_temp_coef_1_k = 0.006; ///< lambda (1/K) [E]
  double bulk_modulus_ref_temp_k = 313.15;   ///< T0 of the bulk-modulus law (K) [E]
  double wall_bulk_modulus_pa = 5.0e10;      ///< cylinder/hose wall compliance as a modulus (Pa) [E]
  double thermal_expansion_1_k = 8.0e-4;     ///< a_T in rho = rho0 [1 - a_T (T - T0) + p / beta_l] (1/K) [E]
  double min_pressure_pa = 1.0e4;            ///< smooth floor of the pressure used in the air law (Pa) [E]
};

struct ServoValveParams {
  double rated_current_a = 0.010;            ///< rated current (A) [E]
  double current_time_constant_s = 2.0e-4;   ///< coil + current-amplifier lag L/R (s) [E]
  double null_bias_a = 1.0e-4;               ///< null bias as equivalent current (A), 1 % [E]
  double null_shift_a_per_k = 1.0e-6;        ///< null shift with oil temperature from 40 C (A/K) [E]
  double null_shift_a_per_pa = 1.0e-12;      ///< null shift with supply pressure from 20.7 MPa (A/Pa) [E]
  // Torque motor (Merritt 1967 ch. 8): K_t and K_m scale with magnet strength s as s and s^2.
  double torque_constant_n_m_a = 3.481;      ///< K_t at magnet strength 1 (N m/A) [D: Q_R = 15 l/min at 7 MPa, 10 mA]
  double magnet_strength = 1.0;              ///< relative permanent-magnet strength (-) [E]
  double armature_stiffness_n_m_rad = 6.0;   ///< K_a, armature pivot (flexure tube) stiffness (N m/rad) [E]
  double magnetic_spring_n_m_rad = 2.4;      ///< K_m at magnet strength 1, negative spring (N m/rad) [E]
  double armature_inertia_kg_m2 = 2.0e-7;    ///< J of armature + flapper (kg m^2) [E]
  double armature_damping_n_m_s_rad = 1.0e-3;///< B, about 0.5 of critical (N m s/rad) [E]
  double flapper_length_m = 0.008;           ///< r, pivot to nozzle (m) [E]
  double wire_length_m = 0.012;              ///< b, nozzle to spool (feedback wire) (m) [E]
  double wire_stiffness_n_m = 4500.0;        ///< K_w, feedback-wire stiffness at the ball (N/m) [E]
  double feedback_backlash_m = 0.0;          ///< free play of the wire's ball in the spool slot (total, m) [E]: a worn or cracked connection, 0 healthy
  double flapper_contact_stiffness_n_m = 1.0e6; ///< flapper on nozzle stop (N/m) [E]
  // Flapper-nozzle pilot stage.
  double nozzle_diameter_m = 2.0e-4;         ///< D_n (m) [E]
  double flapper_null_gap_m = 4.0e-5;        ///< x_f0 (m) [E]
  double nozzle_cd = 0.6;                    ///< C_df (-) [R]
  double inlet_orifice_diameter_m = 1.549e-4;///< D_o (m) [D: C_do A_o = C_df pi D_n x_f0, bridge at p_s/2]
  double inlet_orifice_cd = 0.8;             ///< C_do (-) [R]
  double pilot_volume_m3 = 1.0e-7;           ///< each spool-end volume (m^3) [E]
  // Spool / main stage.
  double spool_diameter_m = 4.0e-3;          ///< spool end (pilot) area from this diameter (m) [E]
  double spool_mass_kg = 0.005;              ///< m_s (kg) [E]
  double spool_viscous_n_s_m = 2.0;          ///< B_s (N s/m) [E]
  double spool_coulomb_n = 0.2;              ///< spool friction (N) [E]
  double spool_friction_velocity_m_s = 1.0e-3; ///< width of the smooth sign (m/s) [E]
  double area_gradient_m = 0.01257;          ///< w, full annulus of the 4 mm spool (m) [E]
  double orifice_cd = 0.61;                  ///< main-stage discharge coefficient (-) [R]
  double radial_clearance_m = 6.0e-6;        ///< spool/sleeve radial clearance c_r: null leakage (m) [E]
  double underlap_m = -4.0e-6;               ///< land underlap u at null, < 0 overlap, 0 critical centre (m) [E]
  double flow_force_coef = 0.43;             ///< 2 Cd Cv cos(69 deg) (Merritt eq. 5-66) (-) [R]
};

struct ActuatorParams {
  double area_1_m2 = 3.0e-3;                 ///< piston area, chamber 1 (extend) (m^2) [E]
  double area_2_m2 = 3.0e-3;                 ///< piston area, chamber 2 (m^2) [E]
  double stroke_m = 0.050;                   ///< full stroke, +/- stroke/2 about centre (m) [E]
  double dead_volume_1_m3 = 3.0e-5;          ///< dead volume chamber 1 (m^3) [E]
  double dead_volume_2_m3 = 3.0e-5;          ///< dead volume chamber 2 (m^3) [E]
};

struct LeakageParams {
  double k1_m3_s_pa = 4.0e-15;               ///< laminar internal leakage, seed 000 eq. (1) (m^3/(s Pa)) [E]
  double k2_m3_s_sqrtpa = 0.0;               ///< orifice internal leakage, eq. (1) (m^3/(s Pa^0.5)) [E]
  double k2_transition_pa = 1.0e5;           ///< dp0 of the smooth square root (Pa) [E]
};

struct FrictionParams {
  double seal_breakaway_n = 200.0;           ///< F0 (N) [E]
  double seal_pressure_coef_n_pa = 2.5e-5;   ///< c_p, 2.5 N/bar (N/Pa) [E]
  double seal_velocity_m_s = 1.0e-3;         ///< width of the smooth sign (m/s) [E]
  double viscous_n_s_m = 3000.0;             ///< viscous friction (N s/m) [E]
};

struct LoadParams {
  bool aero_enabled = true;                  ///< hinge moment when airborne
  double surface_area_m2 = 2.0;              ///< S (m^2) [E]
  double surface_chord_m = 0.5;              ///< c (m) [E]
  double horn_radius_m = 0.1;                ///< r: rod force = H / r, delta = x / r (m) [E]
  double ch0 = 0.0;                          ///< C_h0 (-) [E]
  double ch_alpha_1_rad = -0.3;              ///< C_h_alpha (1/rad) [E]
  double ch_delta_1_rad = -0.6;              ///< C_h_delta (1/rad) [E]
  double alpha_rad = 0.05;                   ///< angle of attack at the surface (rad) [E]
  bool gusts_enabled = true;                 ///< Dryden vertical gust (MIL-F-8785C)
  double wind_20ft_m_s = 15.4333;            ///< W20, 30 kt = medium turbulence (m/s) [S]
};

struct ChannelParams {
  double noise_sd;                           ///< rms noise (channel unit)
  double range_min;                          ///< ADC range (channel unit)
  double range_max;
  int adc_bits;                              ///< ADC resolution (bits)
};

struct LvdtParams {
  double bandwidth_hz;                       ///< demodulation low-pass natural frequency (Hz)
  double damping;                            ///< its damping ratio (-)
  ChannelParams ch;
};

}  // namespace ehsa::plant
