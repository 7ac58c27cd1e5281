// The first assembly of the helicopter system (heli/heli_model.hpp) under four position loops:
// a collective command on the 120-degree layout moves the three MRAs equally with zero plate
// angles and equal rod-end forces (HELICOPTER.md check 35 at system level), and the force
// equalisation of the two valves of one actuator cuts the force fight of their null biases
// (check 29).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "ehsa/plant/heli/heli_model.hpp"
#include "ehsa/plant/heli/heli_simulation.hpp"
#include "ehsa/plant/heli/mission.hpp"
#include "ehsa/plant/integrator.hpp"

// tests/support
#include "alloc_counter.hpp"

using namespace ehsa::plant;
using L = HeliLayout;

namespace {

// Tight tolerances for the checks (the reference integrator settings are tuned for speed), and
// the loops on the true strokes: these checks are of the symmetry and the equalisation, which
// the rod LVDTs' independent noise would blur by a few um (a real FCC's loop is tested in
// test_heli_plant.cpp).
HeliParams tight(HeliParams p) {
  p.controller.loop_feedback = kLoopTrueStroke;
  p.integrator.rel_tol = 1e-6;
  p.integrator.abs_tol_fraction = 1e-6;
  p.integrator.max_steps_per_sample = 100000;
  return p;
}

}  // namespace

// Check 35 in the system: the 120-degree layout under a central 30 kN rotor load, collective
// +10 mm on the three MRAs. After 1 s (loop time constant 40 ms) every stroke is 10 mm to the
// loop's steady error (the current the valves' null leakage under the 10 kN rod load and the
// seal leaks need: 27 um measured with the geometric null region of issue 12; tolerance 40 um), the
// plate angles vanish by symmetry (< 1e-6 rad: integration tolerance on a symmetric system) and
// each rod end carries F/3 (F = 30 kN + k_h h, to 1 N: the plate's residual acceleration).
TEST(HeliModelTest, CollectiveMovesTheThreeMrasEquallyWithLevelPlate) {
  HeliParams p;
  p.swash.layout = kSwash120;
  p = tight(p);
  HeliSimulation r(p, HeliCondition{}, 1, false);
  for (int k = 0; k < 200; ++k) r.step({});  // settle under load
  for (int k = 0; k < 1000; ++k) r.step({0.010, 0.0, 0.0, 0.0});
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(r.stroke_m(j), 0.010, 40e-6) << j;
  const std::vector<double> x = r.state();
  const double* sw = x.data() + L::kSwash;
  EXPECT_NEAR(sw[1], 0.0, 1e-6);
  EXPECT_NEAR(sw[2], 0.0, 1e-6);
  EXPECT_NEAR(sw[0], 0.010, 0.5e-3);  // heave: stroke minus joint and rod-end deflection (0.15 mm)
  HeliModel::Aux aux;
  std::vector<double> dx(static_cast<std::size_t>(HeliModel::kStateCount));
  r.model().evaluate(1.2, x.data(), dx.data(), aux);
  const double load = p.rotor.steady_force_n + p.rotor.heave_gain_n_m * sw[0];  // collective raises the thrust
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(aux.act[static_cast<std::size_t>(j)].mech.rod_end, load / 3.0, 1.0) << j;
  // Both systems regulate inside the compensator band.
  for (int k = 0; k < 2; ++k) {
    const double ps = x[static_cast<std::size_t>(L::system(k) + HydraulicSystemState::kSupply)];
    EXPECT_GT(ps, p.pump.crack_pressure_pa - 1e6);
    EXPECT_LT(ps, p.pump.deadhead_pressure_pa + 1e4);
  }
}

// Check 29: MRA1's two valves with null biases +1 % and -1 % of rated: without equalisation
// they fight (the steady |dP_a - dP_b| is the force-fight value); with the reference K_eq
// (0.03 mA/bar) it falls by the equalisation loop gain (measured with 0.1 mA/bar: 30.4 -> 0.20
// MPa, x153; asserted > 10x so a retuned valve or loop still passes while equalisation works).
TEST(HeliModelTest, EqualisationCutsTheForceFightOfTheNullBiases) {
  const HeliParams p = tight(HeliParams{});
  HeliCondition c;
  c.null_bias_a[0] = {1e-4, -1e-4};
  auto fight = [&](double k_eq) {
    HeliSimulation r(p, c, 1, false);
    r.set_equalisation(k_eq);
    double m = 0.0;
    for (int k = 0; k < 600; ++k) {
      r.step({});
      if (k >= 500) m += std::abs(r.dp_a()[0] - r.dp_b()[0]) / 100.0;
    }
    return m;
  };
  const double off = fight(0.0), on = fight(p.controller.equalisation_a_pa);
  EXPECT_GT(off, 1e6);       // MPa-level fight without equalisation
  EXPECT_GT(off / on, 10.0);
  RecordProperty("force_fight_off_pa", std::to_string(off));
  RecordProperty("force_fight_on_pa", std::to_string(on));
}

// Reruns: two simulations from the same seed (loads and vibration drawn) give the same state
// to the bit after 200 samples; another seed draws other loads and differs.
TEST(HeliModelTest, SameSeedRerunIsBitIdentical) {
  const HeliParams p;
  auto run = [&](std::uint64_t seed) {
    HeliSimulation s(p, HeliCondition{}, seed, true);
    for (int k = 0; k < 200; ++k) s.step({0.002, 0.01, 0.0, 0.001});
    return s.state();
  };
  const std::vector<double> a = run(9), b = run(9), c = run(10);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << i;
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) differs = differs || a[i] != c[i];
  EXPECT_TRUE(differs);
}

// step() after construction allocates nothing: the model's evaluation works on fixed arrays
// and the wrapper's kernels and Eigen's dynamic LU on buffers sized at the first setup.
TEST(HeliModelTest, StepAllocatesNothing) {
  ASSERT_TRUE(ehsa::test::alloc_counter_self_test());
  const HeliParams p;
  HeliSimulation s(p, HeliCondition{}, 4, true);
  for (int k = 0; k < 50; ++k) s.step({0.002, 0.01, 0.0, 0.001});
  ehsa::test::arm_alloc_counter();
  for (int k = 0; k < 50; ++k) s.step({0.002, 0.01, 0.005, 0.001});
  const ehsa::test::AllocStats stats = ehsa::test::disarm_alloc_counter();
  EXPECT_EQ(stats.allocations, 0u) << stats.bytes << " bytes";
}

// The equalisation loop is a pressure loop of gain K_eq x the valve's pressure gain around the
// chambers: at HELICOPTER.md's 1e-9 A/Pa the TRA (half the MRA's volumes) limit-cycles over the
// full 0.3-20 MPa range, which BDF2 at rel_tol 1e-3 damps numerically. At the reference K_eq and
// rel_tol 1e-5 every chamber holds within 0.1 MPa over 0.3 s of hold (the load's steady share),
// and the 1e-9 value is shown to cycle, so the test fails if the loop turns unstable again.
TEST(HeliModelTest, EqualisationLoopHoldsWithoutLimitCycle) {
  auto swing = [](double k_eq) {
    HeliParams p = tight(HeliParams{});
    p.integrator.rel_tol = 1e-5;
    p.integrator.abs_tol_fraction = 1e-5;
    p.controller.equalisation_a_pa = k_eq;
    HeliSimulation s(p, HeliCondition{}, 2, false);
    for (int k = 0; k < 400; ++k) (void)s.step({});
    double worst = 0.0;
    std::array<double, 4 * kHeliActuators> lo{}, hi{};
    lo.fill(1e300);
    hi.fill(-1e300);
    for (int k = 0; k < 300; ++k) {
      (void)s.step({});
      for (int j = 0; j < kHeliActuators; ++j)
        for (int c = 0; c < 4; ++c) {
          const auto i = static_cast<std::size_t>(4 * j + c);
          const double v = s.state()[static_cast<std::size_t>(L::actuator(j) + TandemState::kP1 + c)];
          lo[i] = std::min(lo[i], v);
          hi[i] = std::max(hi[i], v);
        }
    }
    for (std::size_t i = 0; i < lo.size(); ++i) worst = std::max(worst, hi[i] - lo[i]);
    return worst;
  };
  EXPECT_LT(swing(HeliParams{}.controller.equalisation_a_pa), 0.1e6);
  EXPECT_GT(swing(1e-9), 5e6);
}

// Forward flight (mission.hpp) at the reference integrator settings against rel_tol 1e-6: both
// supply pressures agree to 0.1 MPa over the first 0.3 s, which holds the start-up transient
// (the yokes hit their full-stroke stops at ~6 ms). Measured: ~300 Pa rms over 2 s. Before the
// control chamber's bulk-modulus floor (hydraulic_system.hpp), HS02's P_c undershot below zero
// there, stayed, and HS02 ran on its relief valve at 25.1 MPa: a 4.6 MPa difference.
TEST(HeliModelTest, ForwardFlightSupplyMatchesTightReference) {
  const HeliScenario sc = heli_scenario("forward-flight");
  auto supply = [&](const HeliParams& p) {
    HeliSimulation s(p, sc.condition, 42, sc.loads_on);
    for (int k = 0; k < 300; ++k) s.step(sc.mission.command(s.time_s()));
    return std::array<double, 2>{s.state()[static_cast<std::size_t>(L::system(0) + HydraulicSystemState::kSupply)],
                                 s.state()[static_cast<std::size_t>(L::system(1) + HydraulicSystemState::kSupply)]};
  };
  const auto ref = supply(tight(HeliParams{}));
  const auto run = supply(HeliParams{});
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(run[static_cast<std::size_t>(k)], ref[static_cast<std::size_t>(k)], 0.1e6) << k;
    EXPECT_LT(run[static_cast<std::size_t>(k)], HeliParams{}.relief_valve.crack_pressure_pa) << k;
  }
}

// The coloured sparse Jacobian (HeliModel::sparse_jacobian, what KLU factors) against the
// column-by-column difference quotient on the dense matrix, at four states of a manoeuvre with
// loads and vibration on (start-up, cruise, turn, recovery): every entry on the pattern equal
// to the bit and every entry off it exactly zero in the dense one. Tolerance zero, because a
// row that depends on one column of a colour group is computed from the same inputs, with the
// same increment, as when that column is perturbed alone (and -ffp-contract=off); a pattern
// that missed a dependency would show as a dense non-zero off the pattern or a polluted value.
TEST(HeliModelTest, ColouredSparseJacobianEqualsDenseDifferenceQuotients) {
  const HeliScenario sc = heli_scenario("manoeuvre");
  HeliSimulation s(HeliParams{}, sc.condition, 5, true);
  HeliModel m0 = s.model();  // a copy: the plant's model is the driver's (const here)
  const SparsityPattern pat = m0.jacobian_pattern();
  ASSERT_TRUE(pat.well_formed());
  ASSERT_TRUE(pat.has_diagonal());
  constexpr int n = HeliModel::kStateCount;
  EXPECT_LT(m0.jacobian_colours(), n / 3);  // the point of colouring (29 measured; 682 non-zeros)
  RecordProperty("nonzeros", std::to_string(pat.nonzeros()));
  RecordProperty("colours", std::to_string(m0.jacobian_colours()));
  std::vector<double> dense(static_cast<std::size_t>(n) * n), values(static_cast<std::size_t>(pat.nonzeros()));
  int checked = 0;
  for (int k = 0; k <= 6000; ++k) {
    s.step(sc.mission.command(s.time_s()));
    if (k != 10 && k != 2000 && k != 4500 && k != 6000) continue;
    const std::vector<double> x = s.state();
    HeliModel m = s.model();  // with the sample's inputs and condition
    ASSERT_TRUE(m.dq_jacobian_dense(s.time_s(), x.data(), dense.data()));
    ASSERT_TRUE(m.sparse_jacobian(s.time_s(), x.data(), values.data()));
    for (int c = 0; c < n; ++c)
      for (int r = 0; r < n; ++r) {
        const int at = pat.find(r, c);
        const double d = dense[static_cast<std::size_t>(c) * n + static_cast<std::size_t>(r)];
        if (at < 0)
          EXPECT_EQ(d, 0.0) << "off-pattern (" << r << ", " << c << ") at sample " << k;
        else
          EXPECT_EQ(values[static_cast<std::size_t>(at)], d) << "(" << r << ", " << c << ") at sample " << k;
      }
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

// The helicopter on KLU with the compiled kernels (vector and sparse matrix) follows the
// library's kernels to the bit over 100 samples from the pressurised rest under fixed currents.
TEST(HeliModelTest, KluCompiledKernelsMatchTheLibraryBitForBit) {
  if (!klu_available()) GTEST_SKIP() << "built without sunlinsol_klu";
  const HeliParams p;
  auto run = [&](bool compiled) {
    HeliModel m(p);
    HeliOdeInputs u;
    const double currents[kHeliActuators] = {1e-3, -1e-3, 5e-4, 2e-3};
    for (int j = 0; j < kHeliActuators; ++j) {
      const double i = currents[j];
      u.held.value[static_cast<std::size_t>(HeliOdeInputs::kHeldCurrentA + j)] = {i, i};
      u.held.value[static_cast<std::size_t>(HeliOdeInputs::kHeldCurrentB + j)] = {i, i};
    }
    m.set_inputs(u);
    CvodeOptions o = heli_cvode_options(p, m);
    o.compiled_kernels = compiled;
    CvodeIntegrator in(m, m.rest_state(), 0.0, o);
    for (int k = 1; k <= 100; ++k) in.advance_to(k * 1e-3);
    return std::pair{in.state(), in.stats()};
  };
  const auto a = run(true), b = run(false);
  for (std::size_t i = 0; i < a.first.size(); ++i) EXPECT_EQ(a.first[i], b.first[i]) << i;
  EXPECT_EQ(a.second.steps, b.second.steps);
  EXPECT_EQ(a.second.lin_setups, b.second.lin_setups);
  EXPECT_GT(a.second.lin_setups, 5);
}
