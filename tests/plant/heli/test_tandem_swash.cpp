// Tandem-actuator pieces (tandem.hpp), the swash plate (swash_plate.hpp) and the rotor loads /
// frame vibration (rotor_loads.hpp): HELICOPTER.md sec. 6 checks 24, 26-28, 31-35.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "ehsa/core/rng.hpp"
#include "ehsa/plant/components/dual.hpp"
#include "ehsa/plant/components/rotor_loads.hpp"
#include "ehsa/plant/components/swash_plate.hpp"
#include "ehsa/plant/components/tandem.hpp"

using namespace ehsa::plant;

namespace {
constexpr double kMu40 = 0.01204;  // Pa s: 14 cSt x 860 kg/m^3 (HELICOPTER.md 3.1 prints 0.0120)
constexpr double kDeg = M_PI / 180.0;
}  // namespace

// Check 24: stall force 2 A (p_s - p_r) = 81.2 kN on the MRA (A 20 cm^2, 20.7 / 0.4 MPa), 40.6 kN
// with one half depressurised (both its chambers at return). Exact products.
TEST(TandemTest, StallForceOfBothHalvesAndOfOne) {
  const double a = 20e-4, ps = 20.7e6, pr = 0.4e6;
  EXPECT_NEAR(tandem_piston_force(ps, pr, ps, pr, a, a, a, a), 81.2e3, 1e-6);
  EXPECT_NEAR(tandem_piston_force(ps, pr, pr, pr, a, a, a, a), 40.6e3, 1e-6);
  // Eq. (9) sign convention: chambers 1 and 3 extend, 2 and 4 retract.
  EXPECT_LT(tandem_piston_force(pr, ps, pr, ps, a, a, a, a), 0.0);
}

// Check 26: at mid-stroke sum beta A^2 / V = 1.48e8 N/m (beta 1.2 GPa, V = 30 + 100 cm^3); on
// 100 kg rigid 193 Hz; in series with the rod end (2e8) and the joint (1e8) 4.59e7 N/m, 108 Hz
// (3-digit figures). Off centre the stiffness rises (1/V_ext + 1/V_ret convex).
TEST(TandemTest, HydraulicStiffnessAndModes) {
  const double k = tandem_hydraulic_stiffness(1.2e9, 20e-4, 30e-6, 0.05, 0.0);
  EXPECT_NEAR(k / 1e8, 1.48, 0.005);
  EXPECT_NEAR(std::sqrt(k / 100.0) / (2 * M_PI), 193.0, 0.5);
  const double ks = 1.0 / (1.0 / k + 1.0 / 2e8 + 1.0 / 1e8);
  EXPECT_NEAR(ks / 1e7, 4.59, 0.005);
  EXPECT_NEAR(std::sqrt(ks / 100.0) / (2 * M_PI), 108.0, 0.5);
  EXPECT_GT(tandem_hydraulic_stiffness(1.2e9, 20e-4, 30e-6, 0.05, 0.03), k);
}

// Check 27: eq. (12) against HELICOPTER.md 3.1's table (MRA piston seal D 60 mm, W 2 mm, mu
// 0.01204): worn-gap term 5.2e-15 at 2 um, 8.2e-14 at 5 um, 2.42e-13 at 7.19 um (the 0.30 l/min
// failure at 20.7 MPa), 6.5e-13 at 10 um (half a unit of the last digit: 1 % for the 2-digit
// figures, 0.5 % for 2.42).
// The healthy term adds k0 mu_40/mu.
TEST(TandemTest, WornGapLeakageFollowsEquation12) {
  const SealParams s = reference_piston_seal();
  auto worn_k = [&](double h) {
    return seal_leak_coef(s, 1.0, kMu40, h * M_PI * s.diameter_m * s.width_m) - s.healthy_k_m3_s_pa;
  };
  EXPECT_NEAR(worn_k(2e-6) / 5.2e-15, 1.0, 0.01);
  EXPECT_NEAR(worn_k(5e-6) / 8.2e-14, 1.0, 0.01);
  EXPECT_NEAR(worn_k(7.19e-6) / 2.42e-13, 1.0, 0.005);
  EXPECT_NEAR(worn_k(10e-6) / 6.5e-13, 1.0, 0.01);
  EXPECT_NEAR(worn_k(7.19e-6) * 20.7e6 * 60000.0, 0.30, 0.002);
  // Failure volume h pi D W = 2.7 mm^3; the gap inverts it.
  EXPECT_NEAR(7.19e-6 * M_PI * s.diameter_m * s.width_m * 1e9, 2.71, 0.01);
  EXPECT_NEAR(seal_gap_m(s, 2.71e-9), 7.19e-6, 0.01e-6);
  // Healthy term scales with mu_40/mu; the worn one with 1/mu.
  EXPECT_DOUBLE_EQ(seal_leak_coef(s, 0.5, kMu40, 0.0), 0.5 * s.healthy_k_m3_s_pa);
  EXPECT_NEAR(seal_leak_coef(s, 1.0, 2 * kMu40, 2.71e-9) - s.healthy_k_m3_s_pa, 0.5 * worn_k(7.19e-6), 1e-15);
}

// Check 28: eq. (11) at constant P_s and v integrates to V = (K_w/H) P_s pi D W s: 9.0e-13 m^3
// per 30 m at 1885 N (P_s 5 MPa: dp = 2 MPa / 0.7 over P_0 3 MPa) with 1.6e-17. 30 m at 10 mm/s
// in 3000 steps of 1 s: the rectangle rule is exact for a constant rate (round-off 1e-12).
TEST(TandemTest, ArchardWearIntegratesToTheClosedForm) {
  const SealParams s = reference_piston_seal();
  const double dp = (5.0e6 - s.contact_p0_pa) / s.contact_kappa;
  double v = 0.0;
  for (int i = 0; i < 3000; ++i) v += seal_wear_rate_m3_s(s, (i % 2 ? 1 : -1) * 0.01, dp) * 1.0;
  EXPECT_NEAR(v / (1.6e-17 * 5.0e6 * M_PI * 0.06 * 0.002 * 30.0), 1.0, 1e-12);
  EXPECT_NEAR(5.0e6 * M_PI * 0.06 * 0.002, 1885.0, 0.5);
  EXPECT_NEAR(v / 9.0e-13, 1.0, 0.01);
}

// Equalisation: the two currents move apart by K_eq (dP_a - dP_b) and keep their mean.
TEST(TandemTest, EqualisationSplitsTheCurrentAboutTheCommand) {
  const EqualisedCurrents c = equalised_currents(2e-3, 1e-9, 3e6, 1e6);
  EXPECT_NEAR(c.a, 2e-3 - 1e-3, 1e-15);
  EXPECT_NEAR(c.b, 2e-3 + 1e-3, 1e-15);
  EXPECT_NEAR(0.5 * (c.a + c.b), 2e-3, 1e-15);
}

// Check 31: fore/aft/lateral at R 0.25 m, z = (+10, -10, 0) mm: h = 0, theta_lon = atan(0.04) =
// 2.291 deg, theta_lat = 0 (round-off of the 3 x 3 solve: 1e-12).
TEST(SwashPlateTest, ForeAftLateralUnmix) {
  const SwashPlateParams p;
  const SwashPose s = swash_unmix(p, {0.010, -0.010, 0.0});
  EXPECT_NEAR(s.heave_m, 0.0, 1e-12);
  EXPECT_NEAR(s.lon_rad, std::atan(0.04), 1e-12);
  EXPECT_NEAR(s.lon_rad / kDeg, 2.291, 0.0005);
  EXPECT_NEAR(s.lat_rad, 0.0, 1e-12);
}

// Check 32: 120-degree layout, z = (5, 5, -10) mm: h = mean = 0, slope (2/(3R)) sum z_i cos
// psi_i = 0.040, lateral slope (2/(3R)) sum z_i sin psi_i = 0.
TEST(SwashPlateTest, Layout120Unmix) {
  const SwashPlateParams p = swash_plate_120();
  const std::array<double, 3> z{0.005, 0.005, -0.010};
  const SwashPose s = swash_unmix(p, z);
  EXPECT_NEAR(s.heave_m, (z[0] + z[1] + z[2]) / 3.0, 1e-12);
  double sc = 0.0, ss = 0.0;
  for (int i = 0; i < 3; ++i) {
    sc += z[static_cast<std::size_t>(i)] * std::cos(p.azimuth_rad[static_cast<std::size_t>(i)]);
    ss += z[static_cast<std::size_t>(i)] * std::sin(p.azimuth_rad[static_cast<std::size_t>(i)]);
  }
  EXPECT_NEAR(std::tan(s.lon_rad), 2.0 / (3.0 * p.radius_m) * sc, 1e-12);
  EXPECT_NEAR(std::tan(s.lon_rad), 0.040, 1e-12);
  EXPECT_NEAR(std::tan(s.lat_rad), 2.0 / (3.0 * p.radius_m) * ss, 1e-12);
}

// Check 33: mixing then unmixing returns the pose to round-off, both layouts, 50 random poses.
TEST(SwashPlateTest, MixThenUnmixIsTheIdentity) {
  ehsa::core::Rng rng(7);
  for (const SwashPlateParams& p : {SwashPlateParams{}, swash_plate_120()}) {
    for (int k = 0; k < 50; ++k) {
      const SwashPose in{0.04 * (rng.uniform() - 0.5), 0.2 * (rng.uniform() - 0.5), 0.2 * (rng.uniform() - 0.5)};
      const SwashPose out = swash_unmix(p, swash_mix(p, in));
      EXPECT_NEAR(out.heave_m, in.heave_m, 1e-14);
      EXPECT_NEAR(out.lon_rad, in.lon_rad, 1e-13);
      EXPECT_NEAR(out.lat_rad, in.lat_rad, 1e-13);
    }
  }
}

// Checks 34-35: a central vertical load F splits F/3 on the 120-degree layout and F/2 fore and
// aft, 0 lateral on fore/aft/lateral (the lateral rod carries only the roll moment M/R); a
// collective-only command moves all rods equally with zero angles.
TEST(SwashPlateTest, StaticsAndCollectiveOnly) {
  const double f = 30e3;
  const auto f120 = swash_static_forces(swash_plate_120(), f, 0.0, 0.0);
  for (double fi : f120) EXPECT_NEAR(fi, f / 3.0, 1e-9);
  const SwashPlateParams fal;
  const auto ffal = swash_static_forces(fal, f, 0.0, 0.0);
  EXPECT_NEAR(ffal[0], f / 2.0, 1e-9);
  EXPECT_NEAR(ffal[1], f / 2.0, 1e-9);
  EXPECT_NEAR(ffal[2], 0.0, 1e-9);
  const auto roll = swash_static_forces(fal, 0.0, 0.0, 500.0);
  EXPECT_NEAR(roll[2], 500.0 / fal.radius_m, 1e-9);
  for (const SwashPlateParams& p : {fal, swash_plate_120()}) {
    const auto z = swash_mix(p, {0.012, 0.0, 0.0});
    for (double zi : z) EXPECT_NEAR(zi, 0.012, 1e-15);
  }
}

// The plate's dynamics in equilibrium: the static rod forces of a load give zero acceleration.
TEST(SwashPlateTest, StaticForcesAreAnEquilibriumOfTheDynamics) {
  const SwashPlateParams p = swash_plate_120();
  const auto f = swash_static_forces(p, 30e3, -400.0, 250.0);
  const double x[6] = {0.01, 0.02, -0.01, 0.0, 0.0, 0.0};
  double dx[6];
  swash_plate_rhs(p, x, f.data(), 30e3, -400.0, 250.0, dx);
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(dx[i], 0.0, 1e-9);
}

// Rotor loads: the N_b/rev term averages out over whole periods (mean = steady + k_h h to the
// modulation's residual), amplitude A_osc, frequency N_b Omega = 17.2 Hz; the frame moves at
// 0.2 g (A_v (2 pi f)^2 = 1.96 m/s^2); the same seed repeats every value, another does not.
TEST(RotorLoadTest, SteadyPlusNbRevAndSeededRepeatability) {
  RotorLoadParams p;
  p.modulation_cv = 0.0;
  p.broadband_sd_m = 0.0;
  ehsa::core::Rng rng(11);
  RotorLoadGenerator g(p, rng);
  EXPECT_NEAR(g.nbrev_hz(), 17.2, 1e-12);
  const double dt = 1.0 / (17.2 * 100.0);  // 100 samples per period
  double sum = 0.0, hi = -1e9, lo = 1e9, amax = 0.0;
  const int n = 100 * 172;                   // 172 whole periods (10 s)
  for (int k = 1; k <= n; ++k) {
    g.step(k * dt, dt, rng);
    const double f = g.plate_load(0.005, 0.0, 0.0).force_n;
    sum += f;
    hi = std::max(hi, f);
    lo = std::min(lo, f);
    amax = std::max(amax, std::abs(g.frame().pos_m));
  }
  EXPECT_NEAR(sum / n, p.steady_force_n + p.heave_gain_n_m * 0.005, 1e-6);
  EXPECT_NEAR(0.5 * (hi - lo), p.oscillatory_force_n, p.oscillatory_force_n * 5e-4);  // sampling of the peak: 1 - cos(pi/100)
  // Peak of the sampled sine: 1 - cos(pi / 100) = 5e-4 below the amplitude; 1.7e-4 m is 0.2 g to
  // 2 digits (0.2024).
  EXPECT_NEAR(amax, p.vibration_amplitude_m, p.vibration_amplitude_m * 5e-4);
  EXPECT_NEAR(amax * std::pow(2 * M_PI * 17.2, 2) / 9.80665, 0.2, 0.005);
  auto draw = [](std::uint64_t seed) {
    RotorLoadParams q;
    ehsa::core::Rng r(seed);
    RotorLoadGenerator gen(q, r);
    double acc = 0.0;
    for (int k = 1; k <= 1000; ++k) {
      gen.step(k * 1e-3, 1e-3, r);
      acc += gen.plate_load(0.0, 0.01, -0.01).force_n + 1e6 * gen.frame().pos_m;
    }
    return acc;
  };
  EXPECT_EQ(draw(5), draw(5));
  EXPECT_NE(draw(5), draw(6));
  // Tilt moments oppose the tilt.
  EXPECT_LT(g.plate_load(0.0, 0.01, 0.0).lon_n_m, 0.0);
}

// The frame's broadband part is a quadratic B-spline on the draws: position and speed are
// continuous at every sample instant (to round-off of the 1e-4 m values: 1e-15 m, 1e-12 m/s
// after the 1/dt of the speed), where the former linear interpolation stepped the speed; the
// knot rms is sd sqrt((1 + a)/2) with a = exp(-dt/tau) (20 000 samples of a process with 5
// correlated samples: 3 % statistical tolerance).
TEST(RotorLoadTest, BroadbandFrameMotionIsContinuousInPositionAndSpeed) {
  RotorLoadParams p;
  p.vibration_amplitude_m = 0.0;
  ehsa::core::Rng rng(3);
  RotorLoadGenerator g(p, rng);
  const double dt = 1e-3;
  g.step(0.0, dt, rng);
  FrameSegment prev = g.frame_segment();
  double max_dv = 0.0, max_dx = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int k = 1; k <= n; ++k) {
    g.step(k * dt, dt, rng);
    const FrameSegment& cur = g.frame_segment();
    const FrameMotion a = prev.at(k * dt), b = cur.at(k * dt);
    max_dx = std::max(max_dx, std::abs(a.pos_m - b.pos_m));
    max_dv = std::max(max_dv, std::abs(a.vel_m_s - b.vel_m_s));
    sum2 += b.pos_m * b.pos_m;
    prev = cur;
  }
  EXPECT_LT(max_dx, 1e-15);
  EXPECT_LT(max_dv, 1e-12);
  const double a = std::exp(-dt / p.broadband_time_s);
  EXPECT_NEAR(std::sqrt(sum2 / n), p.broadband_sd_m * std::sqrt(0.5 * (1.0 + a)), 0.03 * p.broadband_sd_m);
}
