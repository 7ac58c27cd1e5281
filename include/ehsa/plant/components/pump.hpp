#pragma once
// Variable-displacement axial-piston pump with a pressure compensator (seed 001 sec. 3.1,
// eq. 1-5; HELICOPTER.md 1.2 and 1.4 "Pump"). Free functions of the pump's own states and port
// pressures, templated on the scalar like the EHSA components:
//
//  - kinematics: piston volume V_i = V_0 + A_p R_p tan(theta) (1 - cos(alpha + 2 pi i/N)), so
//    D = 2 N A_p R_p tan(theta) per revolution [R, Ivantysyn & Ivantysynova]; the ripple form
//    (sum over delivering pistons) is a function of the shaft angle, off in the ODE by default;
//  - eq. (5): Q = omega (theta/theta_max) sum dV_i/dalpha |full - K_leak dP_p, with theta =
//    theta_max - theta_d (theta_d the de-stroke angle: the corrected reading of eq. 4's sign);
//  - leakage (Wilson slip, q = C_s D dp / mu): K_leak = K_leak,40 mu_40 / mu(T), times the
//    wear factor (1 + delta / h_0)^3 of HELICOPTER.md 3.4; it returns through the case drain;
//  - eq. (3): control-chamber continuity, dP_c/dt = beta/V (Q_in - Q_out - A_c R_c theta_d');
//  - eq. (4): I_p theta_d'' + gamma theta_d' + k R_c^2 theta_d + T_0 = P_c A_c R_c (+ stops at 0
//    and theta_max); T_0 a spring preload that holds full stroke against the case pressure;
//  - the compensator spool quasi-static: x = x_max clamp((p_out - p_crack)/(p_open - p_crack)),
//    a three-way valve feeding the control chamber from p_out (area w x) and draining it to the
//    case (area w (x_max - x + x_bleed)), orifices eq. (6). p_open is derived (not a parameter)
//    so that the dead-head pressure is the specified one (compensator_open_pressure_pa).
//
// States (4 per pump, contiguous): de-stroke angle theta_d (rad) and rate (rad/s), control
// pressure P_c (Pa); the outlet node's pressure belongs to the assembly (a port here).
#include <cmath>

#include "ehsa/plant/components/smooth.hpp"

namespace ehsa::plant {

struct PumpParams {
  int piston_count = 9;                          ///< N [S sec. 3.1]
  double piston_diameter_m = 0.009;              ///< [E] gives D = 6.57 cm^3/rev at 16 deg
  double pitch_radius_m = 0.020;                 ///< R_p [E]
  double max_angle_rad = 0.27925268;             ///< theta_max, 16 deg [E]
  double shaft_speed_rad_s = 523.59878;          ///< omega, 5000 rpm [E] (PHYSICS.md 4000-6000)
  double leakage_ref_m3_s_pa = 5.0e-13;          ///< K_leak at 40 C (Wilson slip) [E] PHYSICS.md 5e-13..1e-12
  double wear_gap_ref_m = 5.0e-6;                ///< h_0 of the leak-path wear law (m) [E] HELICOPTER.md 3.4
  double crack_pressure_pa = 19.650e6;           ///< full stroke up to 2850 psi [S] PHYSICS.md
  double deadhead_pressure_pa = 20.684e6;        ///< zero net flow at 3000 psi [S] PHYSICS.md
  double control_area_m2 = 2.0e-4;               ///< A_c [E]
  double control_arm_m = 0.030;                  ///< R_c [E]
  double control_volume_m3 = 5.0e-6;             ///< control chamber at theta_d = 0 [E]
  double yoke_inertia_kg_m2 = 2.0e-4;            ///< I_p [E]
  double yoke_stiffness_n_m_rad = 400.0;         ///< k R_c^2 [E] (225 Hz with I_p)
  double yoke_damping_n_m_s_rad = 0.4;           ///< gamma [E] (zeta 0.7)
  double yoke_preload_n_m = 3.0;                 ///< T_0: 5 bar of control pressure [E]
  double stop_stiffness_n_m_rad = 4.0e5;         ///< yoke stops at 0 and theta_max [E]
  double stop_damping_n_m_s_rad = 4.0;           ///< while in contact [E]
  double stop_width_rad = 1.0e-6;                ///< smoothing width of the stop contact [E]
  double spool_area_gradient_m = 4.0e-2;         ///< w of the compensator ports [E]: pilot lag 0.5 ms, 3x under the regulation crossover
  double spool_max_opening_m = 5.0e-4;           ///< x_max [E]: full de-stroke in about 30 ms
  double spool_bleed_m = 1.0e-5;                 ///< drain underlap at x_max [E]
  double spool_cd = 0.61;                        ///< [R]
  double spool_clamp_width = 1.0e-3;             ///< smoothing of the 0..1 opening (fraction) [E]
  double orifice_transition_pa = 1.0e4;          ///< p_t of the smooth square root [E]
};

// Geometric displacement at full stroke, D = 2 N A_p R_p tan(theta_max) (m^3/rev).
inline double pump_displacement_m3_rev(const PumpParams& p) {
  const double ap = 0.25 * M_PI * p.piston_diameter_m * p.piston_diameter_m;
  return 2.0 * p.piston_count * ap * p.pitch_radius_m * std::tan(p.max_angle_rad);
}

// Mean geometric flow at full stroke, D omega / (2 pi) (m^3/s).
inline double pump_ideal_flow_m3_s(const PumpParams& p) {
  return pump_displacement_m3_rev(p) * p.shaft_speed_rad_s / (2.0 * M_PI);
}

// Instantaneous geometric flow at full stroke and shaft angle alpha (ripple on): omega A_p R_p
// tan(theta_max) sum_i max(0, sin(alpha + 2 pi i / N)) (the delivering pistons). Its mean over
// a revolution is pump_ideal_flow_m3_s (N / pi per radian).
inline double pump_ripple_flow_m3_s(const PumpParams& p, double alpha_rad) {
  const double ap = 0.25 * M_PI * p.piston_diameter_m * p.piston_diameter_m;
  double s = 0.0;
  for (int i = 0; i < p.piston_count; ++i) {
    const double v = std::sin(alpha_rad + 2.0 * M_PI * i / p.piston_count);
    if (v > 0.0) s += v;
  }
  return p.shaft_speed_rad_s * ap * p.pitch_radius_m * std::tan(p.max_angle_rad) * s;
}

// Leakage coefficient at viscosity ratio mu_40/mu(T) and leak-path wear depth delta (m):
// K = K_40 (mu_40 / mu) (1 + delta / h_0)^3 (m^3/(s Pa)).
inline double pump_leakage_coef(const PumpParams& p, double mu40_over_mu, double wear_depth_m) {
  const double g = 1.0 + wear_depth_m / p.wear_gap_ref_m;
  return p.leakage_ref_m3_s_pa * mu40_over_mu * g * g * g;
}

// Net delivery, eq. (5): Q = Q_ideal (theta_max - theta_d)/theta_max - K_leak (p_out - p_case).
// The leak flow K_leak (p_out - p_case) leaves through the case drain.
template <class T>
T pump_delivery_m3_s(const PumpParams& p, double leak_coef, const T& destroke_rad, const T& p_out,
                     const T& p_case) {
  return pump_ideal_flow_m3_s(p) * (p.max_angle_rad - destroke_rad) / p.max_angle_rad -
         leak_coef * (p_out - p_case);
}

// Compensator spool opening fraction (0..1, smooth clamp) at the sensed outlet pressure.
template <class T>
T compensator_opening(const PumpParams& p, double open_pressure_pa, const T& p_out) {
  const T r = (p_out - p.crack_pressure_pa) / (open_pressure_pa - p.crack_pressure_pa);
  const double e = p.spool_clamp_width;
  // clamp(r, 0, 1) = soft_pos(r) - soft_pos(r - 1), each of width e (error e^2/(4|r|) away).
  return soft_pos(r, e) - soft_pos(r - 1.0, e);
}

// Flows of the compensator's three-way valve (m^3/s): into the control chamber from p_out and
// out of it to the case.
template <class T>
struct CompensatorFlows {
  T in{};
  T out{};
};
template <class T>
CompensatorFlows<T> compensator_flows(const PumpParams& p, double open_pressure_pa, double density,
                                      const T& p_out, const T& p_c, const T& p_case) {
  const T r = compensator_opening(p, open_pressure_pa, p_out);
  const double k = p.spool_cd * p.spool_area_gradient_m * std::sqrt(2.0 / density);
  const double xm = p.spool_max_opening_m;
  CompensatorFlows<T> f;
  f.in = k * (xm * r) * signed_root(p_out - p_c, p.orifice_transition_pa);
  f.out = k * (xm * (1.0 - r) + p.spool_bleed_m) * signed_root(p_c - p_case, p.orifice_transition_pa);
  return f;
}

// Right-hand side of the pump's 3 states x = (theta_d, theta_d', P_c). beta the control
// chamber's effective bulk modulus (the assembly evaluates it at P_c). cavitation_floor_pa
// (p_m > 0; 0: none): the chamber cavitates below it. The pressure that acts on the control
// piston is P_c floored smoothly at p_m, p_m + soft_pos(P_c - p_m, p_m) (a liquid chamber
// cannot pull on its piston), and below p_m only a net inflow changes P_c. Without it, a numerical undershoot of P_c far below zero (the
// air law's vanishing beta there lets it stay) held the yoke 0.1 rad beyond its full-stroke stop
// against a 4e5 N m/rad stop: delivery 45 l/min (the geometry's maximum is 33), the relief valve
// open, for the rest of a life (HS01 of a helicopter campaign history, cold turn at c = 0.3).
// Width of the inflow selector of a cavitating control chamber (m^3/s): 1e-2 .. 1e-3 of its
// compensator flows (1e-5 .. 1e-4).
inline constexpr double kCavitationFlowWidthM3S = 1.0e-7;
// Time constant of the vapour pin below (s). It acts only where P_c < 0, a state with no
// physical meaning (a liquid chamber cavitates at its vapour pressure, ~0), so its value does not
// shape any physical transient; 10 ms is faster than the yoke (~50 ms). With 1 ms the first
// campaign history it was tried on failed later in a TRA friction transient (CV_TOO_MUCH_WORK at
// 20000 steps in one sample; the step limiter was the TRA rod speed, not P_c), a path the 10 ms
// pin did not take: the history is chaotic in round-off, so that is luck, not proof (see
// include/ehsa/plant/README.md, open states).
inline constexpr double kCavitationPinS = 1.0e-2;
struct PumpState {
  enum : int { kDestroke = 0, kDestrokeRate, kControlPressure, kCount };
};
template <class T>
void pump_rhs(const PumpParams& p, double open_pressure_pa, double density, const T& beta,
              const T* x, const T& p_out, const T& p_case, T* dx, double cavitation_floor_pa = 0.0) {
  using S = PumpState;
  const T& th = x[S::kDestroke];
  const T& w = x[S::kDestrokeRate];
  const T& pc = x[S::kControlPressure];
  const T pc_force = cavitation_floor_pa > 0.0
                         ? cavitation_floor_pa + soft_pos(pc - cavitation_floor_pa, cavitation_floor_pa)
                         : pc;
  const double arm = p.control_area_m2 * p.control_arm_m;
  // Stops: penetration beyond 0 and theta_max, smooth, with damping in contact only.
  const T pen_lo = soft_pos(-th, p.stop_width_rad) - 0.5 * p.stop_width_rad;
  const T pen_hi = soft_pos(th - p.max_angle_rad, p.stop_width_rad) - 0.5 * p.stop_width_rad;
  const T contact = soft_pos(-th, p.stop_width_rad) + soft_pos(th - p.max_angle_rad, p.stop_width_rad);
  const T stop = p.stop_stiffness_n_m_rad * (pen_lo - pen_hi) -
                 p.stop_damping_n_m_s_rad * w * (contact / (contact + p.stop_width_rad));
  dx[S::kDestroke] = w;
  dx[S::kDestrokeRate] = (pc_force * arm - p.yoke_preload_n_m - p.yoke_stiffness_n_m_rad * th -
                          p.yoke_damping_n_m_s_rad * w + stop) /
                         p.yoke_inertia_kg_m2;
  const CompensatorFlows<T> f = compensator_flows(p, open_pressure_pa, density, p_out, pc, p_case);
  const T volume = p.control_volume_m3 + arm * th;
  T q_net = f.in - f.out - arm * w;
  if (cavitation_floor_pa > 0.0) {
    // Below the floor the chamber cavitates: a net outflow makes vapour, not a lower pressure,
    // and an inflow refills it. gate: 0 below 0, 1 above p_m (to ~1e-4 at a few p_m).
    const double pm = cavitation_floor_pa, e = cavitation_floor_pa;
    const T gate = (soft_pos(pc, e) - soft_pos(pc - pm, e)) / pm;
    q_net = gate * q_net + (1.0 - gate) * soft_pos(q_net, kCavitationFlowWidthM3S);
    // The vapour pins a cavitating chamber near its vapour pressure: a state below zero is
    // pulled back at 1 / kCavitationPinS. Without it a numerical undershoot of P_c (at the start
    // of a history, the trim ramp from the plant's rest state) had no way back but the floor's
    // slow refill (beta(p_m) / V q, ~1e6 Pa/s), and the error control, relative to |P_c|, let it
    // drift to -2e10 Pa: HS01 at full delivery on its relief valve for the first 31 s of a
    // campaign history (16 of its 100 baseline windows). The pull is soft_pos(-P_c, p_m) / tau:
    // p_m / (2 tau) at 0, 2.5 Pa / tau at 10 MPa, which a 1e-13 m^3/s flow balances (the
    // operating point does not move).
    dx[S::kControlPressure] = beta / volume * q_net + soft_pos(-pc, pm) * (1.0 / kCavitationPinS);
    return;
  }
  dx[S::kControlPressure] = beta / volume * q_net;
}

// The spool full-opening pressure that makes the dead-head pressure (net delivery 0 with the
// outlet blocked) equal deadhead_pressure_pa at leakage coefficient leak_coef and case
// pressure p_case, from the steady state of eq. (3)-(5) with the spool inside its range:
// theta_d* = theta_max (1 - K p_dh / Q_ideal); P_c* = (T_0 + k theta_d*) / (A_c R_c); bridge of
// two turbulent orifices: (P_c* - p_case)/(p_dh - p_case) = a_in^2 / (a_in^2 + a_out^2).
double compensator_open_pressure_pa(const PumpParams& p, double leak_coef, double p_case_pa);

// Shaft torque of the ideal pump, D dp / (2 pi) (N m), at displacement fraction eps.
inline double pump_shaft_torque_n_m(const PumpParams& p, double displacement_fraction, double dp_pa) {
  return pump_displacement_m3_rev(p) * displacement_fraction * dp_pa / (2.0 * M_PI);
}

// Volumetric efficiency at full stroke, 1 - K dp / Q_ideal.
inline double pump_volumetric_efficiency(const PumpParams& p, double leak_coef, double dp_pa) {
  return 1.0 - leak_coef * dp_pa / pump_ideal_flow_m3_s(p);
}

}  // namespace ehsa::plant
