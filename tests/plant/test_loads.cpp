#include <gtest/gtest.h>

#include <cmath>

#include "ehsa/plant/components/loads.hpp"

using namespace ehsa::plant;

// Exact discrete first-order Dryden form: stationary sd is sigma for any T, lag-1 correlation
// a = exp(-V T / L). With T = 0.1 s, V = 100 m/s, L = 300 m: a = 0.967, effective sample count
// N (1 - a) / (1 + a) = 3.4e4 for N = 2e6, so the sd's relative sampling error is
// 1 / sqrt(2 N_eff) = 0.39 %; the 1.6 % tolerance is 4 of those.
TEST(DrydenTest, LongRunStandardDeviationMatchesSigma) {
  ehsa::core::Rng rng(2024);
  DrydenGust g;
  const DrydenScale scale{300.0, 1.5433};
  const double dt = 0.1, v = 100.0;
  const long n = 2000000;
  double sum = 0.0, sum2 = 0.0, lag = 0.0, prev = 0.0;
  // Start from the stationary distribution so no burn-in bias enters.
  for (int i = 0; i < 1000; ++i) g.update(v, dt, scale, rng);
  prev = g.value();
  for (long i = 0; i < n; ++i) {
    const double w = g.update(v, dt, scale, rng);
    sum += w;
    sum2 += w * w;
    lag += w * prev;
    prev = w;
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  EXPECT_NEAR(std::sqrt(var) / scale.sigma_m_s, 1.0, 0.016);
  const double a = std::exp(-v * dt / scale.length_m);
  // Lag-1 correlation estimate: sd about (1 - a^2) / sqrt(N) = 5e-5; tolerance 1e-3.
  EXPECT_NEAR((lag / n - mean * mean) / var, a, 1.0e-3);
}

// MIL-F-8785C low altitude: L_w = h, sigma_w = 0.1 W20; above 2000 ft L = 1750 ft.
TEST(DrydenTest, ScalesFollowTheLowAltitudeModel) {
  const auto low = dryden_vertical(300.0 * 0.3048, 15.4333);
  EXPECT_NEAR(low.length_m, 300.0 * 0.3048, 1e-9);
  EXPECT_NEAR(low.sigma_m_s, 1.54333, 1e-9);
  const auto high = dryden_vertical(3000.0 * 0.3048, 15.4333);
  EXPECT_NEAR(high.length_m, 1750.0 * 0.3048, 1e-9);
}

// H = q S c [C_h0 + C_ha (alpha + w_g / V) + C_hd delta], rod force H / r, delta = x / r.
TEST(HingeLoadTest, ForceAndStiffnessFollowTheHingeMomentEquation) {
  LoadParams l;
  const double v = 120.0, h = 0.0, wg = 2.0;
  const auto f = hinge_load(l, v, h, wg);
  const double q = 0.5 * 1.225 * v * v;  // ISA sea level
  const double qsc = q * l.surface_area_m2 * l.surface_chord_m;
  EXPECT_NEAR(f.force_n, qsc * (l.ch0 + l.ch_alpha_1_rad * (l.alpha_rad + wg / v)) / l.horn_radius_m, 1e-9);
  EXPECT_NEAR(f.stiffness_n_m, qsc * l.ch_delta_1_rad / (l.horn_radius_m * l.horn_radius_m), 1e-6);
  // ISA density at 3000 m: 0.9093 kg/m^3 (ISA table value, 4 digits).
  EXPECT_NEAR(isa_density_kg_m3(3000.0), 0.9093, 5e-4);
  l.aero_enabled = false;
  EXPECT_EQ(hinge_load(l, v, h, wg).force_n, 0.0);
}
