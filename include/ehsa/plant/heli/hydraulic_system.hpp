#pragma once
// One hydraulic system of the helicopter (HS01 or HS02; seed 001 sec. 2, Fig. 2; HELICOPTER.md
// 1.1 and 2.3): pump with compensator -> pump outlet node -> check valve -> HP-filter upstream
// node -> HP filter -> flow-sensor orifice -> supply gallery (transducer 8) -> users (the actuators' supply lines: a
// port flow) and the relief valve -> return manifold (users' return flow in) -> LP filter with
// bypass -> spring reservoir -> pump suction; the pump's leakage returns through the case drain
// to the reservoir. Poppets are quasi-static and the filter flows algebraic between nodes
// (2.3); the nodes are the only pressures.
//
// States (8, contiguous): pump (theta_d, theta_d', P_c), p_out, p_f (HP filter upstream),
// p_s (supply gallery), p_r (return manifold), V_res (reservoir fluid volume). The users' flows
// are arguments, so the assembly connects the four actuators' valves through its line lumps.
// Conservation: along the ODE d/dt [sum_nodes Phi_i(p_i) + V_res] = q_return_users -
// q_supply_users with Phi_i(p) = integral V_i / beta(p) dp: every internal flow leaves one node
// and enters another (what the mass-balance test integrates).
#include "ehsa/plant/components/filter.hpp"
#include "ehsa/plant/components/fluid.hpp"
#include "ehsa/plant/components/pcm_valves.hpp"
#include "ehsa/plant/components/pump.hpp"
#include "ehsa/plant/components/reservoir_thermal.hpp"

namespace ehsa::plant {

struct HydraulicSystemState {
  enum : int { kPump = 0, kOutlet = PumpState::kCount, kFilterIn, kSupply, kReturn, kReservoir, kCount };
};

// Node volumes [E]: pump outlet and check-valve body, the 100 cm^3 HP-filter bowl (2.2), the PCM
// gallery with the pressure-side line volume, the return manifold with the return lines.
struct HydraulicNodeVolumes {
  double outlet_m3 = 2.0e-5;
  double filter_in_m3 = 1.0e-4;
  double supply_m3 = 2.0e-3;
  double return_m3 = 2.0e-3;
};

// Constants over one sample: parameters, fluid state, the filters' coefficients at the sample's
// clogging, the pump's leakage at its wear and temperature.
struct HydraulicSystemConst {
  PumpParams pump;
  double pump_leak_coef = 5e-13;        ///< K_leak(mu, wear) (m^3/(s Pa))
  double pump_open_pressure_pa = 21e6;  ///< compensator full opening (derived at the reference)
  PoppetValveParams check_valve = reference_check_valve();
  PoppetValveParams relief_valve = reference_relief_valve();
  PoppetValveParams lp_bypass = reference_lp_bypass();
  FilterCoefs hp{};
  FilterCoefs lp{};
  // The virtual flow sensor's calibrated orifice downstream of the HP filter (solution 01,
  // seed sec. 6.3): dP = rho Q |Q| / (2 (C_d A)^2) = flow_orifice_b Q |Q|, in series with the
  // filter in the same algebraic branch (0: no orifice).
  double flow_orifice_b = 0.0;
  ReservoirParams reservoir;
  HydraulicNodeVolumes volumes;
  FluidState fluid;
};

// Algebraic flows of one evaluation (m^3/s) and the pressures they depend on.
template <class T>
struct HydraulicSystemFlows {
  T delivery{};      ///< pump net delivery into the outlet node (eq. 5)
  T case_drain{};    ///< pump leakage to the reservoir
  T check{};         ///< outlet -> filter-in
  T hp_filter{};     ///< filter-in -> supply
  T relief{};        ///< supply -> return
  T lp_filter{};     ///< return -> reservoir (element + bypass)
  T reservoir_pa{};  ///< spring law
};

template <class T>
void hydraulic_system_rhs(const HydraulicSystemConst& c, const T* x, const T& q_users_supply, const T& q_users_return,
                          T* dx, HydraulicSystemFlows<T>& f) {
  using S = HydraulicSystemState;
  const T& p_out = x[S::kOutlet];
  const T& p_f = x[S::kFilterIn];
  const T& p_s = x[S::kSupply];
  const T& p_r = x[S::kReturn];
  const double rho = c.fluid.density_kg_m3;
  f.reservoir_pa = reservoir_pressure_pa(c.reservoir, x[S::kReservoir]);
  const T& p_case = f.reservoir_pa;
  // The control chamber's bulk modulus at its pressure floored smoothly at the fluid's
  // min_pressure_pa (p_m): p_m + soft_pos(P_c - p_m, p_m), equal to P_c to p_m^2/(4 P_c) (5e-6
  // relative at 1 bar) above a few p_m. Unfloored, a numerical undershoot of P_c below zero when
  // the yoke bounces off its full-stroke stop (loose tolerances, start-up) lands where the air
  // law's soft floor makes beta vanish (~1e-3 Pa at -1 MPa): the chamber cannot refill, the
  // compensator never de-strokes and the system sits on its relief valve (found at rel_tol 1e-3 in
  // forward flight: HS02 at 25.1 MPa with P_c = -0.9 MPa for the whole run).
  const double p_m = c.fluid.min_pressure_pa;
  const T& p_c = x[S::kPump + PumpState::kControlPressure];
  pump_rhs(c.pump, c.pump_open_pressure_pa, rho, effective_bulk_modulus(c.fluid, p_m + soft_pos(p_c - p_m, p_m)),
           x + S::kPump, p_out, p_case, dx + S::kPump, p_m);
  f.delivery = pump_delivery_m3_s(c.pump, c.pump_leak_coef, x[S::kPump + PumpState::kDestroke], p_out, p_case);
  f.case_drain = c.pump_leak_coef * (p_out - p_case);
  f.check = poppet_flow_m3_s(c.check_valve, rho, p_out - p_f);
  f.hp_filter = filter_flow_m3_s(FilterCoefs{c.hp.a_pa_s_m3, c.hp.b_pa_s2_m6 + c.flow_orifice_b}, p_f - p_s);
  f.relief = poppet_flow_m3_s(c.relief_valve, rho, p_s - p_r);
  f.lp_filter = lp_filter_flow_m3_s(c.lp, c.lp_bypass, rho, p_r - p_case);
  const HydraulicNodeVolumes& v = c.volumes;
  dx[S::kOutlet] = effective_bulk_modulus(c.fluid, p_out) / v.outlet_m3 * (f.delivery - f.check);
  dx[S::kFilterIn] = effective_bulk_modulus(c.fluid, p_f) / v.filter_in_m3 * (f.check - f.hp_filter);
  dx[S::kSupply] = effective_bulk_modulus(c.fluid, p_s) / v.supply_m3 * (f.hp_filter - f.relief - q_users_supply);
  dx[S::kReturn] = effective_bulk_modulus(c.fluid, p_r) / v.return_m3 * (q_users_return + f.relief - f.lp_filter);
  // Reservoir: LP filter and case drain in, the pump's geometric suction out.
  const T suction = f.delivery + f.case_drain;
  dx[S::kReservoir] = f.lp_filter + f.case_drain - suction;
}

}  // namespace ehsa::plant
