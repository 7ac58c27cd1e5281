// The sleeve / rod / rod-end mechanics component (components/mechanics.hpp): its dual Jacobian
// against central finite differences, with respect to its states and to every input (piston
// force, friction, load port, moving frame), and closed-form static force balances.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "ehsa/plant/components/dual.hpp"
#include "ehsa/plant/components/mechanics.hpp"

using namespace ehsa::plant;
using S = SleeveRodState;

namespace {

constexpr double kG = 9.80665;

// Variables of the component: 4 states, then piston force, friction, port position and
// speed, frame position and speed.
constexpr int kVars = 10;
using D = Dual<kVars>;

SleeveRodConst reference() {
  SleeveRodConst c;  // the EHSA's values (MechanicsParams defaults)
  c.sleeve_mass_kg = 10.0;
  c.rod_mass_kg = 5.0;
  c.mount_stiffness_n_m = 1.0e8;
  c.mount_damping_n_s_m = 3.0e3;
  c.rod_end_stiffness_n_m = 3.0e8;
  c.rod_end_damping_n_s_m = 3.0e3;
  c.stop_stiffness_n_m = 1.0e9;
  c.stop_damping_n_s_m = 1.0e5;
  c.half_stroke_m = 0.025;
  return c;
}

// The 4 derivatives and the rod-end force at a point of the 10 variables, on a moving frame
// with gravity along the axis (the most general form).
template <class T>
std::array<T, 5> evaluate(const SleeveRodConst& c, const std::array<T, kVars>& v, double g) {
  const T x[4] = {v[0], v[1], v[2], v[3]};
  const MovingFrame<T> frame{v[8], v[9], g};
  const SleeveRodMotion<T> rel = sleeve_rod_motion(x);
  T dx[4];
  SleeveRodForces<T> f;
  sleeve_rod_rhs(c, frame, x, rel, v[4], v[5], v[6], v[7], dx, f);
  return {dx[0], dx[1], dx[2], dx[3], f.rod_end};
}

void expect_jacobian_matches_fd(const std::array<double, kVars>& at, double g) {
  const SleeveRodConst c = reference();
  std::array<D, kVars> vd;
  for (int i = 0; i < kVars; ++i) vd[static_cast<std::size_t>(i)] = D::variable(at[static_cast<std::size_t>(i)], i);
  const auto out = evaluate(c, vd, g);
  // Per-variable step: 1e-6 of its magnitude (state scales as in EhsaModel::state_scale).
  const std::array<double, kVars> scale = {1e-3, 0.1, 1e-2, 0.1, 1e4, 1e3, 1e-2, 0.1, 1e-3, 0.1};
  for (int col = 0; col < kVars; ++col) {
    const double h = 1e-6 * scale[static_cast<std::size_t>(col)];
    auto p = at, m = at;
    p[static_cast<std::size_t>(col)] += h;
    m[static_cast<std::size_t>(col)] -= h;
    const auto fp = evaluate(c, p, g);
    const auto fm = evaluate(c, m, g);
    for (int row = 0; row < 5; ++row) {
      const double fd = (fp[static_cast<std::size_t>(row)] - fm[static_cast<std::size_t>(row)]) / (2.0 * h);
      const double exact = out[static_cast<std::size_t>(row)].d[col];
      // The component is linear within each stop branch: central differences are exact up
      // to the round-off of the function values, about 10 eps |f| / (2 h).
      const double roundoff = 10.0 * 2.2e-16 *
                              (std::fabs(fp[static_cast<std::size_t>(row)]) + std::fabs(fm[static_cast<std::size_t>(row)])) / (2.0 * h);
      const double tol = 1e-9 * std::fabs(exact) + roundoff;
      EXPECT_NEAR(exact, fd, tol) << "row " << row << " col " << col;
    }
  }
}

}  // namespace

// In the free stroke and on either end stop (the stop branch adds a spring and a damper on
// the relative motion): every partial derivative, states and inputs.
TEST(MechanicsTest, DualJacobianMatchesFiniteDifferencesInAndOutOfTheStops) {
  // sleeve pos/vel, rod pos/vel, piston, friction, port pos/vel, frame pos/vel
  expect_jacobian_matches_fd({2e-5, 0.01, 0.004, 0.05, 2.0e4, 350.0, 0.0039, 0.048, 1e-5, -0.02}, -kG);
  expect_jacobian_matches_fd({1e-4, -0.02, 0.0262, 0.01, 5.0e4, 200.0, 0.026, 0.0, 0.0, 0.0}, 0.0);
  expect_jacobian_matches_fd({-1e-4, 0.03, -0.0265, -0.01, -4.0e4, -150.0, -0.0262, 0.0, 3e-5, 0.01}, kG);
}

// Static balance, closed form: with piston force F, no friction, speeds zero, port and frame
// held, gravity g along the axis, the rest positions are
//   rod:    F - k_re (x_r - x_p) + m_r g = 0   ->  x_r = x_p + (F + m_r g) / k_re
//   sleeve: -F + k_m (y_h - y) + m_s g = 0     ->  y = y_h + (m_s g - F) / k_m
// and there every derivative vanishes (to round-off of the forces, 1e-9 relative).
TEST(MechanicsTest, StaticForceBalanceMatchesTheClosedForm) {
  const SleeveRodConst c = reference();
  const double force = 2.5e4, port = 0.003, frame = 2e-5;
  for (double g : {0.0, -kG, kG}) {
    const double x_rod = port + (force + c.rod_mass_kg * g) / c.rod_end_stiffness_n_m;
    const double y = frame + (c.sleeve_mass_kg * g - force) / c.mount_stiffness_n_m;
    const auto out = evaluate<double>(c, {y, 0.0, x_rod, 0.0, force, 0.0, port, 0.0, frame, 0.0}, g);
    EXPECT_NEAR(out[1], 0.0, 1e-9 * force / c.sleeve_mass_kg) << "g " << g;
    EXPECT_NEAR(out[3], 0.0, 1e-9 * force / c.rod_mass_kg) << "g " << g;
    EXPECT_EQ(out[0], 0.0);
    EXPECT_EQ(out[2], 0.0);
    // The rod end carries the piston force plus the rod's weight.
    EXPECT_NEAR(out[4], force + c.rod_mass_kg * g, 1e-9 * force);
  }
}

// On an end stop the stop spring carries the load: rod pressed at +stroke/2 + d with the port
// free (rod-end force zero) balances F = k_stop d.
TEST(MechanicsTest, EndStopHoldsThePistonForceAtItsSpringDeflection) {
  const SleeveRodConst c = reference();
  const double force = 1.0e5, d = force / c.stop_stiffness_n_m;
  const double x_rod = c.half_stroke_m + d;
  const double x[4] = {0.0, 0.0, x_rod, 0.0};
  const SleeveRodMotion<double> rel = sleeve_rod_motion(x);
  double dx[4];
  SleeveRodForces<double> f;
  sleeve_rod_rhs(c, FixedFrame{}, x, rel, force, 0.0, x_rod, 0.0, dx, f);
  EXPECT_NEAR(f.actuator, 0.0, 1e-9 * force);
  EXPECT_NEAR(dx[S::kRodVel], 0.0, 1e-9 * force / c.rod_mass_kg);
}

// The EHSA's fixed frame is the moving frame at rest without gravity: same value (the fixed
// form keeps the EHSA's original operation order, so it is not written as the general one).
TEST(MechanicsTest, FixedFrameEqualsAMovingFrameAtRest) {
  const SleeveRodConst c = reference();
  const double x[4] = {3e-5, 0.02, 0.004, -0.03};
  const SleeveRodMotion<double> rel = sleeve_rod_motion(x);
  double a[4], b[4];
  SleeveRodForces<double> fa, fb;
  sleeve_rod_rhs(c, FixedFrame{}, x, rel, 1.2e4, 300.0, 0.0039, -0.031, a, fa);
  sleeve_rod_rhs(c, MovingFrame<double>{0.0, 0.0, 0.0}, x, rel, 1.2e4, 300.0, 0.0039, -0.031, b, fb);
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(a[i], b[i]) << i;
  EXPECT_EQ(fa.rod_end, fb.rod_end);
}
