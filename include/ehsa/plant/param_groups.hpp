#pragma once
// Field-table groups shared by the assemblies' visit_params (the EHSA's in ehsa/params.hpp, the
// helicopter's in heli/params.hpp): the fluid, the servo valve, seal friction and a sensor
// channel, each visited under the same keys wherever a model has one, so both YAML files name
// these fields alike and the ranges live in one place. Also the range check every validate()
// runs over its table.
#include <cmath>
#include <string>
#include <string_view>
#include <type_traits>

#include "ehsa/plant/components/component_params.hpp"
#include "ehsa/plant/errors.hpp"
#include "ehsa/plant/param_table.hpp"

namespace ehsa::plant {
namespace detail {

template <class P, class V>
void visit_channel(P& c, V& v, std::string_view noise, std::string_view lo, std::string_view hi,
                   std::string_view bits, double range_lo, double range_hi, const char* unit) {
  v(noise, c.noise_sd, ParamInfo{0.0, range_hi - range_lo, unit, "E"});
  v(lo, c.range_min, ParamInfo{range_lo, range_hi, unit, "E"});
  v(hi, c.range_max, ParamInfo{range_lo, range_hi, unit, "E"});
  v(bits, c.adc_bits, ParamInfo{8, 24, "bit", "E"});
}

// "sensors.rod_lvdt.*" and "sensors.spool_lvdt.*" (N: a sensor group with both LVDTs).
template <class N, class V>
void visit_lvdts(N& n, V& v) {
  v("sensors.rod_lvdt.bandwidth_hz", n.rod_lvdt.bandwidth_hz, ParamInfo{1.0, 1.0e5, "Hz", "E"});
  v("sensors.rod_lvdt.damping", n.rod_lvdt.damping, ParamInfo{0.1, 2.0, "-", "E"});
  visit_channel(n.rod_lvdt.ch, v, "sensors.rod_lvdt.noise_sd_m", "sensors.rod_lvdt.range_min_m",
                "sensors.rod_lvdt.range_max_m", "sensors.rod_lvdt.adc_bits", -2.0, 2.0, "m");
  v("sensors.spool_lvdt.bandwidth_hz", n.spool_lvdt.bandwidth_hz, ParamInfo{1.0, 1.0e5, "Hz", "E"});
  v("sensors.spool_lvdt.damping", n.spool_lvdt.damping, ParamInfo{0.1, 2.0, "-", "E"});
  visit_channel(n.spool_lvdt.ch, v, "sensors.spool_lvdt.noise_sd_m", "sensors.spool_lvdt.range_min_m",
                "sensors.spool_lvdt.range_max_m", "sensors.spool_lvdt.adc_bits", -0.01, 0.01, "m");
}

// The tolerance and step keys of "integrator.*" (G: IntegratorParams).
template <class G, class V>
void visit_integrator_tolerances(G& g, V& v) {
  constexpr double kInf = 1.0e300;
  v("integrator.rel_tol", g.rel_tol, ParamInfo{1.0e-10, 1.0e-2, "-", "E"});
  v("integrator.abs_tol_fraction", g.abs_tol_fraction, ParamInfo{1.0e-12, 1.0e-2, "-", "E"});
  v("integrator.max_order", g.max_order, ParamInfo{1, 5, "-", "E"});
  v("integrator.max_steps_per_sample", g.max_steps_per_sample, ParamInfo{1, 1000000, "-", "E"});
  v("integrator.max_step_s", g.max_step_s, ParamInfo{0.0, kInf, "s", "E"});
}

// "fluid.*" (F: FluidParams or const FluidParams).
template <class F, class V>
void visit_fluid(F& f, V& v) {
  using E = typename EnumOf<F>::type;
  E fluid_type{f.type, kFluidTypeNames, 2};
  v("fluid.type", fluid_type, ParamInfo{0, 1, "-", "S"});
  v("fluid.air_content", f.air_content, ParamInfo{0.0, 0.2, "-", "E"});
  v("fluid.air_ref_pressure_pa", f.air_ref_pressure_pa, ParamInfo{1.0e4, 1.0e6, "Pa", "R"});
  v("fluid.polytropic_index", f.polytropic_index, ParamInfo{1.0, 1.4, "-", "R"});
  v("fluid.bulk_modulus_ref_pa", f.bulk_modulus_ref_pa, ParamInfo{5.0e8, 3.0e9, "Pa", "E"});
  v("fluid.bulk_modulus_pressure_coef", f.bulk_modulus_pressure_coef, ParamInfo{0.0, 15.0, "-", "E"});
  v("fluid.bulk_modulus_temp_coef_1_k", f.bulk_modulus_temp_coef_1_k, ParamInfo{0.0, 0.02, "1/K", "E"});
  v("fluid.bulk_modulus_ref_temp_k", f.bulk_modulus_ref_temp_k, ParamInfo{200.0, 450.0, "K", "E"});
  v("fluid.wall_bulk_modulus_pa", f.wall_bulk_modulus_pa, ParamInfo{1.0e9, 1.0e15, "Pa", "E"});
  v("fluid.thermal_expansion_1_k", f.thermal_expansion_1_k, ParamInfo{0.0, 2.0e-3, "1/K", "E"});
  v("fluid.min_pressure_pa", f.min_pressure_pa, ParamInfo{1.0e2, 1.0e5, "Pa", "E"});
}

// "servovalve.*".
template <class SV, class V>
void visit_servovalve(SV& s, V& v) {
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
  v("servovalve.feedback_backlash_m", s.feedback_backlash_m, ParamInfo{0.0, 5.0e-5, "m", "E"});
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
  v("servovalve.underlap_m", s.underlap_m, ParamInfo{-1.0e-4, 1.0e-4, "m", "E"});
  v("servovalve.flow_force_coef", s.flow_force_coef, ParamInfo{0.0, 1.0, "-", "R"});
}

// "friction.*".
template <class F, class V>
void visit_friction(F& f, V& v) {
  v("friction.seal_breakaway_n", f.seal_breakaway_n, ParamInfo{0.0, 1.0e5, "N", "E"});
  v("friction.seal_pressure_coef_n_pa", f.seal_pressure_coef_n_pa, ParamInfo{0.0, 1.0e-3, "N/Pa", "E"});
  v("friction.seal_velocity_m_s", f.seal_velocity_m_s, ParamInfo{1.0e-6, 1.0, "m/s", "E"});
  v("friction.viscous_n_s_m", f.viscous_n_s_m, ParamInfo{0.0, 1.0e6, "N s/m", "E"});
}

// Every field of a table finite and inside its [min, max], enums in range: throws
// ParameterError naming the first offending path.
std::string range_text(const ParamInfo& info);
struct RangeCheck {
  template <class T>
  void operator()(std::string_view path, const T& field, const ParamInfo& info) const {
    if constexpr (std::is_same_v<T, double>) {
      if (!std::isfinite(field))
        throw ParameterError(std::string(path), field, "finiteness (" + range_text(info) + ")");
      if (field < info.min || field > info.max)
        throw ParameterError(std::string(path), field, range_text(info));
    } else if constexpr (std::is_same_v<T, int>) {
      if (field < info.min || field > info.max)
        throw ParameterError(std::string(path), field, range_text(info));
    } else if constexpr (std::is_same_v<T, bool>) {
      (void)field;
    } else {  // ConstParamEnum
      if (field.value < 0 || field.value >= field.count)
        throw ParameterError(std::string(path), field.value,
                             "enum index range [0, " + std::to_string(field.count - 1) + "]");
    }
  }
};

// The limit text is built only on failure: cross-field rules run every sample while a profile
// moves a field, and must not allocate there.
template <class Limit>
void require(bool ok, const char* path, double value, Limit limit) {
  if (!ok) throw ParameterError(path, value, limit());
}
void check_channel(const ChannelParams& c, const char* path_max);

}  // namespace detail
}  // namespace ehsa::plant
