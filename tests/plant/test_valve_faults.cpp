// Servo-valve degradations of seed 000's FMECA (sec. 2.1, 3; seed 001 sec. 3.3), each injected
// through its physical parameter, against its expected signature. The valve alone on the rig
// (valve_rig.hpp): load ports held at fixed pressures, current a function of time, tight
// CVODE tolerances, so each figure is the model's and not the integrator's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ehsa/plant/ehsa/ehsa_plant.hpp"
#include "plant_test_util.hpp"
#include "valve_rig.hpp"

using namespace ehsa::plant;
using ehsa::plant::test::mean_of;
using ehsa::plant::test::quiet_params;
using ehsa::plant::test::ValveRig;
using S = ServoValveState;

namespace {
constexpr double kPs = 20.7e6, kPr = 0.4e6, kPm = 0.5 * (kPs + kPr);

ServoValveParams healthy() {
  ServoValveParams s;
  s.null_bias_a = 0.0;  // signatures about the hydraulic null
  return s;
}

std::vector<double> settle(ValveRig& rig, double current_a, double t_end = 0.05) {
  rig.set_ports(kPm, kPm);
  rig.set_current([current_a](double) { return current_a; });
  CvodeIntegrator in(rig, rig.null_state(), 0.0, ValveRig::tight());
  in.advance_to(t_end);
  return in.state();
}

// Pilot pressure of one side at steady state (no spool motion): inlet orifice and nozzle of
// gap g pass the same flow, C_i sqrt(p_s - p) = C_n g sqrt(p - p_r) (turbulent), so
//   p = (C_i^2 p_s + C_n^2 g^2 p_r) / (C_i^2 + C_n^2 g^2).
double bridge_pa(const ServoValveConst& c, double gap_m) {
  const double ci2 = c.c_inlet * c.c_inlet, cn2 = c.c_nozzle * gap_m * c.c_nozzle * gap_m;
  return (ci2 * kPs + cn2 * kPr) / (ci2 + cn2);
}

// Static balance of the valve at current i, solved as algebra (no integration): armature angle
// theta, flapper x_f = r theta, pilot pressures from the two bridges with gaps x_f0 -/+ x_f,
//   spool:    A_s (p_a - p_b) = K_w d + k_ff (x_s + u),   d = (r + b) theta + x_s - g_h sgn(d)
//   armature: K_t i = k_net theta + K_w (r + b) d + A_n r (p_a - p_b)
// with k_ff = c_ff (p_s - p_r) on the metering lands open to both ports held at p_m, and g_h
// half the ball's free play (0 healthy). The spool equation gives x_s for each theta; the
// armature equation is solved for theta by bisection (it is monotone over the flapper's range).
double static_spool_m(const ServoValveConst& c, double i_a) {
  const double kff = c.c_flow_force * (kPs - kPr);
  const double gh = c.backlash_half * (i_a >= 0.0 ? 1.0 : -1.0);
  auto spool_at = [&](double th, double& d) {
    const double dp = bridge_pa(c, c.xf0 - c.r * th) - bridge_pa(c, c.xf0 + c.r * th);
    // A_s dp = K_w (rb th + x_s - gh) + kff (x_s + u)
    const double xs = (c.as * dp - c.kw * (c.rb * th - gh) - kff * c.underlap) / (c.kw + kff);
    d = c.rb * th + xs - gh;
    return std::make_pair(xs, dp);
  };
  auto residual = [&](double th) {
    double d = 0.0;
    const auto [xs, dp] = spool_at(th, d);
    (void)xs;
    return c.kt * i_a - c.k_net * th - c.kw * c.rb * d - c.an_r * dp;
  };
  double lo = -0.9 * c.xf0 / c.r, hi = 0.9 * c.xf0 / c.r;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0.0 ? lo : hi) = mid;
  }
  double d = 0.0;
  return spool_at(0.5 * (lo + hi), d).first;
}
}  // namespace

// A weakened feedback wire (stiffness loss of a cracked spring): the spool opening per current
// rises as the static balance above says (nearly 1/K_w). Tolerance 0.5 %: the balance is the
// model's own algebra; what differs is the smooth roots and the smooth land openings
// (soft_pos, sqrt(s^2 + c_r^2)), below 0.1 % at 100-300 um of opening.
TEST(ValveFaults, FeedbackWireStiffnessLossRaisesTheSpoolGainAsTheStaticBalanceSays) {
  const double i = 0.004;
  double first = 0.0;
  for (double k : {1.0, 0.7, 0.5}) {
    ServoValveParams s = healthy();
    s.wire_stiffness_n_m *= k;
    ValveRig rig(s);
    const double xs = settle(rig, i)[S::kSpool];
    const double expected = static_spool_m(rig.constants(), i);
    std::printf("K_w x %.1f: x_s %.4g um, closed form %.4g um\n", k, xs * 1e6, expected * 1e6);
    EXPECT_NEAR(xs / expected, 1.0, 0.005) << "K_w x " << k;
    if (k == 1.0) first = xs;
    else EXPECT_GT(xs / first, 0.85 / k);  // the cracked spring's signature: nearly 1/K_w
  }
}

// Free play at the wire's ball: away from null the wire is loaded only beyond the play, so the
// spool stands further out, by g/2 less what the balance gives back through theta and the flow
// force (the static balance above with g_h = g/2): a dead band of width about g in the spool's
// position for a given current (seed 001 3.3 "backlash"). Tolerance 2 % of the shift: the
// balance's own accuracy (0.1 % of x_s = 13 % of g/2 would be too coarse, so the healthy
// balance's error is subtracted by taking both from the same solver) and the dead zone's
// smoothed corners (5 % of g/2 wide, far from the operating point).
TEST(ValveFaults, BacklashShiftsTheSpoolByHalfThePlayAwayFromNull) {
  const double play = 4.0e-6, i = 0.004;
  ServoValveParams worn = healthy();
  worn.feedback_backlash_m = play;
  ValveRig a(healthy()), b(worn);
  for (double sgn : {1.0, -1.0}) {
    const double xa = settle(a, sgn * i)[S::kSpool];
    const double xb = settle(b, sgn * i)[S::kSpool];
    std::printf("i %+.3f A: healthy %.4g um, with play %.4g um\n", sgn * i, xa * 1e6, xb * 1e6);
    const double shift = static_spool_m(b.constants(), sgn * i) - static_spool_m(a.constants(), sgn * i);
    std::printf("  shift %.4g um, balance %.4g um, g/2 %.4g um\n", (xb - xa) * 1e6, shift * 1e6, 0.5 * play * 1e6);
    EXPECT_NEAR((xb - xa) / shift, 1.0, 0.02);
    EXPECT_GT((xb - xa) / (sgn * 0.5 * play), 0.5);  // a dead band of the order of the play
  }
}

// At null the play removes the spool's position feedback within +/- g/2: nothing holds the
// spool there but friction and the flow forces (small inside the 4 um overlap), so after a
// disturbance it stays where it stops instead of returning to null. A current pulse moves a
// healthy valve's spool and it returns to null (within 1e-6 of the excursion, 50 ms later);
// with play it stays off null at zero current (the spool LVDT's null-offset signature), by more
// than 5 % of the play and never beyond half of it (the wire takes over there).
TEST(ValveFaults, BacklashLeavesTheSpoolOffNullAfterADisturbance) {
  const double play = 4.0e-6;
  auto after_pulse = [&](const ServoValveParams& s) {
    ValveRig rig(s);
    rig.set_ports(kPm, kPm);
    rig.set_current([](double t) { return t > 0.005 && t < 0.010 ? 0.002 : 0.0; });
    CvodeIntegrator in(rig, rig.null_state(), 0.0, ValveRig::tight());
    in.advance_to(0.0099);
    const double peak = in.state()[S::kSpool];
    in.advance_to(0.06);
    return std::make_pair(peak, in.state()[S::kSpool]);
  };
  ServoValveParams worn = healthy();
  worn.feedback_backlash_m = play;
  const auto [pa, ra] = after_pulse(healthy());
  const auto [pb, rb] = after_pulse(worn);
  std::printf("healthy: peak %.4g um, rest %.4g um; with play: peak %.4g um, rest %.4g um\n",
              pa * 1e6, ra * 1e6, pb * 1e6, rb * 1e6);
  EXPECT_LT(std::fabs(ra), 1e-6 * std::fabs(pa));
  EXPECT_GT(std::fabs(rb), 0.05 * play);
  EXPECT_LE(std::fabs(rb), 0.5 * play * 1.05);
}

// A clogged pilot inlet orifice (silting of the first stage, seed 001 3.3 "clogging of the
// amplifier channels"): the pilot pressure at null follows the orifice-nozzle bridge,
//   C_i sqrt(p_s - p) = C_n x_f0 sqrt(p - p_r)  ->  p = (C_i^2 p_s + C_n^2 x_f0^2 p_r) / (C_i^2 + C_n^2 x_f0^2),
// and the spool's slew rate under a large current step falls with it. With the flapper on
// nozzle a, side a is fed by its inlet only and side b drains through the open nozzle (gap
// 2 x_f0); while the wire force is still small the spool ends are at nearly equal pressure, so
// both sides' flows balance at the null bridge pressure and the spool moves at
//   v = C_i sqrt(p_s - p_null) / A_s
// (less with clogging, though p_null falls with it). The form is an upper bound: the wire force,
// the flow force and the spool's friction take part of the pressure difference, and the mean
// speed over 20-50 % of the step's travel is 10-13 % below it at each clogging level. So:
// 0.5 % on the bridge (the smooth root's relative error at these drops is below 1e-5); the slew
// within 80-100 % of the form; and the slew's fall with clogging within 3 % of the form's.
TEST(ValveFaults, PilotInletClogging) {
  auto slew = [](const ServoValveParams& s) {
    ValveRig rig(s);
    rig.set_ports(kPm, kPm);
    rig.set_current([](double) { return 0.030; });  // 3x rated: the flapper on its nozzle
    CvodeIntegrator in(rig, rig.null_state(), 0.0, ValveRig::tight());
    std::vector<double> t, x;
    for (int k = 0; k <= 4000; ++k) {
      if (k > 0) in.advance_to(k * 2.5e-6);
      t.push_back(in.time_s());
      x.push_back(in.state()[S::kSpool]);
    }
    const double x_end = x.back();
    auto crossing = [&](double level) {
      for (std::size_t k = 1; k < x.size(); ++k)
        if (x[k] >= level) return t[k - 1] + (level - x[k - 1]) / (x[k] - x[k - 1]) * (t[k] - t[k - 1]);
      return t.back();
    };
    return 0.3 * x_end / (crossing(0.5 * x_end) - crossing(0.2 * x_end));
  };
  const double v0 = slew(healthy());
  double v_closed0 = 0.0;
  for (double k : {1.0, 0.8, 0.6}) {
    ServoValveParams s = healthy();
    s.inlet_orifice_diameter_m *= k;
    ValveRig rig(s);
    const double p = settle(rig, 0.0)[S::kPa];
    const ServoValveConst& c = rig.constants();
    const double ci2 = c.c_inlet * c.c_inlet, cn2 = c.c_nozzle * c.xf0 * c.c_nozzle * c.xf0;
    const double expected = (ci2 * kPs + cn2 * kPr) / (ci2 + cn2);
    const double v = slew(s);
    std::printf("D_o x %.1f: pilot null %.4g MPa (bridge %.4g), slew %.4g mm/s (healthy %.4g)\n",
                k, p * 1e-6, expected * 1e-6, v * 1e3, v0 * 1e3);
    EXPECT_NEAR(p / expected, 1.0, 0.005);
    const double v_closed = c.c_inlet * std::sqrt(kPs - p) / c.as;
    if (k == 1.0) v_closed0 = v_closed;
    EXPECT_GT(v / v_closed, 0.80);
    EXPECT_LE(v / v_closed, 1.0);
    EXPECT_NEAR((v / v0) / (v_closed / v_closed0), 1.0, 0.03);
  }
}

// Main-stage flow-gain loss (land wear rounding the metering edges, or silting: a smaller
// effective area gradient w): the flow at a given current falls with w, a little less than in
// proportion because the flow force (also proportional to w) closes the spool by less. With the
// ports at p_m the open lands P->1 and 2->T each take p_s - p_m, so
//   q_1 = C_d w (x_s + u) sqrt(2 (p_s - p_m) / rho),  x_s from the static balance above,
// and the ratio of two valves' flows is w (x_s + u) over w' (x_s' + u). Tolerance 0.5 %: the
// covered lands' leakage and the open lands' laminar resistance in series (both below 0.2 %),
// which nearly cancel in the ratio.
TEST(ValveFaults, FlowGainLossScalesTheFlowWithTheAreaGradient) {
  const double i = 0.005;
  ValveRig a(healthy());
  const double qa = a.flows(0.05, settle(a, i)).q1;
  for (double k : {0.9, 0.7}) {
    ServoValveParams s = healthy();
    s.area_gradient_m *= k;
    ValveRig b(s);
    const double qb = b.flows(0.05, settle(b, i)).q1;
    const double u = s.underlap_m;
    const double expected = k * (static_spool_m(b.constants(), i) + u) / (static_spool_m(a.constants(), i) + u);
    std::printf("w x %.1f: q ratio %.4f, static balance %.4f\n", k, qb / qa, expected);
    EXPECT_NEAR(qb / qa / expected, 1.0, 0.005);
    EXPECT_LT(qb / qa, 1.0);
  }
}

// ---- On the assembled actuator (EhsaPlant): what the legacy sensors see --------------------


// Growth of the actuator's seal friction (seed 000 sec. 3: Coulomb and viscous friction are
// injectable; worn or swollen seals): during a slow open-loop motion, as the BIT's approach, the
// chamber pressure difference the legacy dP transducer reads carries the seals:
//   p1 A1 - p2 A2 = [F0 + c_p (p1 + p2)] v / sqrt(v^2 + v_e^2) + B v + k_L x_L + c_L v_L
//                 + (m_rod + m_surface) a
// (k_L, c_L: the surface's own spring and damper, zero in the reference; a: the speed's slow
// creep as the chambers settle, 0.01 m/s^2 here, 10 N on the 1005 kg), so a growth of F0 raises
// dP by dF0 / A. Tolerance 0.5 %: the acceleration taken as the window's mean and the mount's
// deflection.
TEST(ValveFaults, SealFrictionGrowthRaisesTheDpOfASlowMotionByTheForceOverTheArea) {
  std::vector<double> dp_mean;
  for (double k : {1.0, 3.0, 6.0}) {
    EhsaParams p = quiet_params();
    p.friction.seal_breakaway_n *= k;
    p.mechanics.initial_position_m = -0.02;
    EhsaPlant plant(p, 5);
    PlantInputs in;
    in.open_loop = true;
    in.current_cmd_a = 0.0015;
    std::vector<double> dp, force, law;
    double v_first = 0.0;
    for (int s = 0; s < 600; ++s) {
      plant.step(in);
      if (s < 400) continue;
      const PlantTruth& t = plant.truth();
      if (s == 400) v_first = t.load_vel_m_s;
      const double v = t.vel_rel_m_s;
      const FrictionParams& f = p.friction;
      dp.push_back(t.p1_pa - t.p2_pa);
      force.push_back(t.p1_pa * p.actuator.area_1_m2 - t.p2_pa * p.actuator.area_2_m2);
      law.push_back((f.seal_breakaway_n + f.seal_pressure_coef_n_pa * (t.p1_pa + t.p2_pa)) * v /
                        std::sqrt(v * v + f.seal_velocity_m_s * f.seal_velocity_m_s) +
                    f.viscous_n_s_m * v + p.mechanics.load_stiffness_n_m * t.load_pos_m +
                    p.mechanics.load_damping_n_s_m * t.load_vel_m_s);
    }
    ASSERT_GT(plant.truth().vel_rel_m_s, 0.0);
    // The moving masses' inertia (the speed still creeps up as the chambers settle).
    const double accel = (plant.truth().load_vel_m_s - v_first) / (199 * 1e-3);
    const double inertia_n = (p.mechanics.rod_mass_kg + p.mechanics.load_mass_kg) * accel;
    for (double& l : law) l += inertia_n;
    ASSERT_LT(plant.truth().pos_rel_m, 0.5 * p.actuator.stroke_m);
    std::printf("F0 x %.0f: hydraulic force %.1f N, seals + surface %.1f N, dP %.4g MPa\n", k,
                mean_of(force), mean_of(law), mean_of(dp) * 1e-6);
    EXPECT_NEAR(mean_of(force) / mean_of(law), 1.0, 0.005) << "F0 x " << k;
    dp_mean.push_back(mean_of(dp));
  }
  const EhsaParams p = quiet_params();
  const double per_f0 = p.friction.seal_breakaway_n / p.actuator.area_1_m2;  // Pa per unit of k
  // The speed barely changes (the valve's flow gain sets it), so dP rises by dF0 / A. 3 %:
  // the pressure term c_p (p1 + p2) moves with the chamber pressures.
  EXPECT_NEAR((dp_mean[1] - dp_mean[0]) / (2.0 * per_f0), 1.0, 0.03);
  EXPECT_NEAR((dp_mean[2] - dp_mean[0]) / (5.0 * per_f0), 1.0, 0.03);
}

// Null-bias drift (the torque motor's magnetic null moving: seed 000 sec. 3, "misalignment and
// air gaps"): in closed loop at hold the controller cancels it, so the current at null moves by
// minus the drift. The land overlap u leaves a band of spool positions with no flow, so the
// current at hold lies within +/- |u| / G of -b, G the valve's static spool gain (m/A) from the
// balance above: that band is the tolerance.
TEST(ValveFaults, NullBiasDriftMovesTheHoldCurrentByMinusTheDrift) {
  const EhsaParams p0 = quiet_params();
  ValveRig rig(p0.servovalve);
  const double gain_m_a = static_spool_m(rig.constants(), 0.004) / 0.004;
  const double band_a = std::fabs(p0.servovalve.underlap_m) / gain_m_a;
  for (double bias : {0.0, 0.5e-3, -1.0e-3}) {
    EhsaParams p = quiet_params();
    p.servovalve.null_bias_a = bias;
    EhsaPlant plant(p, 9);
    PlantInputs in;  // closed loop, hold at mid-stroke, on the ground
    std::vector<double> cur;
    for (int s = 0; s < 3000; ++s) {
      plant.step(in);
      if (s >= 2500) cur.push_back(plant.truth().current_cmd_a);
    }
    std::printf("bias %+.2f mA: hold current %+.4f mA (band +/- %.3f mA)\n", bias * 1e3,
                mean_of(cur) * 1e3, band_a * 1e3);
    EXPECT_NEAR(mean_of(cur), -bias, band_a) << "bias " << bias;
  }
}
