// The helicopter system's sensors (heli/heli_sensors.hpp): HELICOPTER.md check 37 (the virtual
// flow sensor against the true HP-branch flow above 10 l/min with the reference noise, at 0, 40
// and 70 C because the map uses rho(T)), the filter-dP transducer and the orifice dP
// splitting the branch drop, the low-pressure switch, the indicator's lockout, validity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ehsa/core/rng.hpp"
#include "ehsa/plant/heli/heli_sensors.hpp"

using namespace ehsa::plant;
using L = HeliLayout;
using H = HydraulicSystemState;

namespace {
constexpr double kLpm = 1.0 / 60000.0;

// The model's rest state with HS01's HP branch carrying q: p_f above p_s by the branch drop
// A q + (B + B_o) q^2 (filter and orifice in series).
std::vector<double> with_branch_flow(const HeliModel& m, double q) {
  std::vector<double> x = m.rest_state();
  const HydraulicSystemConst& c = m.system(0);
  const double dp = c.hp.a_pa_s_m3 * q + (c.hp.b_pa_s2_m6 + c.flow_orifice_b) * q * q;
  x[static_cast<std::size_t>(L::system(0) + H::kFilterIn)] = x[static_cast<std::size_t>(L::system(0) + H::kSupply)] + dp;
  return x;
}
}  // namespace

// Check 37: 500 readings at each of 10, 20, 30 l/min and 0 / 40 / 70 C. A single reading
// scatters by half the orifice dP's relative noise: 200 Pa on 11.1 kPa at 10 l/min gives 0.9 %
// rms, so single readings reach 3 % over 500 draws and the 2 % of the check holds for the
// conditioned value (the seed's 0.5 Hz low-pass averages some 300 samples), not per sample:
// asserted here as the rms within 20 % of that closed form (500 draws: 6 % standard error) and
// the 500-sample mean within 0.5 %. The map takes rho at the measured temperature and the
// nominal supply, the truth at the sample's mean pressure: 0.35 % apart.
TEST(HeliSensorsTest, VirtualFlowSensorScatterAndBiasAboveTenLitres) {
  const HeliParams p;
  for (double temp_c : {0.0, 40.0, 70.0}) {
    HeliModel m(p);
    HeliCondition c;
    c.temp_k = {273.15 + temp_c, 273.15 + temp_c};
    m.set_condition(c);
    HeliSensors sensors(p);
    ehsa::core::Rng rng(17);
    for (double lpm : {10.0, 20.0, 30.0}) {
      const std::vector<double> x = with_branch_flow(m, lpm * kLpm);
      double sq = 0.0, mean = 0.0;
      HeliModel::Aux aux;
      std::vector<double> dx(static_cast<std::size_t>(HeliModel::kStateCount));
      m.evaluate(0.0, x.data(), dx.data(), aux);
      const double truth = aux.sys[0].hp_filter;
      EXPECT_NEAR(truth / (lpm * kLpm), 1.0, 1e-6);
      for (int k = 0; k < 500; ++k) {
        const HeliSensorFrame f = sensors.sample(m, x.data(), 0.0, HeliOdeInputs{}, c, rng);
        const double e = f.system[0].flow_m3_s / truth - 1.0;
        sq += e * e / 500.0;
        mean += e / 500.0;
      }
      const double dp = m.system(0).flow_orifice_b * truth * truth;
      const double rms_expect = 0.5 * p.sensors.orifice_dp.noise_sd / dp;
      EXPECT_NEAR(std::sqrt(sq - mean * mean) / rms_expect, 1.0, 0.2) << temp_c << " C, " << lpm << " l/min";
      EXPECT_LT(std::abs(mean), 0.005) << temp_c << " C, " << lpm << " l/min";
    }
  }
}

// The branch drop splits into the filter's (what the dP transducer reads: 0.5 bar clean at
// 30 l/min and 40 C, mu-scaled) and the orifice's (1 bar at 30 l/min: C_d A = 3.28e-5 m^2 [D]),
// each within its noise and LSB (1 kPa and 61 Pa; 12 Pa and 200 Pa: 5 sigma tolerances).
TEST(HeliSensorsTest, FilterAndOrificeTransducersSplitTheBranchDrop) {
  const HeliParams p;
  HeliModel m(p);
  HeliSensors sensors(p);
  ehsa::core::Rng rng(3);
  const std::vector<double> x = with_branch_flow(m, 30.0 * kLpm);
  const HeliSensorFrame f = sensors.sample(m, x.data(), 0.0, HeliOdeInputs{}, HeliCondition{}, rng);
  const HydraulicSystemConst& c = m.system(0);
  const double q = 30.0 * kLpm;
  EXPECT_NEAR(f.system[0].filter_dp_pa, c.hp.a_pa_s_m3 * q + c.hp.b_pa_s2_m6 * q * q, 5.0e3);
  EXPECT_NEAR(f.system[0].orifice_dp_pa, 1.0e5 * c.fluid.density_kg_m3 / 860.0, 1.0e3 + 0.01e5);
  EXPECT_TRUE(f.system[0].valid);
  EXPECT_FALSE(f.system[0].low_pressure);
  EXPECT_FALSE(f.system[0].filter_indicator);
  EXPECT_EQ(f.system[0].reservoir_level, kLevelNormal);
}

// Switches: supply below 1600 psi sets the low-pressure bit; a clogged filter at 30 l/min pops
// the indicator at 40 C and not at 10 C (lockout 20 C); an out-of-range chamber pressure clears
// its own channel's validity and the actuator's summary flag, not its neighbours'.
TEST(HeliSensorsTest, SwitchesLockoutAndValidity) {
  HeliParams p;
  HeliModel m(p);
  HeliSensors sensors(p);
  ehsa::core::Rng rng(5);
  HeliCondition c;
  c.hp_clogging = {0.95, 0.0};
  m.set_condition(c);
  std::vector<double> x = with_branch_flow(m, 30.0 * kLpm);
  x[static_cast<std::size_t>(L::system(1) + H::kSupply)] = 1500.0 * 6894.757;
  x[static_cast<std::size_t>(L::actuator(2) + TandemState::kP1)] = 40.0e6;  // above the 35 MPa range
  HeliSensorFrame f = sensors.sample(m, x.data(), 0.0, HeliOdeInputs{}, c, rng);
  EXPECT_TRUE(f.system[0].filter_indicator);
  EXPECT_TRUE(f.system[1].low_pressure);
  EXPECT_FALSE(f.actuator[2].valid);
  EXPECT_FALSE(f.actuator[2].chamber_valid[0]);  // the saturated transducer itself
  EXPECT_TRUE(f.actuator[2].chamber_valid[1]);   // its neighbours stay valid
  EXPECT_TRUE(f.actuator[2].rod_valid);
  EXPECT_TRUE(f.actuator[1].valid);
  c.temp_k = {283.15, 283.15};
  m.set_condition(c);
  x = with_branch_flow(m, 30.0 * kLpm);
  f = sensors.sample(m, x.data(), 0.0, HeliOdeInputs{}, c, rng);
  EXPECT_FALSE(f.system[0].filter_indicator);
}
