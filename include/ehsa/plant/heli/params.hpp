#pragma once
// Parameters of seed 001's helicopter hydraulic system (HELICOPTER.md 1.4: every value with its
// [S]/[R]/[E]/[D] tag and reasoning there): two identical systems HS01/HS02 (pump, PCM with
// check valve, HP filter, relief valve, LP filter with bypass, spring reservoir, thermal lump),
// lines, three MRA tandem actuators and one TRA, the swash plate, rotor loads and vibration,
// the position loops and the sensors. The component structs are those of components/; their
// defaults are the reference values, except where this system differs (fluid 83282, friction
// per seal) and the member initialisers below say so.
//
// visit_params() is the one field table of HeliParams (as ehsa/params.hpp's is of EhsaParams):
// validation, YAML loading (config/heli_reference.yaml) and overrides walk it. The fluid,
// servo-valve and friction groups are visited under the same keys as the EHSA's
// (param_groups.hpp).
#include <array>
#include <cstddef>
#include <vector>

#include "ehsa/plant/components/component_params.hpp"
#include "ehsa/plant/components/debris.hpp"
#include "ehsa/plant/components/filter.hpp"
#include "ehsa/plant/components/line.hpp"
#include "ehsa/plant/components/pcm_valves.hpp"
#include "ehsa/plant/components/pump.hpp"
#include "ehsa/plant/components/reservoir_thermal.hpp"
#include "ehsa/plant/components/rotor_loads.hpp"
#include "ehsa/plant/components/swash_plate.hpp"
#include "ehsa/plant/components/tandem.hpp"
#include "ehsa/plant/degradation.hpp"
#include "ehsa/plant/integrator.hpp"
#include "ehsa/plant/param_groups.hpp"
#include "ehsa/plant/param_table.hpp"

namespace ehsa::plant {

// One tandem actuator type (MRA or TRA): per-chamber geometry, masses and the two joints.
struct TandemGeometryParams {
  double area_m2 = 20e-4;                 ///< per chamber, A1 = A2 = A3 = A4 (through rod) [E]
  double dead_volume_m3 = 30e-6;          ///< per chamber [E]
  double stroke_m = 0.10;                 ///< full stroke, +/- 50 mm [E]
  double rod_mass_kg = 6.0;               ///< [E]
  double sleeve_mass_kg = 12.0;           ///< [E]
  double joint_stiffness_n_m = 1.0e8;     ///< sleeve to airframe, k_h [E]
  double joint_damping_n_s_m = 3.0e3;     ///< c_h [E]
  double rod_end_stiffness_n_m = 2.0e8;   ///< [E]
  double rod_end_damping_n_s_m = 3.0e3;   ///< [E]
  double stop_stiffness_n_m = 1.0e9;      ///< end stops [E]
  double stop_damping_n_s_m = 1.0e5;      ///< [E]
};
inline TandemGeometryParams reference_tra_geometry() {
  TandemGeometryParams g;
  g.area_m2 = 10e-4;
  g.dead_volume_m3 = 20e-6;
  g.stroke_m = 0.08;
  g.rod_mass_kg = 3.0;
  g.sleeve_mass_kg = 6.0;
  g.rod_end_stiffness_n_m = 1.0e8;
  return g;
}

// The TRA's load: tail-rotor pitch linkage mass on a spring, with a steady load [E].
struct TailLinkageParams {
  double mass_kg = 30.0;
  double stiffness_n_m = 2.0e6;
  double damping_n_s_m = 2.0e3;
  double steady_force_n = 3.0e3;
};

enum SwashLayout : int { kSwashForeAftLateral = 0, kSwash120 = 1 };
inline constexpr const char* kSwashLayoutNames[] = {"fore-aft-lateral", "h3-120"};

struct HeliSwashParams {
  int layout = kSwashForeAftLateral;      ///< [E] UH-60 practice; h3-120 ArduPilot's H3_120
  double radius_m = 0.25;                 ///< [E]
  double mass_kg = 25.0;                  ///< [E]
  double inertia_kg_m2 = 0.78125;         ///< M R^2 / 2 [D]
  double damping_n_s_m = 2.0e3;           ///< [E]
};

struct DebrisParams {
  CaptureCurve hp{5e-6, 200.0, 3.0, false};    ///< 5 um absolute, beta_5 >= 200 [E]
  CaptureCurve lp{15e-6, 75.0, 3.0, false};    ///< 15 um, beta_15 >= 75 [E]
  SizeDistribution seal{12e-6, 0.6};           ///< seal debris, volume median [E]
  SizeDistribution pump{6e-6, 0.6};            ///< pump debris [E]
  double pump_wear_coef_m3_n_m = 3.0e-17;      ///< K/H of the slipper/valve-plate pairs [E] HELICOPTER.md 3.4
  double pump_contact_force_n = 900.0;         ///< net slipper force, 9 x 100 N [E]
  double pump_leak_wear_fraction = 1.0e-3;     ///< leak-path depth per worn volume: delta = f V / A_vp [E]
  double valve_plate_area_m2 = 1.0e-3;         ///< A_vp, 10 cm^2 [E]
};

// The slow-state condition of the plant (HELICOPTER.md 2.3, 3): per system the oil temperature,
// the HP and LP clogging ratios and the pump's leak-path wear depth; per actuator the worn
// volume of each internal seal and the null bias of each valve. HeliPlant starts from it and
// holds it while its slow states are not advanced, so a profile on one of these fields is a
// degradation or temperature ramp (seed 000's "degradations are simulated by modifying those
// parameters"). When the plant advances its slow states, the evolved wear, deposits and
// clogging add to these values and the temperature is the thermal lump's, started here.
struct HeliSystemCondition {
  double oil_temp_k = 313.15;        ///< 40 C [E] HELICOPTER.md 1.4 reference
  double hp_clogging = 0.0;          ///< clean element (-)
  double lp_clogging = 0.0;          ///< (-)
  double pump_wear_depth_m = 0.0;    ///< leak-path depth added by wear (m), 3.4
};
struct HeliActuatorCondition {
  double piston_a_worn_m3 = 0.0;     ///< piston seal of chambers 1-2 (HS01), eq. (11)
  double gland_worn_m3 = 0.0;        ///< gland seal between the halves
  double piston_b_worn_m3 = 0.0;     ///< piston seal of chambers 3-4 (HS02)
  double null_bias_a_a = 0.0;        ///< valve a null bias (A)
  double null_bias_b_a = 0.0;        ///< valve b
};
struct HeliConditionParams {
  std::array<HeliSystemCondition, 2> system{};      ///< HS01, HS02
  std::array<HeliActuatorCondition, 4> actuator{};  ///< MRA1, MRA2, MRA3, TRA
};

// What the four position loops close on: the demodulated rod LVDT reading of the last sample
// (noise, ADC, demodulation low-pass; a real FCC) or the true stroke (checks that need the
// noise-free loop).
enum LoopFeedback : int { kLoopSensed = 0, kLoopTrueStroke = 1 };
inline constexpr const char* kLoopFeedbackNames[] = {"rod-lvdt", "true-stroke"};

struct HeliControllerParams {
  double sample_period_s = 1.0e-3;             ///< loops, sensors, plant step [E]
  double kv_1_s = 25.0;                        ///< [E] PHYSICS.md
  double design_velocity_gain_m_s_a = 19.4;    ///< 0.194 m/s at 10 mA per half on 20 cm^2 [D]
  double current_limit_a = 0.010;              ///< [E]
  double equalisation_a_pa = 3.0e-10;          ///< K_eq, 0.03 mA per bar [E]: HELICOPTER.md's 1e-9 makes the TRA's equalisation loop a 20 MPa limit cycle
  double null_bias_spread_a = 1.0e-4;          ///< +/- 1 % of rated per valve, drawn [E]
  int loop_feedback = kLoopSensed;             ///< LoopFeedback [E]: a real FCC closes on its LVDTs
};

struct HeliSensorParams {
  LvdtParams rod_lvdt{300.0, 0.7, {1.0e-5, -0.06, 0.06, 14}};        ///< [E]
  LvdtParams spool_lvdt{500.0, 0.7, {5.0e-7, -6.0e-4, 6.0e-4, 14}};  ///< [E]
  ChannelParams chamber_pressure{2.0e4, 0.0, 35.0e6, 14};            ///< [E]
  ChannelParams chamber_dp{1.0e4, -25.0e6, 25.0e6, 14};              ///< solution 01 [S sec. 6.3]
  ChannelParams current{2.0e-5, -0.02, 0.02, 12};                    ///< [E]
  ChannelParams supply{5.0e4, 0.0, 35.0e6, 12};                      ///< transducer 8 [S sec. 2]
  ChannelParams filter_dp{1.0e3, 0.0, 1.0e6, 14};                    ///< 0-10 bar, 61 Pa LSB [E] finding 7
  ChannelParams orifice_dp{2.0e2, 0.0, 2.0e5, 14};                   ///< virtual flow sensor dP [E]
  ChannelParams oil_temp{0.2, 200.0, 450.0, 12};                     ///< tank sensor 9 [E]
  double flow_orifice_cd_area_m2 = 3.28e-5;    ///< calibrated orifice, 1 bar at 30 l/min [D]
};

struct HeliParams {
  FluidParams fluid = [] {
    FluidParams f;
    f.type = kFluidMil83282;  // HELICOPTER.md 7: the helicopter default
    return f;
  }();
  // The EHSA reference valve (component_params.hpp), but critical-centre lands at 5 um radial
  // clearance: the null leakage of the first assembly's tests and its ~0.4 l/min tare per
  // valve (PHYSICS.md 0.3-0.7 l/min). The EHSA's 4 um overlap at 6 um is tuned for its own
  // frictionless stability criterion (tests/plant/test_ehsa_stability.cpp).
  ServoValveParams servovalve = [] {
    ServoValveParams s;
    s.radial_clearance_m = 5.0e-6;
    s.underlap_m = 0.0;
    return s;
  }();
  FrictionParams friction = [] {  // per seal (HELICOPTER.md 1.4: F0 150 N, 2.5 N/bar)
    FrictionParams f;
    f.seal_breakaway_n = 150.0;
    f.viscous_n_s_m = 600.0;  // per seal: 3000 N s/m over five
    return f;
  }();
  PumpParams pump;
  PoppetValveParams check_valve = reference_check_valve();
  PoppetValveParams relief_valve = reference_relief_valve();
  FilterParams hp_filter;
  FilterParams lp_filter = [] {
    FilterParams f;
    f.clean_dp_pa = 0.3e5;        // [E] coarser element
    f.media_area_m2 = 0.06;       // [E]
    f.capacity_m3 = 5.0e-6;       // [E] > 1000 FH
    f.particle_diameter_m = 2.0e-5;
    f.indicator_trip_pa = 6.2e5;  // 90 psid, below the 100 psid bypass [E]
    return f;
  }();
  PoppetValveParams lp_bypass = reference_lp_bypass();
  ReservoirParams reservoir;
  ThermalParams thermal;
  LineParams mra_line{5.0, 0.0102, 1.6};   ///< pressure and return each [E]; K: 2 bends + 1 tee
  LineParams tra_line{12.0, 0.0077, 2.2};  ///< [E]; 4 bends + 1 tee
  TandemGeometryParams mra;
  TandemGeometryParams tra = reference_tra_geometry();
  SealParams piston_seal = reference_piston_seal();
  SealParams gland_seal = reference_rod_seal();
  TailLinkageParams tail_linkage;
  HeliSwashParams swash;
  RotorLoadParams rotor;
  DebrisParams debris;
  HeliControllerParams controller;
  HeliSensorParams sensors;
  IntegratorParams integrator;
  HeliConditionParams condition;
};

namespace detail {

template <class PV, class V>
void visit_poppet(PV& q, V& v, const char* const* keys) {
  v(keys[0], q.crack_pressure_pa, ParamInfo{0.0, 5.0e7, "Pa", "E"});
  v(keys[1], q.full_open_pressure_pa, ParamInfo{0.0, 6.0e7, "Pa", "E"});
  v(keys[2], q.seat_area_m2, ParamInfo{1.0e-7, 1.0e-2, "m^2", "E"});
  v(keys[3], q.max_lift_m, ParamInfo{1.0e-5, 0.02, "m", "E"});
  v(keys[4], q.area_gradient_m, ParamInfo{1.0e-4, 1.0, "m", "E"});
  v(keys[5], q.cd, ParamInfo{0.1, 1.0, "-", "R"});
  v(keys[6], q.poppet_mass_kg, ParamInfo{1.0e-4, 1.0, "kg", "E"});
  v(keys[7], q.damping_n_s_m, ParamInfo{0.0, 1.0e4, "N s/m", "E"});
  v(keys[8], q.lift_width_m, ParamInfo{1.0e-9, 1.0e-3, "m", "E"});
  v(keys[9], q.transition_pa, ParamInfo{1.0, 1.0e6, "Pa", "E"});
}
#define EHSA_POPPET_KEYS(g)                                                                       \
  {g ".crack_pressure_pa", g ".full_open_pressure_pa", g ".seat_area_m2", g ".max_lift_m",        \
   g ".area_gradient_m", g ".cd", g ".poppet_mass_kg", g ".damping_n_s_m", g ".lift_width_m",     \
   g ".transition_pa"}

template <class FP, class V>
void visit_filter(FP& f, V& v, const char* const* k) {
  v(k[0], f.clean_dp_pa, ParamInfo{1.0e2, 1.0e6, "Pa", "E"});
  v(k[1], f.clean_ref_flow_m3_s, ParamInfo{1.0e-6, 1.0e-2, "m^3/s", "E"});
  v(k[2], f.clean_ref_viscosity_pa_s, ParamInfo{1.0e-4, 1.0, "Pa s", "D"});
  v(k[3], f.clean_ref_density_kg_m3, ParamInfo{500.0, 1200.0, "kg/m^3", "D"});
  v(k[4], f.clean_laminar_fraction, ParamInfo{0.0, 1.0, "-", "E"});
  v(k[5], f.media_area_m2, ParamInfo{1.0e-4, 1.0, "m^2", "E"});
  v(k[6], f.capacity_m3, ParamInfo{1.0e-9, 1.0e-3, "m^3", "D"});
  v(k[7], f.packing, ParamInfo{0.3, 0.75, "-", "R"});
  v(k[8], f.particle_diameter_m, ParamInfo{1.0e-7, 1.0e-3, "m", "E"});
  v(k[9], f.sphericity, ParamInfo{0.1, 1.0, "-", "E"});
  v(k[10], f.open_area_exponent, ParamInfo{0.0, 4.0, "-", "E"});
  v(k[11], f.indicator_trip_pa, ParamInfo{1.0e4, 5.0e6, "Pa", "S"});
  v(k[12], f.lockout_temp_k, ParamInfo{200.0, 400.0, "K", "E"});
}
#define EHSA_FILTER_KEYS(g)                                                                       \
  {g ".clean_dp_pa", g ".clean_ref_flow_m3_s", g ".clean_ref_viscosity_pa_s",                     \
   g ".clean_ref_density_kg_m3", g ".clean_laminar_fraction", g ".media_area_m2",                 \
   g ".capacity_m3", g ".packing", g ".particle_diameter_m", g ".sphericity",                     \
   g ".open_area_exponent", g ".indicator_trip_pa", g ".lockout_temp_k"}

template <class L, class V>
void visit_line(L& l, V& v, const char* const* k) {
  v(k[0], l.length_m, ParamInfo{0.1, 100.0, "m", "E"});
  v(k[1], l.diameter_m, ParamInfo{1.0e-3, 0.1, "m", "E"});
  v(k[2], l.local_loss_k, ParamInfo{0.0, 100.0, "-", "R"});
}
#define EHSA_LINE_KEYS(g) {g ".length_m", g ".diameter_m", g ".local_loss_k"}

template <class G, class V>
void visit_tandem(G& g, V& v, const char* const* k) {
  v(k[0], g.area_m2, ParamInfo{1.0e-5, 0.1, "m^2", "E"});
  v(k[1], g.dead_volume_m3, ParamInfo{1.0e-7, 1.0e-2, "m^3", "E"});
  v(k[2], g.stroke_m, ParamInfo{1.0e-3, 2.0, "m", "E"});
  v(k[3], g.rod_mass_kg, ParamInfo{0.01, 1.0e3, "kg", "E"});
  v(k[4], g.sleeve_mass_kg, ParamInfo{0.01, 1.0e3, "kg", "E"});
  v(k[5], g.joint_stiffness_n_m, ParamInfo{1.0e5, 1.0e13, "N/m", "E"});
  v(k[6], g.joint_damping_n_s_m, ParamInfo{0.0, 1.0e8, "N s/m", "E"});
  v(k[7], g.rod_end_stiffness_n_m, ParamInfo{1.0e5, 1.0e13, "N/m", "E"});
  v(k[8], g.rod_end_damping_n_s_m, ParamInfo{0.0, 1.0e8, "N s/m", "E"});
  v(k[9], g.stop_stiffness_n_m, ParamInfo{1.0e5, 1.0e12, "N/m", "E"});
  v(k[10], g.stop_damping_n_s_m, ParamInfo{0.0, 1.0e8, "N s/m", "E"});
}
#define EHSA_TANDEM_KEYS(g)                                                                       \
  {g ".area_m2", g ".dead_volume_m3", g ".stroke_m", g ".rod_mass_kg", g ".sleeve_mass_kg",       \
   g ".joint_stiffness_n_m", g ".joint_damping_n_s_m", g ".rod_end_stiffness_n_m",                \
   g ".rod_end_damping_n_s_m", g ".stop_stiffness_n_m", g ".stop_damping_n_s_m"}

template <class S, class V>
void visit_seal(S& s, V& v, const char* const* k) {
  v(k[0], s.diameter_m, ParamInfo{1.0e-3, 0.5, "m", "E"});
  v(k[1], s.width_m, ParamInfo{1.0e-4, 0.05, "m", "E"});
  v(k[2], s.healthy_k_m3_s_pa, ParamInfo{0.0, 1.0e-10, "m^3/(s Pa)", "E"});
  v(k[3], s.wear_coef_m3_n_m, ParamInfo{0.0, 1.0e-12, "m^3/(N m)", "E"});
  v(k[4], s.contact_p0_pa, ParamInfo{0.0, 1.0e8, "Pa", "E"});
  v(k[5], s.contact_kappa, ParamInfo{0.0, 2.0, "-", "E"});
}
#define EHSA_SEAL_KEYS(g)                                                                         \
  {g ".diameter_m", g ".width_m", g ".healthy_k_m3_s_pa", g ".wear_coef_m3_n_m",                  \
   g ".contact_p0_pa", g ".contact_kappa"}

template <class CC, class V>
void visit_capture(CC& c, V& v, const char* const* k) {
  v(k[0], c.rated_size_m, ParamInfo{1.0e-7, 1.0e-3, "m", "E"});
  v(k[1], c.rated_beta, ParamInfo{1.0, 1.0e9, "-", "E"});
  v(k[2], c.exponent, ParamInfo{0.0, 20.0, "-", "E"});
  v(k[3], c.sharp, ParamInfo{0, 1, "-", "E"});
}
#define EHSA_CAPTURE_KEYS(g) {g ".rated_size_m", g ".rated_beta", g ".exponent", g ".sharp_cut"}

template <class SD, class V>
void visit_sizes(SD& s, V& v, const char* const* k) {
  v(k[0], s.median_m, ParamInfo{1.0e-7, 1.0e-3, "m", "E"});
  v(k[1], s.sigma_ln, ParamInfo{0.01, 3.0, "-", "E"});
}
#define EHSA_SIZE_KEYS(g) {g ".median_m", g ".sigma_ln"}

template <class P, class V>
void visit_heli_params_impl(P& p, V& v) {
  using E = typename EnumOf<P>::type;
  visit_fluid(p.fluid, v);
  visit_servovalve(p.servovalve, v);
  visit_friction(p.friction, v);
  // pump
  auto& q = p.pump;
  v("pump.piston_count", q.piston_count, ParamInfo{3, 15, "-", "S"});
  v("pump.piston_diameter_m", q.piston_diameter_m, ParamInfo{1.0e-3, 0.05, "m", "E"});
  v("pump.pitch_radius_m", q.pitch_radius_m, ParamInfo{5.0e-3, 0.2, "m", "E"});
  v("pump.max_angle_rad", q.max_angle_rad, ParamInfo{0.05, 0.4, "rad", "E"});
  v("pump.shaft_speed_rad_s", q.shaft_speed_rad_s, ParamInfo{10.0, 2000.0, "rad/s", "E"});
  v("pump.leakage_ref_m3_s_pa", q.leakage_ref_m3_s_pa, ParamInfo{0.0, 1.0e-10, "m^3/(s Pa)", "E"});
  v("pump.wear_gap_ref_m", q.wear_gap_ref_m, ParamInfo{1.0e-7, 1.0e-4, "m", "E"});
  v("pump.crack_pressure_pa", q.crack_pressure_pa, ParamInfo{1.0e6, 5.0e7, "Pa", "S"});
  v("pump.deadhead_pressure_pa", q.deadhead_pressure_pa, ParamInfo{1.0e6, 5.0e7, "Pa", "S"});
  v("pump.control_area_m2", q.control_area_m2, ParamInfo{1.0e-6, 1.0e-2, "m^2", "E"});
  v("pump.control_arm_m", q.control_arm_m, ParamInfo{1.0e-3, 0.2, "m", "E"});
  v("pump.control_volume_m3", q.control_volume_m3, ParamInfo{1.0e-8, 1.0e-3, "m^3", "E"});
  v("pump.yoke_inertia_kg_m2", q.yoke_inertia_kg_m2, ParamInfo{1.0e-7, 1.0, "kg m^2", "E"});
  v("pump.yoke_stiffness_n_m_rad", q.yoke_stiffness_n_m_rad, ParamInfo{1.0, 1.0e6, "N m/rad", "E"});
  v("pump.yoke_damping_n_m_s_rad", q.yoke_damping_n_m_s_rad, ParamInfo{0.0, 1.0e3, "N m s/rad", "E"});
  v("pump.yoke_preload_n_m", q.yoke_preload_n_m, ParamInfo{0.0, 1.0e3, "N m", "E"});
  v("pump.stop_stiffness_n_m_rad", q.stop_stiffness_n_m_rad, ParamInfo{1.0e2, 1.0e9, "N m/rad", "E"});
  v("pump.stop_damping_n_m_s_rad", q.stop_damping_n_m_s_rad, ParamInfo{0.0, 1.0e4, "N m s/rad", "E"});
  v("pump.stop_width_rad", q.stop_width_rad, ParamInfo{1.0e-9, 1.0e-3, "rad", "E"});
  v("pump.spool_area_gradient_m", q.spool_area_gradient_m, ParamInfo{1.0e-4, 1.0, "m", "E"});
  v("pump.spool_max_opening_m", q.spool_max_opening_m, ParamInfo{1.0e-6, 1.0e-2, "m", "E"});
  v("pump.spool_bleed_m", q.spool_bleed_m, ParamInfo{1.0e-8, 1.0e-3, "m", "E"});
  v("pump.spool_cd", q.spool_cd, ParamInfo{0.1, 1.0, "-", "R"});
  v("pump.spool_clamp_width", q.spool_clamp_width, ParamInfo{1.0e-6, 0.1, "-", "E"});
  v("pump.orifice_transition_pa", q.orifice_transition_pa, ParamInfo{1.0, 1.0e6, "Pa", "E"});
  // PCM valves and filters
  static constexpr const char* kCheck[] = EHSA_POPPET_KEYS("check_valve");
  static constexpr const char* kRelief[] = EHSA_POPPET_KEYS("relief_valve");
  static constexpr const char* kBypass[] = EHSA_POPPET_KEYS("lp_bypass");
  static constexpr const char* kHpf[] = EHSA_FILTER_KEYS("hp_filter");
  static constexpr const char* kLpf[] = EHSA_FILTER_KEYS("lp_filter");
  visit_poppet(p.check_valve, v, kCheck);
  visit_poppet(p.relief_valve, v, kRelief);
  visit_filter(p.hp_filter, v, kHpf);
  visit_filter(p.lp_filter, v, kLpf);
  visit_poppet(p.lp_bypass, v, kBypass);
  // reservoir, thermal
  auto& r = p.reservoir;
  v("reservoir.nominal_pressure_pa", r.nominal_pressure_pa, ParamInfo{1.0e5, 2.0e6, "Pa", "E"});
  v("reservoir.nominal_volume_m3", r.nominal_volume_m3, ParamInfo{1.0e-4, 0.05, "m^3", "E"});
  v("reservoir.piston_area_m2", r.piston_area_m2, ParamInfo{1.0e-4, 0.1, "m^2", "E"});
  v("reservoir.spring_n_m", r.spring_n_m, ParamInfo{0.0, 1.0e7, "N/m", "E"});
  v("reservoir.full_volume_m3", r.full_volume_m3, ParamInfo{1.0e-4, 0.05, "m^3", "E"});
  v("reservoir.low_volume_m3", r.low_volume_m3, ParamInfo{1.0e-5, 0.05, "m^3", "E"});
  v("reservoir.empty_volume_m3", r.empty_volume_m3, ParamInfo{0.0, 0.05, "m^3", "E"});
  v("thermal.capacity_j_k", p.thermal.capacity_j_k, ParamInfo{1.0e2, 1.0e7, "J/K", "E"});
  v("thermal.exchanger_ua_w_k", p.thermal.exchanger_ua_w_k, ParamInfo{0.1, 1.0e5, "W/K", "E"});
  v("thermal.fluid_specific_heat_j_kg_k", p.thermal.fluid_specific_heat_j_kg_k, ParamInfo{500.0, 5000.0, "J/(kg K)", "R"});
  // lines and actuators
  static constexpr const char* kMraLine[] = EHSA_LINE_KEYS("mra_line");
  static constexpr const char* kTraLine[] = EHSA_LINE_KEYS("tra_line");
  static constexpr const char* kMra[] = EHSA_TANDEM_KEYS("mra");
  static constexpr const char* kTra[] = EHSA_TANDEM_KEYS("tra");
  static constexpr const char* kPiston[] = EHSA_SEAL_KEYS("piston_seal");
  static constexpr const char* kGland[] = EHSA_SEAL_KEYS("gland_seal");
  visit_line(p.mra_line, v, kMraLine);
  visit_line(p.tra_line, v, kTraLine);
  visit_tandem(p.mra, v, kMra);
  visit_tandem(p.tra, v, kTra);
  visit_seal(p.piston_seal, v, kPiston);
  visit_seal(p.gland_seal, v, kGland);
  auto& t = p.tail_linkage;
  v("tail_linkage.mass_kg", t.mass_kg, ParamInfo{0.1, 1.0e3, "kg", "E"});
  v("tail_linkage.stiffness_n_m", t.stiffness_n_m, ParamInfo{0.0, 1.0e9, "N/m", "E"});
  v("tail_linkage.damping_n_s_m", t.damping_n_s_m, ParamInfo{0.0, 1.0e7, "N s/m", "E"});
  v("tail_linkage.steady_force_n", t.steady_force_n, ParamInfo{-1.0e5, 1.0e5, "N", "E"});
  // swash plate and rotor
  auto& w = p.swash;
  E layout{w.layout, kSwashLayoutNames, 2};
  v("swash.layout", layout, ParamInfo{0, 1, "-", "E"});
  v("swash.radius_m", w.radius_m, ParamInfo{0.02, 2.0, "m", "E"});
  v("swash.mass_kg", w.mass_kg, ParamInfo{0.1, 1.0e3, "kg", "E"});
  v("swash.inertia_kg_m2", w.inertia_kg_m2, ParamInfo{1.0e-3, 1.0e3, "kg m^2", "D"});
  v("swash.damping_n_s_m", w.damping_n_s_m, ParamInfo{0.0, 1.0e7, "N s/m", "E"});
  auto& o = p.rotor;
  v("rotor.blade_count", o.blade_count, ParamInfo{2, 8, "-", "E"});
  v("rotor.rotor_speed_hz", o.rotor_speed_hz, ParamInfo{1.0, 30.0, "Hz", "E"});
  v("rotor.steady_force_n", o.steady_force_n, ParamInfo{-1.0e6, 1.0e6, "N", "E"});
  v("rotor.heave_gain_n_m", o.heave_gain_n_m, ParamInfo{0.0, 1.0e9, "N/m", "E"});
  v("rotor.tilt_gain_n_m_rad", o.tilt_gain_n_m_rad, ParamInfo{0.0, 1.0e8, "N m/rad", "E"});
  v("rotor.oscillatory_force_n", o.oscillatory_force_n, ParamInfo{0.0, 1.0e6, "N", "E"});
  v("rotor.modulation_cv", o.modulation_cv, ParamInfo{0.0, 1.0, "-", "E"});
  v("rotor.modulation_time_s", o.modulation_time_s, ParamInfo{1.0e-3, 1.0e3, "s", "E"});
  v("rotor.vibration_amplitude_m", o.vibration_amplitude_m, ParamInfo{0.0, 0.01, "m", "E"});
  v("rotor.broadband_sd_m", o.broadband_sd_m, ParamInfo{0.0, 0.01, "m", "E"});
  v("rotor.broadband_time_s", o.broadband_time_s, ParamInfo{1.0e-4, 10.0, "s", "E"});
  // debris
  auto& d = p.debris;
  static constexpr const char* kCapHp[] = EHSA_CAPTURE_KEYS("debris.hp_capture");
  static constexpr const char* kCapLp[] = EHSA_CAPTURE_KEYS("debris.lp_capture");
  static constexpr const char* kSeal[] = EHSA_SIZE_KEYS("debris.seal_sizes");
  static constexpr const char* kPumpSz[] = EHSA_SIZE_KEYS("debris.pump_sizes");
  visit_capture(d.hp, v, kCapHp);
  visit_capture(d.lp, v, kCapLp);
  visit_sizes(d.seal, v, kSeal);
  visit_sizes(d.pump, v, kPumpSz);
  v("debris.pump_wear_coef_m3_n_m", d.pump_wear_coef_m3_n_m, ParamInfo{0.0, 1.0e-12, "m^3/(N m)", "E"});
  v("debris.pump_contact_force_n", d.pump_contact_force_n, ParamInfo{0.0, 1.0e5, "N", "E"});
  v("debris.pump_leak_wear_fraction", d.pump_leak_wear_fraction, ParamInfo{0.0, 1.0, "-", "E"});
  v("debris.valve_plate_area_m2", d.valve_plate_area_m2, ParamInfo{1.0e-5, 0.1, "m^2", "E"});
  // controller
  auto& c = p.controller;
  v("controller.sample_period_s", c.sample_period_s, ParamInfo{1.0e-5, 0.02, "s", "E"});
  v("controller.kv_1_s", c.kv_1_s, ParamInfo{0.0, 200.0, "1/s", "E"});
  v("controller.design_velocity_gain_m_s_a", c.design_velocity_gain_m_s_a, ParamInfo{1.0e-3, 1.0e4, "m/(s A)", "D"});
  v("controller.current_limit_a", c.current_limit_a, ParamInfo{1.0e-4, 0.2, "A", "E"});
  v("controller.equalisation_a_pa", c.equalisation_a_pa, ParamInfo{0.0, 1.0e-6, "A/Pa", "E"});
  v("controller.null_bias_spread_a", c.null_bias_spread_a, ParamInfo{0.0, 0.01, "A", "E"});
  E feedback{c.loop_feedback, kLoopFeedbackNames, 2};
  v("controller.loop_feedback", feedback, ParamInfo{0, 1, "-", "E"});
  // sensors
  auto& n = p.sensors;
  visit_lvdts(n, v);
  visit_channel(n.chamber_pressure, v, "sensors.chamber_pressure.noise_sd_pa",
                "sensors.chamber_pressure.range_min_pa", "sensors.chamber_pressure.range_max_pa",
                "sensors.chamber_pressure.adc_bits", -1.0e6, 1.0e8, "Pa");
  visit_channel(n.chamber_dp, v, "sensors.chamber_dp.noise_sd_pa", "sensors.chamber_dp.range_min_pa",
                "sensors.chamber_dp.range_max_pa", "sensors.chamber_dp.adc_bits", -1.0e8, 1.0e8, "Pa");
  visit_channel(n.current, v, "sensors.current.noise_sd_a", "sensors.current.range_min_a",
                "sensors.current.range_max_a", "sensors.current.adc_bits", -1.0, 1.0, "A");
  visit_channel(n.supply, v, "sensors.supply.noise_sd_pa", "sensors.supply.range_min_pa",
                "sensors.supply.range_max_pa", "sensors.supply.adc_bits", -1.0e6, 1.0e8, "Pa");
  visit_channel(n.filter_dp, v, "sensors.filter_dp.noise_sd_pa", "sensors.filter_dp.range_min_pa",
                "sensors.filter_dp.range_max_pa", "sensors.filter_dp.adc_bits", -1.0e6, 1.0e7, "Pa");
  visit_channel(n.orifice_dp, v, "sensors.orifice_dp.noise_sd_pa", "sensors.orifice_dp.range_min_pa",
                "sensors.orifice_dp.range_max_pa", "sensors.orifice_dp.adc_bits", -1.0e6, 1.0e7, "Pa");
  visit_channel(n.oil_temp, v, "sensors.oil_temp.noise_sd_k", "sensors.oil_temp.range_min_k",
                "sensors.oil_temp.range_max_k", "sensors.oil_temp.adc_bits", 150.0, 500.0, "K");
  v("sensors.flow_orifice_cd_area_m2", n.flow_orifice_cd_area_m2, ParamInfo{1.0e-7, 1.0e-2, "m^2", "D"});
  // integrator
  auto& g = p.integrator;
  visit_integrator_tolerances(g, v);
  // condition (profile targets)
  static constexpr const char* kSys[2][4] = {
      {"condition.hs1.oil_temp_k", "condition.hs1.hp_clogging", "condition.hs1.lp_clogging", "condition.hs1.pump_wear_depth_m"},
      {"condition.hs2.oil_temp_k", "condition.hs2.hp_clogging", "condition.hs2.lp_clogging", "condition.hs2.pump_wear_depth_m"}};
  for (std::size_t k = 0; k < 2; ++k) {
    auto& sc = p.condition.system[k];
    v(kSys[k][0], sc.oil_temp_k, ParamInfo{200.0, 450.0, "K", "E"});
    v(kSys[k][1], sc.hp_clogging, ParamInfo{0.0, 0.99, "-", "E"});
    v(kSys[k][2], sc.lp_clogging, ParamInfo{0.0, 0.99, "-", "E"});
    v(kSys[k][3], sc.pump_wear_depth_m, ParamInfo{0.0, 1.0e-4, "m", "E"});
  }
#define EHSA_ACT_KEYS(g)                                                                          \
  {"condition." g ".piston_a_worn_m3", "condition." g ".gland_worn_m3", "condition." g ".piston_b_worn_m3", \
   "condition." g ".null_bias_a_a", "condition." g ".null_bias_b_a"}
  static constexpr const char* kAct[4][5] = {EHSA_ACT_KEYS("mra1"), EHSA_ACT_KEYS("mra2"), EHSA_ACT_KEYS("mra3"),
                                             EHSA_ACT_KEYS("tra")};
#undef EHSA_ACT_KEYS
  for (std::size_t j = 0; j < 4; ++j) {
    auto& ac = p.condition.actuator[j];
    v(kAct[j][0], ac.piston_a_worn_m3, ParamInfo{0.0, 1.0e-7, "m^3", "E"});
    v(kAct[j][1], ac.gland_worn_m3, ParamInfo{0.0, 1.0e-7, "m^3", "E"});
    v(kAct[j][2], ac.piston_b_worn_m3, ParamInfo{0.0, 1.0e-7, "m^3", "E"});
    v(kAct[j][3], ac.null_bias_a_a, ParamInfo{-0.01, 0.01, "A", "E"});
    v(kAct[j][4], ac.null_bias_b_a, ParamInfo{-0.01, 0.01, "A", "E"});
  }
}

#undef EHSA_POPPET_KEYS
#undef EHSA_FILTER_KEYS
#undef EHSA_LINE_KEYS
#undef EHSA_TANDEM_KEYS
#undef EHSA_SEAL_KEYS
#undef EHSA_CAPTURE_KEYS
#undef EHSA_SIZE_KEYS

}  // namespace detail

template <class V>
void visit_params(HeliParams& p, V&& v) {
  detail::visit_heli_params_impl(p, v);
}
template <class V>
void visit_params(const HeliParams& p, V&& v) {
  detail::visit_heli_params_impl(p, v);
}

// Throws ParameterError naming the first offending path, its value and the violated limit:
// every field's range, then the cross-field rules (cracking below dead-head, relief above
// dead-head, check valve full opening above cracking, reservoir switch order, sensor ranges).
void validate(const HeliParams& p);
void validate_cross_fields(const HeliParams& p);

}  // namespace ehsa::plant
