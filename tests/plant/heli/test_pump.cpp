// The 9-piston pump with its compensator (components/pump.hpp): HELICOPTER.md sec. 6 checks 1-8
// (zero-pressure flow, ripple, flow below cracking, static characteristic, dead-head, eta_v,
// shaft torque, yoke frequency) against closed forms, the dynamic checks on CVODE with an
// outlet node.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ehsa/plant/components/dual.hpp"
#include "ehsa/plant/components/pump.hpp"
#include "ehsa/plant/integrator.hpp"

using namespace ehsa::plant;

namespace {

constexpr double kLpm = 1.0 / 60000.0;  // m^3/s per l/min
constexpr double kDensity = 850.0;
constexpr double kBeta = 1.5e9;
constexpr double kCase = 3.0e5;

// Pump + outlet node of volume V draining through a laminar load conductance G (G = 0: outlet
// blocked). States: theta_d, theta_d', P_c, p_out.
class PumpRig : public OdeSystem {
 public:
  PumpRig(double volume_m3, double load_m3_s_pa) : v_(volume_m3), g_(load_m3_s_pa) {
    leak_ = pump_leakage_coef(p_, 1.0, 0.0);
    open_ = compensator_open_pressure_pa(p_, leak_, kCase);
  }
  int size() const override { return 4; }
  bool rhs(double, const double* x, double* dx) override {
    pump_rhs(p_, open_, kDensity, kBeta, x, x[3], kCase, dx);
    dx[3] = kBeta / v_ * (pump_delivery_m3_s(p_, leak_, x[0], x[3], kCase) - g_ * x[3]);
    return true;
  }
  bool jacobian(double, const double*, double*) override { return false; }
  bool has_jacobian() const override { return false; }

  // Steady state after t_end seconds from an empty outlet at full stroke.
  std::vector<double> settle(double t_end) {
    CvodeOptions o;
    o.rel_tol = 1e-9;
    o.abs_tol = {1e-9, 1e-6, 1.0, 1.0};
    o.max_steps = 200000;
    CvodeIntegrator in(*this, {0.0, 0.0, kCase, 1.0e5}, 0.0, o);
    in.advance_to(t_end);
    return in.state();
  }
  PumpParams p_;
  double leak_ = 0.0, open_ = 0.0;

 private:
  double v_, g_;
};

}  // namespace

// Check 1: D = 2 N A_p R_p tan(16 deg) = 6.567e-6 m^3, Q = D n = 5.473e-4 m^3/s (32.84 l/min),
// stated to 4 digits: the tolerance is that rounding.
TEST(PumpTest, ZeroPressureFlowAtFullStrokeIsDisplacementTimesSpeed) {
  const PumpParams p;
  EXPECT_NEAR(pump_displacement_m3_rev(p), 6.567e-6, 0.0005e-6);
  EXPECT_NEAR(pump_ideal_flow_m3_s(p), 5.473e-4, 0.0005e-4);
  EXPECT_NEAR(pump_delivery_m3_s(p, 5e-13, 0.0, 0.0, 0.0) / kLpm, 32.84, 0.005);
}

// Check 2: sum_i max(0, sin(alpha + 2 pi i / 9)) has mean 9/pi = 2.8648 and peak-to-peak
// (pi/18) tan(pi/36) = 1.527 % of the mean, fundamental 2 N n = 1500 Hz (the pattern repeats
// every 2 pi / 18 of shaft angle). Sampled at 36000 angles per revolution: the mean by the
// rectangle rule is good to O(h^2) = 1e-8 on this periodic sum with slope kinks; the extrema are
// found to (2 pi / 36000)^2 relative (1e-8), far below the 4-digit figures.
TEST(PumpTest, RippleHasTheOddPistonCountAmplitudeAndFrequency) {
  const PumpParams p;
  const int n = 36000;
  double sum = 0.0, lo = 1e9, hi = -1e9;
  for (int k = 0; k < n; ++k) {
    const double q = pump_ripple_flow_m3_s(p, 2.0 * M_PI * k / n);
    sum += q;
    lo = std::min(lo, q);
    hi = std::max(hi, q);
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean / pump_ideal_flow_m3_s(p), 1.0, 1e-8);
  EXPECT_NEAR((hi - lo) / mean, (M_PI / 18.0) * std::tan(M_PI / 36.0), 1e-6);
  EXPECT_NEAR((hi - lo) / mean, 0.01527, 0.000005);
  // Period 2 pi / 18: the same flow 20 deg later, not 10 deg later (unless at symmetric points).
  const double a = 0.123;
  EXPECT_NEAR(pump_ripple_flow_m3_s(p, a + 2.0 * M_PI / 18.0), pump_ripple_flow_m3_s(p, a), 1e-15);
  EXPECT_GT(std::abs(pump_ripple_flow_m3_s(p, a + M_PI / 18.0) - pump_ripple_flow_m3_s(p, a)), 1e-8);
  // Fundamental: 18 periods per revolution at 83.33 rev/s.
  EXPECT_NEAR(18.0 * p.shaft_speed_rad_s / (2.0 * M_PI), 1500.0, 0.01);
}

// Checks 3 and 6: below cracking the compensator holds full stroke and Q = D n - K_leak p:
// 32.25 l/min at 19.65 MPa (leak 0.59 l/min); eta_v = 0.981 at 20.68 MPa with 5e-13, 0.962 with
// 1e-12 (3-digit figures). Leakage scales with mu_40/mu and with the worn gap cubed.
TEST(PumpTest, LeakageBelowCrackingAndVolumetricEfficiency) {
  const PumpParams p;
  const double k = pump_leakage_coef(p, 1.0, 0.0);
  EXPECT_NEAR(pump_delivery_m3_s(p, k, 0.0, 19.65e6, 0.0) / kLpm, 32.25, 0.005);
  EXPECT_NEAR(k * 19.65e6 / kLpm, 0.59, 0.005);
  EXPECT_NEAR(pump_volumetric_efficiency(p, k, 20.68e6), 0.981, 0.0005);
  EXPECT_NEAR(pump_volumetric_efficiency(p, 1e-12, 20.68e6), 0.962, 0.0005);
  EXPECT_DOUBLE_EQ(pump_leakage_coef(p, 2.24, 0.0), 2.24 * k);
  EXPECT_NEAR(pump_leakage_coef(p, 1.0, p.wear_gap_ref_m), 8.0 * k, 1e-25);
}

// Check 7: D dp / (2 pi) = 20.5 N m at full flow and 19.65 MPa: 10.75 kW at 5000 rpm, hydraulic
// output 10.56 kW (the leak is the difference), 3-4 digit figures.
TEST(PumpTest, ShaftTorqueAndPower) {
  const PumpParams p;
  const double t = pump_shaft_torque_n_m(p, 1.0, 19.65e6);
  EXPECT_NEAR(t, 20.5, 0.05);
  EXPECT_NEAR(t * p.shaft_speed_rad_s / 1e3, 10.75, 0.01);
  EXPECT_NEAR(pump_delivery_m3_s(p, 5e-13, 0.0, 19.65e6, 0.0) * 19.65e6 / 1e3, 10.56, 0.01);
}

// Check 8: with P_c held the yoke is I theta'' + gamma theta' + k theta = const: the exact
// (dual) Jacobian of pump_rhs on (theta_d, theta_d') gives omega_n^2 = k / I (1414 rad/s) and
// 2 zeta omega_n = gamma / I, away from the stops (their contact terms are below 1e-12 there).
TEST(PumpTest, YokeSmallSignalFrequency) {
  const PumpParams p;
  using D = Dual<3>;
  const double th = 0.5 * p.max_angle_rad;
  const D x[3] = {D::variable(th, 0), D::variable(0.0, 1), D::variable(1.0e7, 2)};
  D dx[3];
  pump_rhs<D>(p, 21e6, kDensity, D(kBeta), x, D(20.5e6), D(kCase), dx);
  const double a21 = dx[1].d[0], a22 = dx[1].d[1];
  EXPECT_NEAR(std::sqrt(-a21), 1414.2, 0.1);
  EXPECT_NEAR(std::sqrt(p.yoke_stiffness_n_m_rad / p.yoke_inertia_kg_m2), 1414.2, 0.1);
  EXPECT_NEAR(-a22 / (2.0 * std::sqrt(-a21)), 0.707, 0.001);
  // P_c acts through A_c R_c / I.
  EXPECT_NEAR(dx[1].d[2], p.control_area_m2 * p.control_arm_m / p.yoke_inertia_kg_m2, 1e-9);
}

// Check 5: outlet blocked (1 l node), the compensator settles p_out at the dead-head pressure
// 20.684 MPa (3000 psi) with the displacement fraction K_leak p / (D n) = 1.89 % (check 4's zero
// net flow). The spool clamp (width 1e-3) and the smooth roots (p_t 1e4 Pa on >= 1.9 MPa) shift
// the steady point by < 100 Pa; CVODE at rel_tol 1e-9 after 0.4 s of settling (loop decay
// about 20 ms): the tolerance is 1 kPa (5e-5).
TEST(PumpTest, DeadHeadSettlesAtTheSpecifiedPressure) {
  PumpRig rig(1.0e-3, 0.0);
  const std::vector<double> x = rig.settle(0.4);
  EXPECT_NEAR(x[3], 20.684e6, 1.0e3);
  const double frac = (rig.p_.max_angle_rad - x[0]) / rig.p_.max_angle_rad;
  EXPECT_NEAR(frac, rig.leak_ * (x[3] - kCase) / pump_ideal_flow_m3_s(rig.p_), 1e-6);
  EXPECT_NEAR(frac, 0.0189, 0.0005);
  EXPECT_NEAR(x[1], 0.0, 1e-6);
}

// Check 4: with a load that settles below cracking the yoke stays on its full-stroke stop
// (penetration T_0 / k_stop = 7.5e-6 rad, 2.7e-5 of theta_max) and Q = D n - K p; in the
// regulated band the flow falls to zero between 19.65 and 20.684 MPa. Tolerance on the
// full-stroke flow: the stop penetration, 3e-5 relative.
TEST(PumpTest, StaticCharacteristicFullStrokeThenDroopToDeadHead) {
  const PumpParams p;
  const double k = pump_leakage_coef(p, 1.0, 0.0);
  const double p_target = 19.0e6;
  const double q_target = pump_ideal_flow_m3_s(p) - k * (p_target - kCase);
  PumpRig low(1.0e-3, q_target / p_target);
  const std::vector<double> x = low.settle(0.4);
  EXPECT_NEAR(x[3], p_target, p_target * 3e-5);
  EXPECT_NEAR(x[0], 0.0, 1e-5);
  // A load that would take 15 l/min at 20 MPa: the pump regulates inside the band.
  PumpRig mid(1.0e-3, 15.0 * kLpm / 20.0e6);
  const std::vector<double> y = mid.settle(0.4);
  EXPECT_GT(y[3], p.crack_pressure_pa);
  EXPECT_LT(y[3], p.deadhead_pressure_pa);
  const double q = pump_delivery_m3_s(p, k, y[0], y[3], kCase);
  EXPECT_NEAR(q, 15.0 * kLpm / 20.0e6 * y[3], 1e-9);
  // The steady de-stroke is the closed form of eq. (3)-(4) at rest: the bridge of two turbulent
  // orifices sets P_c, the spring balances it. Tolerance: the clamp and root smoothing, 1e-5.
  const double r = (y[3] - p.crack_pressure_pa) / (mid.open_ - p.crack_pressure_pa);
  const double a_in = r * p.spool_max_opening_m;
  const double a_out = (1.0 - r) * p.spool_max_opening_m + p.spool_bleed_m;
  const double pc = kCase + (y[3] - kCase) * a_in * a_in / (a_in * a_in + a_out * a_out);
  const double th = (pc * p.control_area_m2 * p.control_arm_m - p.yoke_preload_n_m) / p.yoke_stiffness_n_m_rad;
  EXPECT_NEAR(y[0] / th, 1.0, 1e-5);
  EXPECT_NEAR(y[2] / pc, 1.0, 1e-5);
}

// The control chamber below its cavitation floor p_m (pump_rhs's cavitation_floor_pa): a liquid
// chamber cannot pull on its piston, and a net outflow makes vapour, not a lower pressure. Found
// in a helicopter campaign life: a numerical undershoot to P_c ~ -7e9 Pa held the yoke 0.1 rad
// past its full-stroke stop (45 l/min against the geometry's 33) for the rest of the life.
TEST(PumpTest, CavitatingControlChamberNeitherPullsTheYokeNorFallsFurther) {
  const PumpParams p;
  const double leak = pump_leakage_coef(p, 1.0, 0.0);
  const double open = compensator_open_pressure_pa(p, leak, kCase);
  const double pm = 1.0e4;  // the fluid's min_pressure_pa
  // P_c at -10 bar, the yoke at full stroke moving fast towards de-stroke: the piston draws
  // more than the drain port's back-flow from the case refills, a net outflow.
  const double pc = -1.0e6;
  const double deep[3] = {0.0, 2000.0, pc};
  double dx[3], raw[3], dx_at_floor[3];
  pump_rhs(p, open, kDensity, kBeta, deep, 1.0e7, kCase, dx, pm);
  pump_rhs(p, open, kDensity, kBeta, deep, 1.0e7, kCase, raw);
  const double at_floor[3] = {0.0, 2000.0, pm};
  pump_rhs(p, open, kDensity, kBeta, at_floor, 1.0e7, kCase, dx_at_floor, pm);
  // Torque: as if P_c were at the floor. The soft floor gives p_m + p_m^2/(4 |P_c - p_m|) at
  // P_c and 1.5 p_m at p_m: the difference of the two, exact to rounding (1e-9).
  const double arm = p.control_area_m2 * p.control_arm_m;
  const double floor_deep = pm + 0.5 * (pc - pm + std::sqrt((pc - pm) * (pc - pm) + pm * pm));
  EXPECT_NEAR(dx[1] - dx_at_floor[1], (floor_deep - 1.5 * pm) * arm / p.yoke_inertia_kg_m2,
              1e-9 * std::fabs(dx_at_floor[1]));
  // Unfloored, the negative pressure pulls the yoke towards (and past) its full-stroke stop.
  EXPECT_LT(raw[1], dx[1] - 0.9 * std::fabs(pc) * arm / p.yoke_inertia_kg_m2);
  // Pressure: unfloored it falls; floored, the outflow's effect is gated down by 2.5e-5 (the
  // gate at -100 p_m), the inflow selector adds nothing, and the vapour pin pulls the state back
  // at soft_pos(-P_c, p_m) / tau: the rate is the pin's within the gated outflow (1e-4 of raw).
  ASSERT_LT(raw[2], 0.0);
  const double pin = 0.5 * (-pc + std::sqrt(pc * pc + pm * pm)) / kCavitationPinS;
  EXPECT_GT(dx[2], 0.0);
  EXPECT_NEAR(dx[2], pin, 1e-4 * std::fabs(raw[2]));
  // A state driven far below (the -2e10 Pa a campaign history reached without the pin) comes
  // back at least at |P_c| / tau (the compensator's inflow at 25 MPa adds to it): to the floor's
  // neighbourhood in a few tau, not in the ~1e4 s of the floor's refill alone.
  const double far[3] = {0.0, 0.0, -2.0e10};
  double dx_far[3];
  pump_rhs(p, open, kDensity, kBeta, far, 2.5e7, kCase, dx_far, pm);
  EXPECT_GE(dx_far[2], 2.0e10 / kCavitationPinS);
  // Compensator closed (p_out below its cracking): the drain's back-flow alone refills, and the
  // pin is still the floor of the rate.
  pump_rhs(p, open, kDensity, kBeta, far, 1.0e6, kCase, dx_far, pm);
  EXPECT_GE(dx_far[2], 2.0e10 / kCavitationPinS);
  // Well above the floor (10 bar) it changes nothing but the soft floor's own error:
  // p_m^2 / (4 P_c) = 25 Pa on 10 bar in the torque, a 1e-4 gate error in the flow.
  const double normal[3] = {0.1, 0.5, 1.0e6};
  double a[3], b[3];
  pump_rhs(p, open, kDensity, kBeta, normal, 2.0e7, kCase, a, pm);
  pump_rhs(p, open, kDensity, kBeta, normal, 2.0e7, kCase, b);
  EXPECT_NEAR(a[1], b[1], 30.0 * arm / p.yoke_inertia_kg_m2);
  EXPECT_NEAR(a[2], b[2], 1e-4 * std::fabs(b[2]));
}
