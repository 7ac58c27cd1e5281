#pragma once
// Two-stage flapper-nozzle servo valve (PHYSICS.md "Equations"; Merritt 1967 ch. 7-8; seed 000
// section 3): coil current lag, torque motor with armature dynamics and magnet strength,
// flapper-nozzle pilot with the two nozzle pressures from continuity, spool with feedback wire,
// flow forces and friction, and a main stage whose four metering lands pass laminar or
// turbulent flow with radial-clearance leakage near null.
//
// A component: it reads its own 7 states and its four port pressures (supply p_s, return p_r,
// load ports p_1, p_2) and writes its 7 derivatives and its port flows. The port pressures are
// arguments, not constants: with a supply node (seed 001's PCM) p_s and p_r are states, and
// instantiated on duals the Jacobian sees dq/dp_s and dq/dp_r. The supply-side and return-side
// flows are returned separately, as node continuity needs them (they differ by the flows into
// the load ports and the pilot volumes' compression). A tandem actuator uses two valves, each on
// its own ports.
//
// Sign convention: positive current rotates the armature (th > 0), moves the flapper toward
// nozzle a (x_f = r th), raises p_a and drives the spool to x_s > 0, which opens supply -> port 1
// and port 2 -> return. The wire deflection d = (r + b) th + x_s pulls the armature back with
// torque K_w (r + b) d and the spool with force K_w d.
#include <cmath>

#include "ehsa/plant/components/component_params.hpp"
#include "ehsa/plant/components/fluid.hpp"
#include "ehsa/plant/components/smooth.hpp"

namespace ehsa::plant {

struct ServoValveState {
  enum : int { kCurrent = 0, kTheta, kOmega, kPa, kPb, kSpool, kSpoolVel, kCount };
};

// Everything constant over one sample: parameters folded into coefficients and fluid
// properties at the sample's temperature. Two terms use the sample's nominal supply and return
// pressures, not the ports' instantaneous ones: the null shift with supply pressure (a slow
// calibration effect, 1e-12 A/Pa) and the pilot volumes' bulk modulus, taken at the pilot null
// pressure (a stiffness coefficient that moves by a few per cent over the supply range).
struct ServoValveConst {
  double i_null_a = 0.0, inv_tau = 5.0e3;
  double kt = 0.0, k_net = 0.0, inv_j = 0.0, b_arm = 0.0;
  double r = 0.0, rb = 0.0, kw = 0.0, k_contact = 0.0, xf0 = 0.0, gap_eps = 0.0;
  double an_r = 0.0;         ///< nozzle area times r: pressure torque on the flapper
  double c_nozzle = 0.0;     ///< C_df pi D_n sqrt(2 / rho)
  double c_inlet = 0.0;      ///< C_do A_o sqrt(2 / rho)
  double pilot_pt = 1.0e4;   ///< transition pressure of the pilot orifices (Pa)
  double beta_pilot_over_v = 0.0;
  double as = 0.0, inv_ms = 0.0, bs = 0.0, fc = 0.0, v_eps = 1.0e-3;
  double c_main = 0.0;       ///< C_d w sqrt(2 / rho)
  double clearance = 0.0;    ///< radial clearance c_r: opening h(x) = (x + sqrt(x^2 + c_r^2)) / 2
  double lam_k2 = 0.0;       ///< (transition pressure * h^2)^2: p_tr(h) = sqrt(lam_k2) / h^2
  double c_flow_force = 0.0; ///< flow_force_coef * w
};

ServoValveConst make_servovalve_const(const ServoValveParams& s, const FluidState& fs,
                                      double supply_pa, double return_pa,
                                      double temp_k);

// Pilot pressure at null: inlet orifice and nozzle flows balance (closed form).
double pilot_null_pressure_pa(const ServoValveConst& c, double supply_pa, double return_pa);

template <class T>
struct ServoValveFlows {
  T q1{}, q2{};              ///< main-stage flow into load ports 1 and 2 (m^3/s)
  T q_supply{};              ///< drawn from the supply port: q_p1 + q_p2 + q_oa + q_ob (m^3/s)
  T q_return{};              ///< delivered to the return port: q_1t + q_2t + q_na + q_nb (m^3/s)
  T q_supply_main{};         ///< main-stage share of q_supply, q_p1 + q_p2 (m^3/s)
  T q_pilot{};               ///< pilot share of q_return, nozzle flows q_na + q_nb (m^3/s)
  T flow_force{};            ///< on the spool (N)
};
// Continuity of the valve: q_supply - q_return = q1 + q2 + (pilot inlet - nozzle flows), the
// last term the pilot volumes' compression (zero in a steady state).

// Main-stage flow through one metering land of opening h (m) at drop dp (Pa): turbulent
// C_d w h sqrt(2 |dp| / rho) sgn(dp) blended to laminar below the transition pressure
// p_tr = (rho / 2) (Re_cr nu / (C_d D_h))^2, D_h = 2 h (Merritt's laminar/turbulent orifice).
template <class T>
T land_flow(const ServoValveConst& c, const T& h, const T& dp) {
  using std::sqrt;
  const T h2 = h * h;
  const T ptr2 = c.lam_k2 / (h2 * h2);
  return c.c_main * h * dp / sqrt(sqrt(dp * dp + ptr2));
}

// P, the port-pressure type of supply and return, is double (a held supply: the EHSA) or T (a
// supply node whose pressure is a state: its derivatives then reach the Jacobian).
template <class T, class P>
void servovalve_rhs(const ServoValveConst& c, double i_drive_a, const T* x, const P& ps,
                    const P& pr, const T& p1, const T& p2, T* dx, ServoValveFlows<T>& out) {
  using std::sqrt;
  using S = ServoValveState;
  const T& i = x[S::kCurrent];
  const T& th = x[S::kTheta];
  const T& w = x[S::kOmega];
  const T& pa = x[S::kPa];
  const T& pb = x[S::kPb];
  const T& xs = x[S::kSpool];
  const T& vs = x[S::kSpoolVel];

  // Coil + current amplifier: first-order lag on the amplifier input i_drive_a, so the coil
  // current is continuous across samples.
  dx[S::kCurrent] = (i_drive_a - i) * c.inv_tau;

  // Pilot stage. Gaps stay positive through a smooth floor; the nozzle stop is a stiff spring.
  const T xf = c.r * th;
  const T ga = soft_pos(c.xf0 - xf, c.gap_eps);
  const T gb = soft_pos(c.xf0 + xf, c.gap_eps);
  const T qna = c.c_nozzle * ga * signed_root(pa - pr, c.pilot_pt);
  const T qnb = c.c_nozzle * gb * signed_root(pb - pr, c.pilot_pt);
  const T qoa = c.c_inlet * signed_root(ps - pa, c.pilot_pt);
  const T qob = c.c_inlet * signed_root(ps - pb, c.pilot_pt);
  dx[S::kPa] = c.beta_pilot_over_v * (qoa - qna - c.as * vs);
  dx[S::kPb] = c.beta_pilot_over_v * (qob - qnb + c.as * vs);
  out.q_pilot = qna + qnb;

  // Torque motor + armature: J th'' = K_t i - B th' - (K_a - K_m) th - T_fb - T_nozzle.
  const T d = c.rb * th + xs;
  T torque = c.kt * (i + c.i_null_a) - c.b_arm * w - c.k_net * th - c.kw * c.rb * d -
             c.an_r * (pa - pb);
  const double xfv = value_of(xf);
  if (xfv > c.xf0) torque -= c.k_contact * c.r * (xf - c.xf0);
  if (xfv < -c.xf0) torque -= c.k_contact * c.r * (xf + c.xf0);
  dx[S::kTheta] = w;
  dx[S::kOmega] = torque * c.inv_j;

  // Main stage: land openings h(+x_s) for P->1 and 2->T, h(-x_s) for P->2 and 1->T.
  const T root = sqrt(xs * xs + c.clearance * c.clearance);
  const T hp = 0.5 * (root + xs);
  const T hm = 0.5 * (root - xs);
  const T dp_p1 = ps - p1, dp_1t = p1 - pr, dp_p2 = ps - p2, dp_2t = p2 - pr;
  const T q_p1 = land_flow(c, hp, dp_p1);
  const T q_1t = land_flow(c, hm, dp_1t);
  const T q_p2 = land_flow(c, hm, dp_p2);
  const T q_2t = land_flow(c, hp, dp_2t);
  out.q1 = q_p1 - q_1t;
  out.q2 = q_p2 - q_2t;
  out.q_supply_main = q_p1 + q_p2;
  out.q_supply = out.q_supply_main + (qoa + qob);
  out.q_return = (q_1t + q_2t) + out.q_pilot;
  // Steady flow force 2 C_d C_v w h dp cos(69 deg) per land, always closing (Merritt 5-66).
  out.flow_force = -c.c_flow_force * (hp * (dp_p1 + dp_2t) - hm * (dp_p2 + dp_1t));

  // Spool: m_s x_s'' = A_s (p_a - p_b) - K_w d - B_s x_s' - F_c sgn(x_s') + F_flow.
  dx[S::kSpool] = vs;
  dx[S::kSpoolVel] = (c.as * (pa - pb) - c.kw * d - c.bs * vs - c.fc * soft_sign(vs, c.v_eps) +
                      out.flow_force) * c.inv_ms;
}

}  // namespace ehsa::plant
