#pragma once
// Two-stage flapper-nozzle servo valve (PHYSICS.md "Equations"; Merritt 1967 ch. 7-8; seed 000
// section 3): coil current lag, torque motor with armature dynamics and magnet strength,
// flapper-nozzle pilot with the two nozzle pressures from continuity, spool with feedback wire,
// flow forces and friction, and a main stage whose four lands pass flow through a laminar gap
// resistance and an orifice in series, both from the land geometry (radial clearance,
// underlap/overlap; Merritt's critical-centre leakage as the laminar limit at null).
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
// torque K_w (r + b) d and the spool with force K_w d. With free play g = 2 g_h of the ball in
// the spool's slot (a worn or cracked feedback connection, seed 000 sec. 2.1 and seed 001 sec.
// 3.3 "spring crack or backlash") the wire is loaded only beyond the play: d becomes the smooth
// dead zone soft_pos(d - g_h) - soft_pos(-d - g_h), so the spool's position feedback vanishes
// within +/-g_h and the pilot-spool loop hunts there (spool_backlash_dead_zone below).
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
  double backlash_half = 0.0;  ///< half the ball's free play (m); 0: a rigid connection
  double backlash_eps = 0.0;   ///< smoothing width of the dead zone's corners (m)
  double an_r = 0.0;         ///< nozzle area times r: pressure torque on the flapper
  double c_nozzle = 0.0;     ///< C_df pi D_n sqrt(2 / rho)
  double c_inlet = 0.0;      ///< C_do A_o sqrt(2 / rho)
  double pilot_pt = 1.0e4;   ///< transition pressure of the pilot orifices (Pa)
  double beta_pilot_over_v = 0.0;
  double as = 0.0, inv_ms = 0.0, bs = 0.0, fc = 0.0, v_eps = 1.0e-3;
  double clearance = 0.0;    ///< radial clearance c_r (m)
  double underlap = 0.0;     ///< land underlap u at null, < 0 overlap (m)
  struct {
    double rl = 0.0;         ///< 12 mu / w (Pa s/m^2)
    double rt = 0.0;         ///< rho / (2 C_d^2 w^2) (kg/m^5)
    double edge = 0.0;       ///< L_e, edge length of the laminar gap (m)
  } land;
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

// Main-stage flow through one land of axial opening s (m; s = u +/- x_s, < 0 covered) at drop
// dp (Pa), from the land's geometry alone: a viscous (laminar) resistance R_l and an orifice
// (inertial) resistance R_t in series along the one flow path, dp = R_l q + R_t q |q|, so
//   q = 2 dp / (R_l + sqrt(R_l^2 + 4 R_t |dp|)),
// laminar q = dp / R_l at small drops or clearances, turbulent q = C_d A sqrt(2 |dp| / rho) sgn(dp)
// at large ones, smooth in dp (q' = 1 / R_l at dp = 0) and with no transition Reynolds number.
//  - Gap: h(s) = sqrt(pos(s)^2 + c_r^2), pos(s) = soft_pos(s, c_r): the corner-to-corner distance
//    of spool land and port edge (-> s open, -> c_r covered). Orifice area A = w h, so
//    R_t = rho / (2 C_d^2 w^2 h^2).
//  - Laminar resistance of the gap: R_l = 12 mu (L_e + pos(-s)) / (w h^3), the plane-gap law over
//    the covered length pos(-s) (-> |s| with overlap: the annular leakage w c_r^3 dp / (12 mu |s|))
//    plus an edge length L_e chosen so that at the edge (s = 0) R_l = 32 mu / (pi w c_r^2):
//    Merritt's critical-centre leakage coefficient K_c0 = pi w r_c^2 / (32 mu) (1967, sec. 5.3).
//    Merritt's form is the laminar limit: it holds while its gap velocity pi c_r dp / (32 mu) is
//    well below the jet velocity sqrt(2 dp / rho) (about 1.4 MPa for 5 um at 40 C); at larger
//    drops the series orifice term limits the flow.
template <class T>
T land_flow(const ServoValveConst& c, const T& s, const T& dp) {
  using std::sqrt;
  const T open = soft_pos(s, c.clearance);
  const T covered = soft_pos(-s, c.clearance);
  const T h2 = open * open + c.clearance * c.clearance;
  const T h = sqrt(h2);
  const T rl = c.land.rl * (c.land.edge + covered) / (h2 * h);
  const T rt = c.land.rt / h2;
  const T adp = value_of(dp) < 0.0 ? -dp : dp;
  return 2.0 * dp / (rl + sqrt(rl * rl + 4.0 * rt * adp));
}

// The wire's deflection beyond the ball's free play (smooth dead zone of half width c.backlash_half;
// corners rounded over c.backlash_eps).
template <class T>
T wire_deflection(const ServoValveConst& c, const T& d) {
  if (c.backlash_half <= 0.0) return d;
  return soft_pos(d - c.backlash_half, c.backlash_eps) - soft_pos(-d - c.backlash_half, c.backlash_eps);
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
  const T d = wire_deflection(c, T(c.rb * th + xs));
  T torque = c.kt * (i + c.i_null_a) - c.b_arm * w - c.k_net * th - c.kw * c.rb * d -
             c.an_r * (pa - pb);
  const double xfv = value_of(xf);
  if (xfv > c.xf0) torque -= c.k_contact * c.r * (xf - c.xf0);
  if (xfv < -c.xf0) torque -= c.k_contact * c.r * (xf + c.xf0);
  dx[S::kTheta] = w;
  dx[S::kOmega] = torque * c.inv_j;

  // Main stage: land openings s = u + x_s for P->1 and 2->T, u - x_s for P->2 and 1->T.
  const T sp = xs + c.underlap;
  const T sm = c.underlap - xs;
  const T dp_p1 = ps - p1, dp_1t = p1 - pr, dp_p2 = ps - p2, dp_2t = p2 - pr;
  const T q_p1 = land_flow(c, sp, dp_p1);
  const T q_1t = land_flow(c, sm, dp_1t);
  const T q_p2 = land_flow(c, sm, dp_p2);
  const T q_2t = land_flow(c, sp, dp_2t);
  // Metering openings for the jet (flow) force: the open length, soft_pos(s, c_r).
  const T hp = soft_pos(sp, c.clearance);
  const T hm = soft_pos(sm, c.clearance);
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
