// One hydraulic system (heli/hydraulic_system.hpp) on CVODE with its users as an orifice load
// from supply to return: HELICOPTER.md sec. 6 check 9 (fluid conservation: the integral of
// delivered minus consumed equals the compressed volume change of every node, the reservoir
// included, check 21), the steady operating point in the compensator's band, and the HP filter
// drop at demand (3.5: the supply transducer sees the clogged filter's drop).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ehsa/plant/heli/hydraulic_system.hpp"
#include "ehsa/plant/heli/params.hpp"
#include "ehsa/plant/integrator.hpp"

using namespace ehsa::plant;
using S = HydraulicSystemState;

namespace {

constexpr double kLpm = 1.0 / 60000.0;

class SystemRig : public OdeSystem {
 public:
  SystemRig(double clog, double users_lpm_at_20mpa) {
    const HeliParams p;
    c_.pump = p.pump;
    c_.fluid = make_fluid_state(p.fluid, 313.15, 10.0e6);
    c_.pump_leak_coef = pump_leakage_coef(p.pump, 1.0, 0.0);
    c_.pump_open_pressure_pa = compensator_open_pressure_pa(p.pump, c_.pump_leak_coef, p.reservoir.nominal_pressure_pa);
    c_.check_valve = p.check_valve;
    c_.relief_valve = p.relief_valve;
    c_.lp_bypass = p.lp_bypass;
    c_.hp = filter_coefs(p.hp_filter, c_.fluid.mu_pa_s, c_.fluid.density_kg_m3, clog);
    c_.lp = filter_coefs(p.lp_filter, c_.fluid.mu_pa_s, c_.fluid.density_kg_m3, 0.0);
    c_.reservoir = p.reservoir;
    g_ = users_lpm_at_20mpa * kLpm / 20.0e6;
  }
  int size() const override { return S::kCount; }
  bool rhs(double, const double* x, double* dx) override {
    const double q = g_ * (x[S::kSupply] - x[S::kReturn]);
    HydraulicSystemFlows<double> f;
    hydraulic_system_rhs(c_, x, q, q, dx, f);
    return true;
  }
  bool jacobian(double, const double*, double*) override { return false; }
  bool has_jacobian() const override { return false; }
  HydraulicSystemFlows<double> flows(const std::vector<double>& x) const {
    std::vector<double> dx(S::kCount);
    HydraulicSystemFlows<double> f;
    const double q = g_ * (x[S::kSupply] - x[S::kReturn]);
    hydraulic_system_rhs(c_, x.data(), q, q, dx.data(), f);
    return f;
  }
  // Rest: every node at the reservoir pressure, yoke at full stroke, nominal fill.
  std::vector<double> rest() const {
    std::vector<double> x(S::kCount, 0.0);
    const double p0 = c_.reservoir.nominal_pressure_pa;
    x[S::kPump + PumpState::kControlPressure] = p0;
    for (int k = S::kOutlet; k <= S::kReturn; ++k) x[static_cast<std::size_t>(k)] = p0;
    x[S::kReservoir] = c_.reservoir.nominal_volume_m3;
    return x;
  }
  std::vector<double> run(double t_end) {
    CvodeOptions o;
    o.rel_tol = 1e-9;
    o.abs_tol = {1e-10, 1e-7, 1.0, 1.0, 1.0, 1.0, 1.0, 1e-13};
    o.max_steps = 1000000;
    CvodeIntegrator in(*this, rest(), 0.0, o);
    in.advance_to(t_end);
    return in.state();
  }
  // Phi(p) = integral from p0 to p of V / beta(p') dp' (Simpson, 2000 intervals: the integrand
  // is smooth above the air-law floor; error < 1e-12 relative).
  double stored(double volume, double p0, double p1) const {
    const int n = 2000;
    const double h = (p1 - p0) / n;
    double s = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      s += w * volume / effective_bulk_modulus(c_.fluid, p0 + i * h);
    }
    return s * h / 3.0;
  }
  HydraulicSystemConst c_;
  double g_ = 0.0;
};

}  // namespace

// Check 9 / 21: closed circuit (users return what they draw), from rest to a steady 15 l/min:
// the reservoir gives exactly the fluid the nodes store by compression. CVODE at rel_tol 1e-9
// over 0.5 s; tolerance 1e-9 m^3 against the 2.9e-5 m^3 (29 cm^3) moved.
TEST(HydraulicSystemTest, ReservoirGivesWhatTheNodesStore) {
  SystemRig rig(0.0, 15.0);
  const std::vector<double> x0 = rig.rest();
  const std::vector<double> x = rig.run(0.5);
  const HydraulicNodeVolumes& v = rig.c_.volumes;
  double store = 0.0;
  const double vols[4] = {v.outlet_m3, v.filter_in_m3, v.supply_m3, v.return_m3};
  for (int i = 0; i < 4; ++i) {
    const auto k = static_cast<std::size_t>(S::kOutlet + i);
    store += rig.stored(vols[i], x0[k], x[k]);
  }
  const double given = x0[S::kReservoir] - x[S::kReservoir];
  EXPECT_GT(given, 2.5e-5);
  EXPECT_NEAR(given, store, 1e-9);
  // The control chamber is the pump's own: its fluid comes from the outlet and returns to the
  // case, so it is inside the balance through those flows (no separate term).
}

// Steady point: 15 l/min drawn, the compensator holds the outlet inside its 19.65-20.68 MPa
// band; the flows balance node by node (derivatives below 1e-6 of the flow after 0.5 s), the
// supply sits below the outlet by the check valve and the clean HP filter's closed-form drop
// (0.225 bar at 15 l/min and 40 C, check 15), and the relief stays shut.
TEST(HydraulicSystemTest, SteadySupplyInTheBandWithTheCleanFilterDrop) {
  SystemRig rig(0.0, 15.0);
  const std::vector<double> x = rig.run(0.5);
  const HydraulicSystemFlows<double> f = rig.flows(x);
  const double q = rig.g_ * (x[S::kSupply] - x[S::kReturn]);
  EXPECT_NEAR(q / kLpm, 15.0 * (x[S::kSupply] - x[S::kReturn]) / 20e6, 1e-9);
  EXPECT_GT(x[S::kOutlet], rig.c_.pump.crack_pressure_pa);
  EXPECT_LT(x[S::kOutlet], rig.c_.pump.deadhead_pressure_pa);
  EXPECT_NEAR(f.hp_filter / q, 1.0, 1e-6);
  EXPECT_NEAR(f.delivery / q, 1.0, 1e-6);
  EXPECT_NEAR(x[S::kFilterIn] - x[S::kSupply], filter_drop_pa(rig.c_.hp, f.hp_filter), 1e-3);
  // Check 15's 0.225 bar at 15 l/min (0.2 laminar + 0.025 turbulent at mu 0.01204, rho 860),
  // moved to this fluid's mu, rho and the flow reached: tolerance 1e-4 bar (round-off of the
  // 3-digit split is exact here; the rest is the steady-state residual).
  const double r = q / (15.0 * kLpm);
  const double expect = 0.2 * (rig.c_.fluid.mu_pa_s / 0.01204) * r + 0.025 * (rig.c_.fluid.density_kg_m3 / 860.0) * r * r;
  EXPECT_NEAR((x[S::kFilterIn] - x[S::kSupply]) / 1e5, expect, 1e-4);
  EXPECT_LT(f.relief, 1e-9);
  EXPECT_GT(x[S::kOutlet] - x[S::kFilterIn], rig.c_.check_valve.crack_pressure_pa);
}

// A filter at its end of life (c = 0.9) at 30 l/min: the drop is the clog law's 4.83 bar
// (check 18) and the supply transducer, downstream, reads that much less than the HP-filter
// inlet (HELICOPTER.md 3.5). 30 l/min is inside full stroke minus leakage (32.25 l/min at
// cracking), so the compensator still regulates.
TEST(HydraulicSystemTest, CloggedFilterDropReachesTheSupplyNode) {
  SystemRig rig(0.9, 31.0);
  const std::vector<double> x = rig.run(0.5);
  const HydraulicSystemFlows<double> f = rig.flows(x);
  const double dp = x[S::kFilterIn] - x[S::kSupply];
  EXPECT_NEAR(dp, filter_drop_pa(rig.c_.hp, f.hp_filter), 1e-3);
  // 4.83 bar at exactly 30 l/min, 40 C; scale the check to the flow reached (A Q + B Q^2).
  const FilterCoefs& k = rig.c_.hp;
  // 4.83 bar at the reference mu 0.01204 and rho 860; this fluid (83282 at 40 C, 10 MPa) has its
  // own: every term but the clean turbulent 0.1 bar scales with mu (the Ergun inertial part is
  // 3e-4 bar). Tolerance: the 3-digit figure, 0.005 bar, plus that inertial part.
  const double mu_ratio = rig.c_.fluid.mu_pa_s / 0.01204, rho_ratio = rig.c_.fluid.density_kg_m3 / 860.0;
  EXPECT_NEAR(filter_drop_pa(k, 30.0 * kLpm) / 1e5, (4.83 - 0.1) * mu_ratio + 0.1 * rho_ratio, 0.006);
  EXPECT_GT(f.hp_filter, 28.0 * kLpm);
  EXPECT_GT(dp, 4.4e5);
}

// A control chamber numerically undershot to -1 MPa (the yoke's bounce off its full-stroke stop
// at loose tolerances) refills: with the outlet at 20 MPa the compensator's inlet flow raises
// P_c at > 1e6 Pa/s (1 MPa within a second even at the floor's bulk modulus; about 7e8 Pa/s
// measured). The unfloored air law gave beta ~1 Pa there: ~6e2 Pa/s, a chamber that never
// refills and a pump that never de-strokes.
TEST(HydraulicSystemTest, ControlChamberBelowZeroRefills) {
  SystemRig rig(0.0, 5.0);
  std::vector<double> x = rig.rest();
  x[S::kPump + PumpState::kControlPressure] = -1.0e6;
  x[S::kOutlet] = x[S::kFilterIn] = x[S::kSupply] = 20.0e6;
  std::vector<double> dx(S::kCount);
  ASSERT_TRUE(rig.rhs(0.0, x.data(), dx.data()));
  EXPECT_GT(dx[S::kPump + PumpState::kControlPressure], 1.0e6);
}
