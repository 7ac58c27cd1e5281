#include <gtest/gtest.h>

#include <cmath>

#include "ehsa/plant/components/fluid.hpp"

using namespace ehsa::plant;

namespace {
constexpr double kCst = 1.0e-6;
double cst(int type, double temp_c) { return kinematic_viscosity_m2_s(type, temp_c + 273.15) / kCst; }
}  // namespace

// MIL-PRF-5606 limits (PHYSICS.md): >= 4.90 cSt at 100 C, >= 13.2 at 40 C, <= 600 at -40 C,
// <= 2500 at -54 C. The Vogel fit must meet every one; the margins are those of the fit.
TEST(FluidTest, Mil5606VogelFitMeetsTheSpecificationLimits) {
  EXPECT_GE(cst(kFluidMil5606, 100.0), 4.90);
  EXPECT_GE(cst(kFluidMil5606, 40.0), 13.2);
  EXPECT_LE(cst(kFluidMil5606, -40.0), 600.0);
  EXPECT_LE(cst(kFluidMil5606, -54.0), 2500.0);
  // Independent evaluation of ln(nu) = -1.1404 + 621.95 / (T - 148.59) at 40 C: 14.0002 cSt.
  EXPECT_NEAR(cst(kFluidMil5606, 40.0), 14.0002, 1.0e-3);
}

// MIL-PRF-83282: >= 3.45 cSt at 100 C, >= 14.0 at 40 C, <= 2200 at -40 C. The Walther fit is
// [D], drawn through the 40 C and -40 C limit points, so it meets them to 4 digits (13.996 and
// 2198.4 by an independent evaluation): the tolerance at 40 C is that rounding, 0.05 %.
TEST(FluidTest, Mil83282WaltherFitPassesThroughTheLimitPoints) {
  EXPECT_GE(cst(kFluidMil83282, 100.0), 3.45);
  EXPECT_NEAR(cst(kFluidMil83282, 40.0), 14.0, 14.0 * 5.0e-4);
  EXPECT_LE(cst(kFluidMil83282, -40.0), 2200.0);
  EXPECT_NEAR(cst(kFluidMil83282, -40.0), 2198.4, 0.1);
}

// PHYSICS.md reference values (beta_l 1.5 GPa, n 1.4, R at 1 bar), given to 2 decimals in GPa:
// the tolerance is that rounding, 0.005 GPa.
TEST(FluidTest, EntrainedAirBulkModulusMatchesTheReferenceTable) {
  const double bars[] = {5.0, 20.0, 50.0, 207.0};
  const double r01[] = {0.89, 1.41, 1.48, 1.50};
  const double r1[] = {0.19, 0.92, 1.33, 1.48};
  for (int i = 0; i < 4; ++i) {
    const double p = bars[i] * 1.0e5;
    EXPECT_NEAR(mixture_bulk_modulus_pa(1.5e9, p, 0.001, 1.0e5, 1.4) / 1.0e9, r01[i], 0.005) << bars[i];
    EXPECT_NEAR(mixture_bulk_modulus_pa(1.5e9, p, 0.01, 1.0e5, 1.4) / 1.0e9, r1[i], 0.005) << bars[i];
  }
}

// The RHS form (smooth pressure floor, liquid modulus rising with p, wall in series) reduces
// to the mixture law plus the wall: at 100 bar the floor's effect is (1e4 / 1e7)^2 / 4 = 2.5e-7.
TEST(FluidTest, ChamberBulkModulusIsMixtureLawInSeriesWithTheWall) {
  FluidParams f;
  const FluidState fs = make_fluid_state(f, 313.15, 1.0e7);
  const double p = 1.0e7;
  const double beta_l = liquid_bulk_modulus_pa(f, 313.15, p);
  const double mix = mixture_bulk_modulus_pa(beta_l, p, f.air_content, f.air_ref_pressure_pa, f.polytropic_index);
  const double expected = 1.0 / (1.0 / mix + 1.0 / f.wall_bulk_modulus_pa);
  EXPECT_NEAR(effective_bulk_modulus(fs, p), expected, expected * 1.0e-6);
}

// beta_l = (b0 + K' p) exp(-lambda (T - T0)) and rho = rho0 [1 - a_T (T - 15 C) + p / beta_l].
TEST(FluidTest, DensityAndLiquidModulusFollowTheirLaws) {
  FluidParams f;
  EXPECT_DOUBLE_EQ(liquid_bulk_modulus_pa(f, f.bulk_modulus_ref_temp_k, 0.0), f.bulk_modulus_ref_pa);
  // 40 K hotter: exp(-0.006 * 40) = 0.7866 of the modulus.
  EXPECT_NEAR(liquid_bulk_modulus_pa(f, f.bulk_modulus_ref_temp_k + 40.0, 0.0) / f.bulk_modulus_ref_pa,
              std::exp(-0.24), 1e-12);
  EXPECT_NEAR(density_kg_m3(f, 288.15, 0.0), 865.0, 1e-9);
  // 25 K above 15 C at 20.7 MPa: 865 (1 - 0.02 + 20.7e6 / beta_l).
  const double beta = liquid_bulk_modulus_pa(f, 313.15, 20.7e6);
  EXPECT_NEAR(density_kg_m3(f, 313.15, 20.7e6), 865.0 * (1.0 - 0.02 + 20.7e6 / beta), 1e-9);
  f.type = kFluidMil83282;
  EXPECT_NEAR(density_kg_m3(f, 288.15, 0.0), 845.0, 1e-9);
}
