#pragma once
// Parameters of the reference EHSA plant (PHYSICS.md "Reference EHSA", seed 000 section 3).
// Every field is SI with a unit suffix; the default member initialisers are the reference
// values. Tags follow PHYSICS.md: [S] published, [R] textbook, [E] engineering estimate,
// [D] derived from other rows.
//
// visit_params() is THE field table: validation (validate()), YAML loading and --param
// overrides (ehsa::sim) all walk it, so a field added here once is loadable, overridable and
// validated everywhere. The visitor is called as
//     v(std::string_view path, Field& field, const ParamInfo& info)
// with Field one of double, int, bool or ParamEnum (const variants from the const overload).
#include <string_view>

namespace ehsa::plant {

struct ParamInfo {
  double min;        ///< physically valid lower bound (inclusive)
  double max;        ///< physically valid upper bound (inclusive)
  const char* unit;  ///< SI unit string, "-" for dimensionless
  const char* tag;   ///< PHYSICS.md tag: "S", "R", "E" or "D"
};

// An enumerated field: the stored value is an index into names[0..count).
template <class Int>
struct BasicParamEnum {
  Int& value;
  const char* const* names;
  int count;
  const char* name() const { return (value >= 0 && value < count) ? names[value] : "?"; }
  // Index of `n` in names, or -1.
  int find(std::string_view n) const {
    for (int i = 0; i < count; ++i)
      if (n == names[i]) return i;
    return -1;
  }
};
using ParamEnum = BasicParamEnum<int>;
using ConstParamEnum = BasicParamEnum<const int>;

enum FluidType : int { kFluidMil5606 = 0, kFluidMil83282 = 1 };
inline constexpr const char* kFluidTypeNames[] = {"MIL-PRF-5606", "MIL-PRF-83282"};

enum ProfileShape : int { kShapeLinear = 0, kShapeExp = 1 };

enum LinearSolverType : int { kLinSolEigenDense = 0, kLinSolSundialsDense = 1 };
inline constexpr const char* kLinearSolverNames[] = {"eigen-dense", "sundials-dense"};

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
  double torque_constant_n_m_a = 3.432;      ///< K_t at magnet strength 1 (N m/A) [D: Q_R = 15 l/min at 7 MPa, 10 mA]
  double magnet_strength = 1.0;              ///< relative permanent-magnet strength (-) [E]
  double armature_stiffness_n_m_rad = 6.0;   ///< K_a, armature pivot (flexure tube) stiffness (N m/rad) [E]
  double magnetic_spring_n_m_rad = 2.4;      ///< K_m at magnet strength 1, negative spring (N m/rad) [E]
  double armature_inertia_kg_m2 = 2.0e-7;    ///< J of armature + flapper (kg m^2) [E]
  double armature_damping_n_m_s_rad = 1.0e-3;///< B, about 0.5 of critical (N m s/rad) [E]
  double flapper_length_m = 0.008;           ///< r, pivot to nozzle (m) [E]
  double wire_length_m = 0.012;              ///< b, nozzle to spool (feedback wire) (m) [E]
  double wire_stiffness_n_m = 4500.0;        ///< K_w, feedback-wire stiffness at the ball (N/m) [E]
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
  double radial_clearance_m = 5.0e-6;        ///< spool/sleeve radial clearance: null leakage (m) [E]
  double transition_reynolds = 100.0;        ///< laminar/turbulent transition Re (-) [R]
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

struct MechanicsParams {
  double case_mass_kg = 10.0;                ///< actuator body (kg) [E]
  double rod_mass_kg = 5.0;                  ///< piston + rod (kg) [E]
  double load_mass_kg = 1000.0;              ///< surface inertia at the rod (kg) [E]
  double mount_stiffness_n_m = 1.0e8;        ///< mounting compliance (N/m) [E]
  double mount_damping_n_s_m = 3.0e3;        ///< (N s/m) [E]
  double rod_end_stiffness_n_m = 3.0e8;      ///< rod-end compliance (N/m) [E]
  double rod_end_damping_n_s_m = 3.0e3;      ///< (N s/m) [E]
  double load_stiffness_n_m = 0.0;           ///< surface spring to structure (N/m) [E]
  double load_damping_n_s_m = 0.0;           ///< surface damping to structure (N s/m) [E]
  double stop_stiffness_n_m = 1.0e9;         ///< end stops (N/m) [E]
  double stop_damping_n_s_m = 1.0e5;         ///< end stops, while in contact (N s/m) [E]
  double initial_position_m = 0.0;           ///< rod position relative to case at t = 0 (m)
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

struct ControllerParams {
  double sample_period_s = 1.0e-3;           ///< position loop, sensors and plant step (s) [E]
  double kv_1_s = 25.0;                      ///< loop velocity gain Kv (1/s) [E]
  double design_velocity_gain_m_s_a = 12.96; ///< no-load rod speed per amp of the reference valve (m/(s A)) [D: model, 129.6 mm/s at 10 mA]
  double current_limit_a = 0.010;            ///< current command limit (A) [E]
  double feedforward = 0.0;                  ///< velocity feed-forward fraction of cmd rate (-) [E]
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

struct SensorParams {
  LvdtParams rod_lvdt{300.0, 0.7, {1.0e-5, -0.03, 0.03, 14}};        ///< [E]
  LvdtParams spool_lvdt{500.0, 0.7, {5.0e-7, -6.0e-4, 6.0e-4, 14}};  ///< [E]
  ChannelParams dp{2.0e4, -25.0e6, 25.0e6, 14};                      ///< [E]
  ChannelParams chamber_pressure{2.0e4, 0.0, 35.0e6, 14};            ///< [E]
  bool chamber_pressures_fitted = false;     ///< p1/p2 transducers present (valid bits)
  ChannelParams current{2.0e-5, -0.02, 0.02, 12};                    ///< [E]
  ChannelParams oil_temp{0.2, 200.0, 450.0, 12};                     ///< [E]
  ChannelParams supply{5.0e4, 0.0, 35.0e6, 12};                      ///< [E]
};

struct IntegratorParams {
  // Defaults chosen for real-time speed (see bench_plant.cpp): against a 1e-9 reference over
  // 1.5-3 s airborne the truth differs by about 3 um rms at the rod, 0.3-0.5 bar rms in p1, 0.25 um
  // at the spool. rel_tol = abs_tol_fraction = 1e-4 with max_order 5 gives about 0.4 um /
  // 0.1 bar at 3-4x the cost.
  double rel_tol = 1.0e-3;                   ///< CVODE relative tolerance (-)
  double abs_tol_fraction = 1.0e-3;          ///< absolute tolerance as a fraction of each state's scale (-)
  int max_order = 2;                         ///< BDF order limit (1-5); 2 is A-stable for the lightly damped kHz modes
  int max_steps_per_sample = 500;            ///< CVodeSetMaxNumSteps per sample (bounded cost)
  double max_step_s = 0.0;                   ///< CVodeSetMaxStep, 0 = no limit (s)
  bool analytic_jacobian = true;             ///< false: CVODE difference quotients
  bool stability_limit_detection = false;     ///< CVodeSetStabLimDet: BDF order >= 3 vs lightly damped modes
  double lsetup_gamma_tolerance = 0.3;       ///< CVodeSetDeltaGammaMaxLSetup: relative gamma change before a new LU (-)
  int linear_solver = kLinSolEigenDense;     ///< LinearSolverType: dense LU by Eigen (fixed size) or SUNLinSol_Dense
};

struct EhsaParams {
  FluidParams fluid;
  ServoValveParams servovalve;
  ActuatorParams actuator;
  LeakageParams leakage;
  FrictionParams friction;
  MechanicsParams mechanics;
  LoadParams load;
  ControllerParams controller;
  SensorParams sensors;
  IntegratorParams integrator;
};

namespace detail {

template <class P>
struct EnumOf {
  using type = ParamEnum;
};
template <class P>
struct EnumOf<const P> {
  using type = ConstParamEnum;
};

template <class P, class V>
void visit_channel(P& c, V& v, std::string_view noise, std::string_view lo, std::string_view hi,
                   std::string_view bits, double range_lo, double range_hi, const char* unit) {
  v(noise, c.noise_sd, ParamInfo{0.0, range_hi - range_lo, unit, "E"});
  v(lo, c.range_min, ParamInfo{range_lo, range_hi, unit, "E"});
  v(hi, c.range_max, ParamInfo{range_lo, range_hi, unit, "E"});
  v(bits, c.adc_bits, ParamInfo{8, 24, "bit", "E"});
}

template <class P, class V>
void visit_params_impl(P& p, V& v) {
  using E = typename EnumOf<P>::type;
  constexpr double kInf = 1.0e300;
  // fluid
  E fluid_type{p.fluid.type, kFluidTypeNames, 2};
  v("fluid.type", fluid_type, ParamInfo{0, 1, "-", "S"});
  v("fluid.air_content", p.fluid.air_content, ParamInfo{0.0, 0.2, "-", "E"});
  v("fluid.air_ref_pressure_pa", p.fluid.air_ref_pressure_pa, ParamInfo{1.0e4, 1.0e6, "Pa", "R"});
  v("fluid.polytropic_index", p.fluid.polytropic_index, ParamInfo{1.0, 1.4, "-", "R"});
  v("fluid.bulk_modulus_ref_pa", p.fluid.bulk_modulus_ref_pa, ParamInfo{5.0e8, 3.0e9, "Pa", "E"});
  v("fluid.bulk_modulus_pressure_coef", p.fluid.bulk_modulus_pressure_coef, ParamInfo{0.0, 15.0, "-", "E"});
  v("fluid.bulk_modulus_temp_coef_1_k", p.fluid.bulk_modulus_temp_coef_1_k, ParamInfo{0.0, 0.02, "1/K", "E"});
  v("fluid.bulk_modulus_ref_temp_k", p.fluid.bulk_modulus_ref_temp_k, ParamInfo{200.0, 450.0, "K", "E"});
  v("fluid.wall_bulk_modulus_pa", p.fluid.wall_bulk_modulus_pa, ParamInfo{1.0e9, 1.0e15, "Pa", "E"});
  v("fluid.thermal_expansion_1_k", p.fluid.thermal_expansion_1_k, ParamInfo{0.0, 2.0e-3, "1/K", "E"});
  v("fluid.min_pressure_pa", p.fluid.min_pressure_pa, ParamInfo{1.0e2, 1.0e5, "Pa", "E"});
  // servovalve
  auto& s = p.servovalve;
  v("servovalve.rated_current_a", s.rated_current_a, ParamInfo{1.0e-3, 0.2, "A", "E"});
  v("servovalve.current_time_constant_s", s.current_time_constant_s, ParamInfo{1.0e-5, 1.0e-2, "s", "E"});
  v("servovalve.null_bias_a", s.null_bias_a, ParamInfo{-0.05, 0.05, "A", "E"});
  v("servovalve.null_shift_a_per_k", s.null_shift_a_per_k, ParamInfo{-1.0e-3, 1.0e-3, "A/K", "E"});
  v("servovalve.null_shift_a_per_pa", s.null_shift_a_per_pa, ParamInfo{-1.0e-9, 1.0e-9, "A/Pa", "E"});
  v("servovalve.torque_constant_n_m_a", s.torque_constant_n_m_a, ParamInfo{0.01, 100.0, "N m/A", "D"});
  v("servovalve.magnet_strength", s.magnet_strength, ParamInfo{0.1, 1.5, "-", "E"});
  v("servovalve.armature_stiffness_n_m_rad", s.armature_stiffness_n_m_rad, ParamInfo{0.01, 100.0, "N m/rad", "E"});
  v("servovalve.magnetic_spring_n_m_rad", s.magnetic_spring_n_m_rad, ParamInfo{0.0, 100.0, "N m/rad", "E"});
  v("servovalve.armature_inertia_kg_m2", s.armature_inertia_kg_m2, ParamInfo{1.0e-9, 1.0e-4, "kg m^2", "E"});
  v("servovalve.armature_damping_n_m_s_rad", s.armature_damping_n_m_s_rad, ParamInfo{1.0e-6, 1.0, "N m s/rad", "E"});
  v("servovalve.flapper_length_m", s.flapper_length_m, ParamInfo{1.0e-3, 0.05, "m", "E"});
  v("servovalve.wire_length_m", s.wire_length_m, ParamInfo{1.0e-3, 0.05, "m", "E"});
  v("servovalve.wire_stiffness_n_m", s.wire_stiffness_n_m, ParamInfo{0.0, 1.0e5, "N/m", "E"});
  v("servovalve.flapper_contact_stiffness_n_m", s.flapper_contact_stiffness_n_m, ParamInfo{0.0, 1.0e9, "N/m", "E"});
  v("servovalve.nozzle_diameter_m", s.nozzle_diameter_m, ParamInfo{5.0e-5, 2.0e-3, "m", "E"});
  v("servovalve.flapper_null_gap_m", s.flapper_null_gap_m, ParamInfo{5.0e-6, 2.0e-4, "m", "E"});
  v("servovalve.nozzle_cd", s.nozzle_cd, ParamInfo{0.1, 1.0, "-", "R"});
  v("servovalve.inlet_orifice_diameter_m", s.inlet_orifice_diameter_m, ParamInfo{2.0e-5, 2.0e-3, "m", "D"});
  v("servovalve.inlet_orifice_cd", s.inlet_orifice_cd, ParamInfo{0.1, 1.0, "-", "R"});
  v("servovalve.pilot_volume_m3", s.pilot_volume_m3, ParamInfo{1.0e-9, 1.0e-5, "m^3", "E"});
  v("servovalve.spool_diameter_m", s.spool_diameter_m, ParamInfo{1.0e-3, 0.05, "m", "E"});
  v("servovalve.spool_mass_kg", s.spool_mass_kg, ParamInfo{1.0e-4, 1.0, "kg", "E"});
  v("servovalve.spool_viscous_n_s_m", s.spool_viscous_n_s_m, ParamInfo{0.0, 1.0e3, "N s/m", "E"});
  v("servovalve.spool_coulomb_n", s.spool_coulomb_n, ParamInfo{0.0, 100.0, "N", "E"});
  v("servovalve.spool_friction_velocity_m_s", s.spool_friction_velocity_m_s, ParamInfo{1.0e-6, 1.0, "m/s", "E"});
  v("servovalve.area_gradient_m", s.area_gradient_m, ParamInfo{1.0e-4, 0.2, "m", "E"});
  v("servovalve.orifice_cd", s.orifice_cd, ParamInfo{0.1, 1.0, "-", "R"});
  v("servovalve.radial_clearance_m", s.radial_clearance_m, ParamInfo{1.0e-8, 1.0e-4, "m", "E"});
  v("servovalve.transition_reynolds", s.transition_reynolds, ParamInfo{1.0, 1.0e4, "-", "R"});
  v("servovalve.flow_force_coef", s.flow_force_coef, ParamInfo{0.0, 1.0, "-", "R"});
  // actuator
  v("actuator.area_1_m2", p.actuator.area_1_m2, ParamInfo{1.0e-5, 0.1, "m^2", "E"});
  v("actuator.area_2_m2", p.actuator.area_2_m2, ParamInfo{1.0e-5, 0.1, "m^2", "E"});
  v("actuator.stroke_m", p.actuator.stroke_m, ParamInfo{1.0e-3, 2.0, "m", "E"});
  v("actuator.dead_volume_1_m3", p.actuator.dead_volume_1_m3, ParamInfo{1.0e-7, 1.0e-2, "m^3", "E"});
  v("actuator.dead_volume_2_m3", p.actuator.dead_volume_2_m3, ParamInfo{1.0e-7, 1.0e-2, "m^3", "E"});
  // leakage
  v("leakage.k1_m3_s_pa", p.leakage.k1_m3_s_pa, ParamInfo{0.0, 1.0e-10, "m^3/(s Pa)", "E"});
  v("leakage.k2_m3_s_sqrtpa", p.leakage.k2_m3_s_sqrtpa, ParamInfo{0.0, 1.0e-6, "m^3/(s Pa^0.5)", "E"});
  v("leakage.k2_transition_pa", p.leakage.k2_transition_pa, ParamInfo{1.0, 1.0e6, "Pa", "E"});
  // friction
  v("friction.seal_breakaway_n", p.friction.seal_breakaway_n, ParamInfo{0.0, 1.0e5, "N", "E"});
  v("friction.seal_pressure_coef_n_pa", p.friction.seal_pressure_coef_n_pa, ParamInfo{0.0, 1.0e-3, "N/Pa", "E"});
  v("friction.seal_velocity_m_s", p.friction.seal_velocity_m_s, ParamInfo{1.0e-6, 1.0, "m/s", "E"});
  v("friction.viscous_n_s_m", p.friction.viscous_n_s_m, ParamInfo{0.0, 1.0e6, "N s/m", "E"});
  // mechanics
  auto& m = p.mechanics;
  v("mechanics.case_mass_kg", m.case_mass_kg, ParamInfo{0.1, 1.0e4, "kg", "E"});
  v("mechanics.rod_mass_kg", m.rod_mass_kg, ParamInfo{0.01, 1.0e4, "kg", "E"});
  v("mechanics.load_mass_kg", m.load_mass_kg, ParamInfo{0.01, 1.0e6, "kg", "E"});
  v("mechanics.mount_stiffness_n_m", m.mount_stiffness_n_m, ParamInfo{1.0e5, 1.0e13, "N/m", "E"});
  v("mechanics.mount_damping_n_s_m", m.mount_damping_n_s_m, ParamInfo{0.0, 1.0e8, "N s/m", "E"});
  v("mechanics.rod_end_stiffness_n_m", m.rod_end_stiffness_n_m, ParamInfo{1.0e5, 1.0e13, "N/m", "E"});
  v("mechanics.rod_end_damping_n_s_m", m.rod_end_damping_n_s_m, ParamInfo{0.0, 1.0e8, "N s/m", "E"});
  v("mechanics.load_stiffness_n_m", m.load_stiffness_n_m, ParamInfo{0.0, 1.0e10, "N/m", "E"});
  v("mechanics.load_damping_n_s_m", m.load_damping_n_s_m, ParamInfo{0.0, 1.0e8, "N s/m", "E"});
  v("mechanics.stop_stiffness_n_m", m.stop_stiffness_n_m, ParamInfo{1.0e5, 1.0e12, "N/m", "E"});
  v("mechanics.stop_damping_n_s_m", m.stop_damping_n_s_m, ParamInfo{0.0, 1.0e8, "N s/m", "E"});
  v("mechanics.initial_position_m", m.initial_position_m, ParamInfo{-1.0, 1.0, "m", "E"});
  // load
  auto& l = p.load;
  v("load.aero_enabled", l.aero_enabled, ParamInfo{0, 1, "-", "E"});
  v("load.surface_area_m2", l.surface_area_m2, ParamInfo{0.0, 100.0, "m^2", "E"});
  v("load.surface_chord_m", l.surface_chord_m, ParamInfo{0.0, 20.0, "m", "E"});
  v("load.horn_radius_m", l.horn_radius_m, ParamInfo{0.005, 2.0, "m", "E"});
  v("load.ch0", l.ch0, ParamInfo{-1.0, 1.0, "-", "E"});
  v("load.ch_alpha_1_rad", l.ch_alpha_1_rad, ParamInfo{-5.0, 5.0, "1/rad", "E"});
  v("load.ch_delta_1_rad", l.ch_delta_1_rad, ParamInfo{-5.0, 5.0, "1/rad", "E"});
  v("load.alpha_rad", l.alpha_rad, ParamInfo{-0.5, 0.5, "rad", "E"});
  v("load.gusts_enabled", l.gusts_enabled, ParamInfo{0, 1, "-", "E"});
  v("load.wind_20ft_m_s", l.wind_20ft_m_s, ParamInfo{0.0, 50.0, "m/s", "S"});
  // controller
  auto& c = p.controller;
  v("controller.sample_period_s", c.sample_period_s, ParamInfo{1.0e-5, 0.02, "s", "E"});
  v("controller.kv_1_s", c.kv_1_s, ParamInfo{0.0, 200.0, "1/s", "E"});
  v("controller.design_velocity_gain_m_s_a", c.design_velocity_gain_m_s_a, ParamInfo{1.0e-3, 1.0e4, "m/(s A)", "D"});
  v("controller.current_limit_a", c.current_limit_a, ParamInfo{1.0e-4, 0.2, "A", "E"});
  v("controller.feedforward", c.feedforward, ParamInfo{0.0, 1.5, "-", "E"});
  // sensors
  auto& n = p.sensors;
  v("sensors.rod_lvdt.bandwidth_hz", n.rod_lvdt.bandwidth_hz, ParamInfo{1.0, 1.0e5, "Hz", "E"});
  v("sensors.rod_lvdt.damping", n.rod_lvdt.damping, ParamInfo{0.1, 2.0, "-", "E"});
  visit_channel(n.rod_lvdt.ch, v, "sensors.rod_lvdt.noise_sd_m", "sensors.rod_lvdt.range_min_m",
                "sensors.rod_lvdt.range_max_m", "sensors.rod_lvdt.adc_bits", -2.0, 2.0, "m");
  v("sensors.spool_lvdt.bandwidth_hz", n.spool_lvdt.bandwidth_hz, ParamInfo{1.0, 1.0e5, "Hz", "E"});
  v("sensors.spool_lvdt.damping", n.spool_lvdt.damping, ParamInfo{0.1, 2.0, "-", "E"});
  visit_channel(n.spool_lvdt.ch, v, "sensors.spool_lvdt.noise_sd_m", "sensors.spool_lvdt.range_min_m",
                "sensors.spool_lvdt.range_max_m", "sensors.spool_lvdt.adc_bits", -0.01, 0.01, "m");
  visit_channel(n.dp, v, "sensors.dp.noise_sd_pa", "sensors.dp.range_min_pa", "sensors.dp.range_max_pa",
                "sensors.dp.adc_bits", -1.0e8, 1.0e8, "Pa");
  visit_channel(n.chamber_pressure, v, "sensors.chamber_pressure.noise_sd_pa",
                "sensors.chamber_pressure.range_min_pa", "sensors.chamber_pressure.range_max_pa",
                "sensors.chamber_pressure.adc_bits", -1.0e6, 1.0e8, "Pa");
  v("sensors.chamber_pressures_fitted", n.chamber_pressures_fitted, ParamInfo{0, 1, "-", "E"});
  visit_channel(n.current, v, "sensors.current.noise_sd_a", "sensors.current.range_min_a",
                "sensors.current.range_max_a", "sensors.current.adc_bits", -1.0, 1.0, "A");
  visit_channel(n.oil_temp, v, "sensors.oil_temp.noise_sd_k", "sensors.oil_temp.range_min_k",
                "sensors.oil_temp.range_max_k", "sensors.oil_temp.adc_bits", 150.0, 500.0, "K");
  visit_channel(n.supply, v, "sensors.supply.noise_sd_pa", "sensors.supply.range_min_pa",
                "sensors.supply.range_max_pa", "sensors.supply.adc_bits", -1.0e6, 1.0e8, "Pa");
  // integrator
  auto& g = p.integrator;
  v("integrator.rel_tol", g.rel_tol, ParamInfo{1.0e-10, 1.0e-2, "-", "E"});
  v("integrator.abs_tol_fraction", g.abs_tol_fraction, ParamInfo{1.0e-12, 1.0e-2, "-", "E"});
  v("integrator.max_order", g.max_order, ParamInfo{1, 5, "-", "E"});
  v("integrator.max_steps_per_sample", g.max_steps_per_sample, ParamInfo{1, 1000000, "-", "E"});
  v("integrator.max_step_s", g.max_step_s, ParamInfo{0.0, kInf, "s", "E"});
  v("integrator.analytic_jacobian", g.analytic_jacobian, ParamInfo{0, 1, "-", "E"});
  v("integrator.stability_limit_detection", g.stability_limit_detection, ParamInfo{0, 1, "-", "E"});
  v("integrator.lsetup_gamma_tolerance", g.lsetup_gamma_tolerance, ParamInfo{0.01, 0.9, "-", "E"});
  E lin_sol{g.linear_solver, kLinearSolverNames, 2};
  v("integrator.linear_solver", lin_sol, ParamInfo{0, 1, "-", "E"});
}

}  // namespace detail

template <class V>
void visit_params(EhsaParams& p, V&& v) {
  detail::visit_params_impl(p, v);
}
template <class V>
void visit_params(const EhsaParams& p, V&& v) {
  detail::visit_params_impl(p, v);
}

// Throws ParameterError naming the first offending path, its value and the violated limit:
// NaN/Inf, outside [min, max], enum index out of range, and the cross-field rules (range_min <
// range_max, flapper gap vs stroke ...). Never clamps.
void validate(const EhsaParams& p);

// ParameterProfile (progressive degradation through this table): see degradation.hpp.

}  // namespace ehsa::plant
