#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ehsa/plant/components/dual.hpp"
#include "valve_rig.hpp"

using namespace ehsa::plant;
using ehsa::plant::test::ValveRig;
using S = ServoValveState;

namespace {
constexpr double kLpm = 6.0e4;  // l/min per m^3/s
constexpr double kPs = 20.7e6, kPr = 0.4e6;

ServoValveParams no_bias() {
  ServoValveParams s;
  s.null_bias_a = 0.0;  // the rating is defined about the hydraulic null
  return s;
}

// Steady state of the valve at constant current with the ports held at p1, p2.
struct Steady {
  std::vector<double> x;
  ServoValveFlows<double> f;
};
Steady settle(ValveRig& rig, double current_a, double p1, double p2) {
  rig.set_ports(p1, p2);
  rig.set_current([current_a](double) { return current_a; });
  CvodeIntegrator in(rig, rig.null_state(), 0.0, ValveRig::tight());
  in.advance_to(0.05);  // 50 ms: about 40 time constants of the 140 Hz valve
  return {in.state(), rig.flows(0.05, in.state())};
}
}  // namespace

// PHYSICS.md: Q_R = 15 l/min at 7 MPa total valve drop (3.5 MPa per land) at 10 mA. K_t is
// tagged [D] from exactly this point; the 0.2 % tolerance covers its 3-digit rounding.
TEST(ServoValveTest, RatedCurrentGivesRatedFlowAtSevenMpaDrop) {
  ValveRig rig(no_bias());
  const double pm = 0.5 * (kPs + kPr), pl = (kPs - kPr) - 7.0e6;
  const auto st = settle(rig, 0.010, pm + 0.5 * pl, pm - 0.5 * pl);
  EXPECT_NEAR(st.f.q1 * kLpm, 15.0, 0.03);
  EXPECT_NEAR(st.f.q2, -st.f.q1, 1e-12);  // symmetric valve, symmetric ports
}

// Away from null each path has two turbulent lands in series, each taking half the drop:
// Q = C_d w x_s sqrt((ps - pr - pL) / rho). The 1 % tolerance covers the covered lands'
// clearance flow (c_r^2 / (4 x_s), 0.05 % here) and the laminar blend (p_tr << dp).
TEST(ServoValveTest, OpenValveFlowFollowsTheOrificeLawOfTheSpoolOpening) {
  const ServoValveParams s = no_bias();
  ValveRig rig(s);
  const double pm = 0.5 * (kPs + kPr);
  const auto st = settle(rig, 0.007, pm, pm);
  const double xs = st.x[S::kSpool];
  const double expected = s.orifice_cd * s.area_gradient_m * xs *
                          std::sqrt((kPs - kPr) / rig.fluid().density_kg_m3);
  EXPECT_NEAR(st.f.q1 / expected, 1.0, 0.01);
}

// Blocked ports (Q1 = Q2 = 0) near null, where the clearance flow is laminar: each land passes
// C h^2 dp, h = (x + sqrt(x^2 + c_r^2)) / 2, so d p1 / d x_s = (ps - pr) / c_r and the load
// pressure gain is 2 (ps - pr) / c_r. 3 %: the laminar blend's (1 + (dp / p_tr)^2)^(1/4) term
// at dp = 10 MPa, p_tr = 9e7 Pa, and the finite spool step.
TEST(ServoValveTest, BlockedPortPressureGainMatchesTheLaminarNullLimit) {
  const ServoValveParams s = no_bias();
  ValveRig rig(s);
  auto blocked_p1 = [&](double xs) {
    // Solve Q1(p1) = 0 by bisection with the spool held at xs (p2 does not enter Q1).
    std::vector<double> x = rig.null_state();
    x[S::kSpool] = xs;
    double lo = kPr, hi = kPs;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      rig.set_ports(mid, mid);
      (rig.flows(0.0, x).q1 > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const double dx = 1.0e-8;
  const double gain_p1 = (blocked_p1(dx) - blocked_p1(-dx)) / (2.0 * dx);
  const double expected_load_gain = 2.0 * (kPs - kPr) / s.radial_clearance_m;
  EXPECT_NEAR(2.0 * gain_p1 / expected_load_gain, 1.0, 0.03);
}

// PHYSICS.md: null (tare) leakage 0.3-0.7 l/min at supply: pilot stage plus main-stage
// clearance flow with the ports blocked at the null pressure.
TEST(ServoValveTest, NullLeakageLiesInTheReferenceRange) {
  ValveRig rig(no_bias());
  const double pm = 0.5 * (kPs + kPr);
  const auto st = settle(rig, 0.0, pm, pm);
  const double total = (st.f.q_supply_main + st.f.q_pilot) * kLpm;
  EXPECT_GT(total, 0.3);
  EXPECT_LT(total, 0.7);
  EXPECT_GT(st.f.q_supply_main, 0.0);  // the spool's clearance contributes, not only the pilot
}

// PHYSICS.md: servo-valve dynamics about 100-150 Hz. The -3 dB frequency of spool position per
// current (25 % of rated current, the usual catalogue amplitude: the pilot flow limits the
// spool speed, so the small-signal figure is higher; ports at null pressure) is found by log interpolation between
// measured points; the range itself is the tolerance.
TEST(ServoValveTest, SpoolResponseBandwidthLiesInTheReferenceRange) {
  ValveRig rig(no_bias());
  const double pm = 0.5 * (kPs + kPr);
  rig.set_ports(pm, pm);
  auto gain_at = [&](double f_hz) {
    const double amp = 0.0025, w = 2.0 * M_PI * f_hz;
    rig.set_current([=](double t) { return amp * std::sin(w * t); });
    CvodeIntegrator in(rig, rig.null_state(), 0.0, ValveRig::tight());
    const double period = 1.0 / f_hz;
    in.advance_to(std::max(5.0 * period, 0.03));
    const double t0 = in.time_s();
    const int per = 200, cycles = 4;
    double c = 0.0, s = 0.0;
    for (int k = 1; k <= per * cycles; ++k) {
      const double t = t0 + k * period / per;
      in.advance_to(t);
      c += in.state()[S::kSpool] * std::cos(w * t);
      s += in.state()[S::kSpool] * std::sin(w * t);
    }
    return 2.0 * std::hypot(c, s) / (per * cycles) / amp;
  };
  const double g0 = gain_at(2.0);
  double f_prev = 50.0, db_prev = 20.0 * std::log10(gain_at(f_prev) / g0);
  double f3 = -1.0;
  for (double f = 75.0; f <= 300.0; f += 25.0) {
    const double db = 20.0 * std::log10(gain_at(f) / g0);
    if (db < -3.0) {
      f3 = f_prev * std::pow(f / f_prev, (-3.0 - db_prev) / (db - db_prev));
      break;
    }
    f_prev = f;
    db_prev = db;
  }
  EXPECT_GE(f3, 100.0);
  EXPECT_LE(f3, 150.0);
  std::printf("spool -3 dB at %.1f Hz\n", f3);
}

// Magnet degradation: K_t ~ s and K_m ~ s^2 (Merritt), and the spool opening is set by the
// torque balance K_t i = K_w (r + b) x_s + small terms, so s = 0.8 gives 0.8 of the opening.
// 2 %: the armature-stiffness and nozzle-reaction torques (about 8 % of K_t i) change with s.
TEST(ServoValveTest, WeakerMagnetReducesTheSpoolOpeningProportionally) {
  ServoValveParams weak = no_bias();
  weak.magnet_strength = 0.8;
  ValveRig a(no_bias()), b(weak);
  const double pm = 0.5 * (kPs + kPr), pl = 6.0e6;
  const double xa = settle(a, 0.008, pm + 0.5 * pl, pm - 0.5 * pl).x[S::kSpool];
  const double xb = settle(b, 0.008, pm + 0.5 * pl, pm - 0.5 * pl).x[S::kSpool];
  EXPECT_NEAR(xb / xa, 0.8, 0.016);
}

namespace {
// Everything the valve returns at one point, for a port-pressure type P (double: a held
// supply; Dual: supply and return as variables).
template <class T, class P>
std::array<T, 11> valve_outputs(const ServoValveConst& c, const std::vector<double>& x,
                                const P& ps, const P& pr, double p1, double p2) {
  T xs[S::kCount];
  for (int i = 0; i < S::kCount; ++i) xs[i] = T(x[static_cast<std::size_t>(i)]);
  T dx[S::kCount];
  ServoValveFlows<T> f;
  servovalve_rhs(c, 0.004, xs, ps, pr, T(p1), T(p2), dx, f);
  return {dx[0], dx[1], dx[2], dx[3], dx[4], dx[5], dx[6], f.q1, f.q2, f.q_supply, f.q_return};
}
}  // namespace

// The supply and return pressures are port arguments the Jacobian sees: dq/dp_s and dq/dp_r
// (and the pilot pressures' and the spool's derivatives) from duals against central
// differences. The valve is smooth in both pressures (signed roots with a transition
// pressure), so with h = 20 kPa the O(h^2) truncation is below 1e-6 of each row's largest
// derivative times h; at the spool positions open either way and at null (laminar lands).
TEST(ServoValveTest, PortJacobianMatchesFiniteDifferencesForSupplyAndReturnPressure) {
  ValveRig rig(no_bias());
  const ServoValveConst& c = rig.constants();
  const double ps = rig.supply_pa(), pr = rig.return_pa();
  using D = Dual<2>;
  for (double spool : {1.2e-4, -6.0e-5, 0.0}) {
    std::vector<double> x = rig.null_state();
    x[S::kSpool] = spool;
    x[S::kSpoolVel] = 0.02;
    x[S::kTheta] = 2.0e-4;
    x[S::kPa] += 0.3e6;
    x[S::kPb] -= 0.2e6;
    const double p1 = 12.0e6, p2 = 7.5e6;
    const auto exact = valve_outputs<D>(c, x, D::variable(ps, 0), D::variable(pr, 1), p1, p2);
    const auto held = valve_outputs<double>(c, x, ps, pr, p1, p2);
    const double h = 2.0e4;
    const auto sp = valve_outputs<double>(c, x, ps + h, pr, p1, p2);
    const auto sm = valve_outputs<double>(c, x, ps - h, pr, p1, p2);
    const auto rp = valve_outputs<double>(c, x, ps, pr + h, p1, p2);
    const auto rm = valve_outputs<double>(c, x, ps, pr - h, p1, p2);
    for (std::size_t row = 0; row < exact.size(); ++row) {
      // A held supply (P = double) computes the same values as the dual ports.
      EXPECT_EQ(exact[row].v, held[row]) << "row " << row;
      const double fd_s = (sp[row] - sm[row]) / (2.0 * h);
      const double fd_r = (rp[row] - rm[row]) / (2.0 * h);
      const double scale = std::fmax(std::fabs(exact[row].d[0]), std::fabs(exact[row].d[1]));
      EXPECT_NEAR(exact[row].d[0], fd_s, 1e-6 * scale + 1e-300) << "d/dps row " << row << " spool " << spool;
      EXPECT_NEAR(exact[row].d[1], fd_r, 1e-6 * scale + 1e-300) << "d/dpr row " << row << " spool " << spool;
    }
    // Each side sees its own port only (the pilot and load pressures are states here), and
    // both derivatives are there (the test is not vacuous).
    EXPECT_GT(exact[9].d[0], 0.0);   // more supply pressure, more supply flow
    EXPECT_EQ(exact[9].d[1], 0.0);
    EXPECT_LT(exact[10].d[1], 0.0);  // more return pressure, less return flow
    EXPECT_EQ(exact[10].d[0], 0.0);
    EXPECT_GT(exact[S::kPa].d[0], 0.0);  // the pilot inlets fill from the supply
  }
}

// Continuity of the valve as a node sees it: in a steady state the pilot volumes do not
// compress, so what the supply port delivers leaves through the return port and the load
// ports, q_s - q_r = q1 + q2 (here with a load drop, q1 = -q2 != 0). 1e-6: the settling
// residual of the pilot pressures after 50 ms.
TEST(ServoValveTest, SupplyAndReturnFlowsBalanceTheLoadFlowsInASteadyState) {
  ValveRig rig(no_bias());
  const double pm = 0.5 * (kPs + kPr);
  const auto st = settle(rig, 0.006, pm + 2.0e6, pm - 2.0e6);
  EXPECT_GT(std::fabs(st.f.q1), 1e-4);
  EXPECT_NEAR(st.f.q_supply - st.f.q_return, st.f.q1 + st.f.q2, 1e-6 * st.f.q_supply);
  EXPECT_GT(st.f.q_supply, st.f.q_supply_main);  // the pilot inlets draw from the supply too
  EXPECT_GT(st.f.q_return, st.f.q_pilot);        // the main stage returns through the lands
}
