// The helicopter on the generic sampled-plant driver (heli/heli_plant.hpp, HeliSampledModel):
// profiles on its condition.* paths move the filter drop as the eq. (8) + (15) closed form
// says, the truth is filled every sample with the degradation states, step() allocates nothing
// after init (profiles and advancing slow states included), reruns are bit-identical, bad
// profiles and inputs give ParameterError naming path and limit, and the slow states advance
// through the driver as their own closed forms say.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "ehsa/plant/components/fluid.hpp"
#include "ehsa/plant/errors.hpp"
#include "ehsa/plant/heli/heli_plant.hpp"
#include "ehsa/plant/heli/life.hpp"
#include "ehsa/plant/heli/mission.hpp"
#include "ehsa/plant/heli/slow_states.hpp"

// tests/support
#include "alloc_counter.hpp"

using namespace ehsa::plant;

namespace {

// Ground run at flat pitch (steady loads, frame at rest), a slow 1 Hz cyclic sweep: a steady,
// repeatable HP-filter flow.
HeliInputs ground(long k, double dt) {
  const double w = 2.0 * M_PI * 1.0 * static_cast<double>(k) * dt;
  HeliInputs in;
  in.command = {0.004 * std::sin(w), 0.02 * std::sin(w), 0.01 * std::cos(w), 0.003 * std::sin(w)};
  in.loads_on = false;
  return in;
}

// Eq. (8) clean drop plus the eq. (15) Ergun cake on the open area (1 - c)^n, written out from
// HELICOPTER.md 3.3 (not through filter_coefs) at viscosity mu, density rho, clogging c, flow q.
double closed_form_drop(const FilterParams& f, double mu, double rho, double c, double q) {
  const double q0 = f.clean_ref_flow_m3_s;
  const double clean = f.clean_dp_pa * (f.clean_laminar_fraction * (mu / f.clean_ref_viscosity_pa_s) * (q / q0) +
                                        (1.0 - f.clean_laminar_fraction) * (rho / f.clean_ref_density_kg_m3) *
                                            (q / q0) * (std::abs(q) / q0));
  const double eps = 1.0 - f.packing;
  const double lc = c * f.capacity_m3 / f.media_area_m2;
  const double vs = q / (f.media_area_m2 * std::pow(1.0 - c, f.open_area_exponent));
  const double d = f.sphericity * f.particle_diameter_m;
  const double cake = 150.0 * mu * vs * (1.0 - eps) * (1.0 - eps) * lc / (d * d * eps * eps * eps) +
                      1.75 * rho * vs * std::abs(vs) * (1.0 - eps) * lc / (eps * eps * eps * d);
  return clean + cake;
}

}  // namespace

// A clogging ramp on HS01's HP element (0 -> 0.6 over 0.1-0.3 s) and an oil-temperature ramp on
// HS02 (40 C -> 10 C over the same window), both through the driver's profiles: at every sample
// the truth's filter drop is the closed form at the profile's value (applied at the sample's
// start) and the truth's flow. Tolerance 1e-9 relative: the same physics in another operation
// order (round-off ~1e-15 per operation over ~20 operations, so the bound is loose by 1e4 yet
// far below the 1e-2 a wrong clogging or viscosity would give). The ramps do move the drop:
// x2.5 on HS01 (cake plus open area at c = 0.6), and on HS02 the viscosity ratio of 83282.
TEST(HeliPlantTest, ProfilesMoveTheFilterDropAsTheClosedFormSays) {
  const HeliParams p;
  HeliPlant plant(p, 5);
  ParameterProfile clog{"condition.hs1.hp_clogging", 0.0, 0.6, 0.1, 0.3, kShapeLinear};
  ParameterProfile cold{"condition.hs2.oil_temp_k", 313.15, 283.15, 0.1, 0.3, kShapeLinear};
  plant.set_profiles({clog, cold});
  const double dt = p.controller.sample_period_s;
  const double p_mean = 0.5 * (p.pump.deadhead_pressure_pa + p.reservoir.nominal_pressure_pa);
  double dp_start[2] = {0.0, 0.0}, q_start[2] = {0.0, 0.0};
  for (long k = 0; k < 350; ++k) {
    (void)plant.step(ground(k, dt));
    const HeliTruth& t = plant.truth();
    const double t0 = static_cast<double>(k) * dt;  // the profiles' instant for this sample
    const double c = profile_value(clog, t0);
    const double temp2 = profile_value(cold, t0);
    const FluidState f1 = make_fluid_state(p.fluid, 313.15, p_mean);
    const FluidState f2 = make_fluid_state(p.fluid, temp2, p_mean);
    const double want1 = closed_form_drop(p.hp_filter, f1.mu_pa_s, f1.density_kg_m3, c, t.system[0].hp_flow_m3_s);
    const double want2 = closed_form_drop(p.hp_filter, f2.mu_pa_s, f2.density_kg_m3, 0.0, t.system[1].hp_flow_m3_s);
    ASSERT_NEAR(t.system[0].hp_dp_pa, want1, 1e-9 * std::abs(want1)) << k;
    ASSERT_NEAR(t.system[1].hp_dp_pa, want2, 1e-9 * std::abs(want2)) << k;
    EXPECT_EQ(t.system[0].hp_clogging, c) << k;
    EXPECT_EQ(t.system[1].oil_temp_k, temp2) << k;
    if (k == 99)
      for (int s = 0; s < 2; ++s) {
        dp_start[s] = t.system[static_cast<std::size_t>(s)].hp_dp_pa;
        q_start[s] = t.system[static_cast<std::size_t>(s)].hp_flow_m3_s;
      }
  }
  // Per unit flow (the sweep's flow differs between the two instants): the drop grew.
  const HeliTruth& t = plant.truth();
  EXPECT_GT((t.system[0].hp_dp_pa / t.system[0].hp_flow_m3_s) / (dp_start[0] / q_start[0]), 2.0);
  EXPECT_GT((t.system[1].hp_dp_pa / t.system[1].hp_flow_m3_s) / (dp_start[1] / q_start[1]), 1.5);
  // A ramp needs no restart.
  EXPECT_EQ(plant.stats().reinits, 0);
}

// Truth every sample: time on the grid (the stop time t_k + dt), the full state equal to the integrator's, the strokes
// and plate pose from it, the currents the loops held, and the degradation states: with the
// slow states advancing at a usage scale of 1e4 (a flight window's), the seals' worn volumes
// grow every sample, the leak coefficients are eq. (12) at those volumes, the ledger balances
// to round-off (1e-13 of the produced volume: a few hundred additions of 1e-16 each).
TEST(HeliPlantTest, TruthEverySampleWithTheDegradationStates) {
  const HeliParams p;
  HeliPlant plant(p, 3);
  HeliSlowStateSettings s;
  s.advance = true;
  s.usage_scale = 1e4;
  plant.set_slow_states(s);
  const double dt = p.controller.sample_period_s;
  double worn_before = 0.0;
  for (long k = 0; k < 200; ++k) {
    HeliInputs in = ground(k, dt);
    in.loads_on = true;
    (void)plant.step(in);
    const HeliTruth& t = plant.truth();
    ASSERT_EQ(t.time_s, static_cast<double>(k) * dt + dt);  // the driver's stop time t_k + dt
    const std::vector<double>& x = plant.state();
    for (std::size_t i = 0; i < x.size(); ++i) ASSERT_EQ(t.x[i], x[i]) << i;
    const double* a = x.data() + HeliLayout::actuator(0) + TandemState::kMech;
    EXPECT_EQ(t.actuator[0].stroke_m, a[SleeveRodState::kRodPos] - a[SleeveRodState::kSleevePos]);
    EXPECT_EQ(t.heave_m, x[HeliLayout::kSwash]);
    const double worn = t.actuator[0].seal_worn_m3[0];
    if (k > 0) {
      EXPECT_GT(worn, worn_before) << k;
    }
    worn_before = worn;
    for (int sys = 0; sys < 2; ++sys) {
      const HeliSystemTruth& st = t.system[static_cast<std::size_t>(sys)];
      const double produced = plant.slow_states().ledger(sys).produced_actuator_m3 + st.pump_worn_m3;
      EXPECT_LE(std::abs(st.ledger_balance_m3), 1e-13 * produced) << k;
      EXPECT_GT(st.hp_deposit_m3, 0.0);
      EXPECT_EQ(st.hp_clogging, clogging_ratio(p.hp_filter, st.hp_deposit_m3));
    }
  }
  const HeliTruth& t = plant.truth();
  // Eq. (12) at the worn volume, the healthy term scaled mu_40 / mu (mu_40 at 40 C and 10 MPa,
  // as HeliModel), written out: the worn gap h = V_w / (pi D W) adds the slot flow
  // pi D h^3 / (12 mu W). Tolerance 1e-12 relative: the same arithmetic.
  const FluidState f = make_fluid_state(p.fluid, t.system[0].oil_temp_k,
                                        0.5 * (p.pump.deadhead_pressure_pa + p.reservoir.nominal_pressure_pa));
  const double mu40 = kinematic_viscosity_m2_s(p.fluid.type, 313.15) * density_kg_m3(p.fluid, 313.15, 1.0e7);
  const double worn = t.actuator[0].seal_worn_m3[0];
  const SealParams& ps = p.piston_seal;
  const double h = worn / (M_PI * ps.diameter_m * ps.width_m);
  const double healthy = ps.healthy_k_m3_s_pa * mu40 / f.mu_pa_s;
  const double want = healthy + M_PI * ps.diameter_m * h * h * h / (12.0 * f.mu_pa_s * ps.width_m);
  EXPECT_NEAR(t.actuator[0].leak_m3_s_pa[0], want, 1e-12 * want);
  EXPECT_GT(want, healthy);
  // The oil warms under the pumps' heat.
  EXPECT_GT(t.system[0].oil_temp_k, 313.15);
}

// step() allocates nothing after init: loads and vibration drawn, two profiles active, slow
// states advancing (the allocation counter of tests/support, as the EHSA's test).
TEST(HeliPlantTest, StepAllocatesNothingWithProfilesAndSlowStates) {
  ASSERT_TRUE(ehsa::test::alloc_counter_self_test());
  const HeliParams p;
  HeliPlant plant(p, 4);
  plant.set_profiles({{"condition.hs1.hp_clogging", 0.0, 0.3, 0.0, 1.0, kShapeLinear},
                      {"condition.mra1.piston_a_worn_m3", 0.0, 1e-9, 0.0, 1.0, kShapeLinear}});
  HeliSlowStateSettings s;
  s.advance = true;
  plant.set_slow_states(s);
  HeliInputs in;
  in.command = {0.002, 0.01, 0.0, 0.001};
  for (int k = 0; k < 50; ++k) (void)plant.step(in);
  ehsa::test::arm_alloc_counter();
  for (int k = 0; k < 50; ++k) {
    (void)plant.step(in);
    (void)plant.truth();
  }
  const ehsa::test::AllocStats stats = ehsa::test::disarm_alloc_counter();
  EXPECT_EQ(stats.allocations, 0u) << stats.bytes << " bytes";
}

// Same seed, same profiles: the same bits in every state and every sensor reading; another
// seed draws other loads, vibration and noise.
TEST(HeliPlantTest, RerunIsBitIdentical) {
  const HeliParams p;
  auto run = [&](std::uint64_t seed) {
    HeliPlant plant(p, seed);
    plant.set_profiles({{"condition.hs1.hp_clogging", 0.0, 0.4, 0.05, 0.15, kShapeLinear}});
    std::vector<double> rods;
    HeliInputs in;
    in.command = {0.002, 0.01, 0.0, 0.001};
    for (int k = 0; k < 200; ++k) rods.push_back(plant.step(in).actuator[0].rod_m);
    std::vector<double> x = plant.state();
    x.insert(x.end(), rods.begin(), rods.end());
    return x;
  };
  const std::vector<double> a = run(9), b = run(9), c = run(10);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) differs = differs || a[i] != c[i];
  EXPECT_TRUE(differs);
}

// Bad profiles and inputs: ParameterError naming the path and the limit, the plant unchanged.
TEST(HeliPlantTest, BadProfilesAndInputsNameThePathAndTheLimit) {
  const HeliParams p;
  HeliPlant plant(p, 1);
  auto message = [&](const ParameterProfile& prof) -> std::string {
    try {
      plant.set_profiles({prof});
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.path().rfind(prof.path, 0), 0u) << e.path();  // the path, or one of its profile's fields
      return e.what();
    }
    ADD_FAILURE() << "no ParameterError for " << prof.path;
    return {};
  };
  EXPECT_NE(message({"condition.hs1.nope", 0.0, 0.1, 0.0, 1.0, kShapeLinear}).find("no such parameter"),
            std::string::npos);
  const std::string range = message({"condition.hs1.hp_clogging", 0.0, 1.5, 0.0, 1.0, kShapeLinear});
  EXPECT_NE(range.find("0.99"), std::string::npos) << range;
  EXPECT_NE(range.find("1.5"), std::string::npos) << range;
  const std::string other = message({"pump.leakage_ref_m3_s_pa", 5e-13, 1e-12, 0.0, 1.0, kShapeLinear});
  EXPECT_NE(other.find("condition.*"), std::string::npos) << other;
  const std::string order = message({"condition.hs2.oil_temp_k", 313.0, 300.0, 1.0, 0.5, kShapeLinear});
  EXPECT_FALSE(order.empty());
  // Inputs: NaN and out of range, checked before anything moves.
  HeliInputs in;
  in.command.heave_m = std::nan("");
  try {
    (void)plant.step(in);
    ADD_FAILURE() << "no ParameterError";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.path(), "input.heave_m");
  }
  in.command.heave_m = 0.0;
  in.command.tra_m = 0.05;  // the TRA's half stroke is 40 mm
  try {
    (void)plant.step(in);
    ADD_FAILURE() << "no ParameterError";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.path(), "input.tra_m");
    EXPECT_NE(std::string(e.what()).find("0.04"), std::string::npos) << e.what();
  }
  EXPECT_EQ(plant.samples(), 0);
  // A profile value that passes the range but breaks no rule runs; an out-of-range condition
  // given whole is refused by validation.
  HeliCondition c;
  c.hp_clogging[0] = 1.2;
  EXPECT_THROW(plant.set_condition(c), ParameterError);
}

// Flight-window mode: with hold_condition the ODE keeps its condition while the slow states
// accumulate; commit_condition() hands them over; a filter replacement removes the HP deposit
// from the element (ledger still balanced) and keeps the pump's worn volume.
TEST(HeliPlantTest, HeldConditionCommitsAndFilterReplacementKeepsPumpWear) {
  const HeliParams p;
  HeliPlant plant(p, 2);
  HeliSlowStateSettings s;
  s.advance = true;
  s.usage_scale = 1e5;
  s.hold_condition = true;
  plant.set_slow_states(s);
  const double dt = p.controller.sample_period_s;
  for (long k = 0; k < 100; ++k) (void)plant.step(ground(k, dt));
  EXPECT_EQ(plant.condition().hp_clogging[0], 0.0);  // frozen for the fast plant
  EXPECT_GT(plant.slow_states().condition().hp_clogging[0], 0.0);
  plant.commit_condition();
  EXPECT_EQ(plant.condition().hp_clogging[0], plant.slow_states().condition().hp_clogging[0]);
  const double pump = plant.slow_states().pump_worn_m3(0);
  const double deposit = plant.slow_states().ledger(0).hp_m3;
  plant.replace_hp_filter(0);
  plant.commit_condition();
  EXPECT_EQ(plant.condition().hp_clogging[0], 0.0);
  EXPECT_EQ(plant.slow_states().pump_worn_m3(0), pump);
  EXPECT_EQ(plant.slow_states().ledger(0).removed_hp_m3, deposit);
  const DebrisLedger& l = plant.slow_states().ledger(0);
  EXPECT_LE(std::abs(l.balance_m3()), 1e-13 * (l.produced_actuator_m3 + l.produced_pump_m3));
}

// The four position loops on the sensed strokes (controller.loop_feedback = rod-lvdt, a real
// FCC) against the same plant closing on the true strokes, same seed (the same loads,
// vibration and noise draws: the feedback changes no draw order), cruise of the forward-flight
// scenario with loads on, 0.3 s settling then 1 s of statistics per actuator: the error the
// sensed loop sees, its tracking of the target, and how far its strokes move from the
// true-stroke loop's.
TEST(HeliPlantTest, LoopsOnTheSensedStrokesTrackWithinTheSensorError) {
  const HeliScenario sc = heli_scenario("forward-flight");
  auto run = [&](int feedback) {
    HeliParams p;
    p.controller.loop_feedback = feedback;
    HeliPlant plant(p, 21);
    const double dt = p.controller.sample_period_s;
    struct Stats {
      std::array<double, kHeliActuators> meas_rms{}, track_rms{};
      std::vector<double> strokes;
    } st;
    const long settle = 300, n = 1000;
    for (long k = 0; k < settle + n; ++k) {
      HeliInputs in;
      in.command = sc.mission.command(static_cast<double>(k) * dt);
      const HeliSensorFrame f = plant.step(in);
      if (k < settle) continue;
      const HeliTruth& t = plant.truth();
      const std::array<double, 3> z = swash_mix(plant.model().swash(), {in.command.heave_m, in.command.lon_rad, in.command.lat_rad});
      for (int j = 0; j < kHeliActuators; ++j) {
        const auto js = static_cast<std::size_t>(j);
        const double target = j < 3 ? z[js] : in.command.tra_m;
        const double e_meas = f.actuator[js].rod_m - t.actuator[js].stroke_m;
        const double e_track = target - t.actuator[js].stroke_m;
        st.meas_rms[js] += e_meas * e_meas / static_cast<double>(n);
        st.track_rms[js] += e_track * e_track / static_cast<double>(n);
        st.strokes.push_back(t.actuator[js].stroke_m);
      }
    }
    for (auto& v : st.meas_rms) v = std::sqrt(v);
    for (auto& v : st.track_rms) v = std::sqrt(v);
    return st;
  };
  const auto sensed = run(kLoopSensed), truth = run(kLoopTrueStroke);
  const HeliSensorParams& n = HeliParams{}.sensors;
  const double lsb = (n.rod_lvdt.ch.range_max - n.rod_lvdt.ch.range_min) / std::ldexp(1.0, n.rod_lvdt.ch.adc_bits);
  const double sensor_rms = std::sqrt(n.rod_lvdt.ch.noise_sd * n.rod_lvdt.ch.noise_sd + lsb * lsb / 12.0);
  for (int j = 0; j < kHeliActuators; ++j) {
    const auto js = static_cast<std::size_t>(j);
    double d = 0.0;
    for (std::size_t i = js; i < sensed.strokes.size(); i += kHeliActuators) {
      const double e = sensed.strokes[i] - truth.strokes[i];
      d += e * e;
    }
    d = std::sqrt(d / (static_cast<double>(sensed.strokes.size()) / kHeliActuators));
    RecordProperty("meas_rms_um_" + std::to_string(j), std::to_string(sensed.meas_rms[js] * 1e6));
    RecordProperty("track_rms_sensed_um_" + std::to_string(j), std::to_string(sensed.track_rms[js] * 1e6));
    RecordProperty("track_rms_true_um_" + std::to_string(j), std::to_string(truth.track_rms[js] * 1e6));
    RecordProperty("stroke_diff_rms_um_" + std::to_string(j), std::to_string(d * 1e6));
    // What the loop sees: noise (10 um sd) and quantisation (LSB^2 / 12, 2.1 um rms) in
    // quadrature, 10.2 um; the 300 Hz demodulation filter's 0.74 ms lag on the strokes' rates
    // and vibration adds the rest (10.3-10.6 um measured). Bound 10 %.
    EXPECT_NEAR(sensed.meas_rms[js] / sensor_rms, 1.0, 0.10) << j;
    // The closed loop passes the measurement error to the stroke through its complementary
    // low-pass Kv / (s + Kv) (gain <= 1): the strokes of the two runs differ by less than the
    // sensor error (3-7 um measured against 10.4).
    EXPECT_LT(d, sensed.meas_rms[js]) << j;
    // Tracking (target - true stroke, 77-185 um rms, the loop's velocity lag and the loads):
    // the white part of the sensor error reaches the stroke as sigma sqrt(Kv dt / 2) = 1.1 um
    // rms, uncorrelated, in quadrature; the filter lag is 2 % of the loop's 40 ms time
    // constant, so the sensed loop tracks within 3 % of the true-stroke loop (< 1 % measured).
    EXPECT_NEAR(sensed.track_rms[js], truth.track_rms[js], 0.03 * truth.track_rms[js]) << j;
  }
}

// The pump's control-chamber pressure P_c at a campaign history's start-up: the plant's rest
// state, the pool's hover trim blended over 50 ms into the manoeuvre's turn, loads and
// vibration on, 7 C oil (the first flight of seed 4's healthy history 0, where HS01 once sat on
// its relief valve). With the compensator's spool shut P_c drains to the case; it must not pass
// below zero, where only the vapour pin acts (pump.hpp) and the yoke sits on its full-stroke
// stop with the relief valve open. Before the control chamber's absolute tolerance resolved the
// cavitation gate (heli_model.cpp, state_scale) 4 of these 8 seeds went below zero within the
// 0.5 s, to -1.1e7 .. -1.6e8 Pa (in the campaign such a dive reached -2e10 Pa). Bounds: P_c >= 0
// (the exact solution stays above the case pressure, ~3 bar, minus the 2 kPa tolerance); relief
// flow after 0.2 s below 0.5 l/min, the campaign's relief-window limit (closed: ~1e-12 m^3/s).
TEST(HeliPlantTest, StartUpControlPressureStaysOutOfTheCavitatedRegion) {
  HeliParams p;
  p.integrator.max_steps_per_sample = 20000;  // as the life (life.cpp)
  const std::vector<PoolSegment> pool = reference_segment_pool();
  const HeliMission mission = segment_transition(pool.front().segment, pool[2].segment, 0.05);
  const double dt = p.controller.sample_period_s;
  int dived = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    HeliPlant plant(p, seed);
    for (int k = 0; k < kHeliSystems; ++k) plant.set_oil_temperature(k, 280.4);
    plant.commit_condition();
    HeliInputs in;
    in.loads_on = true;
    in.fuel_temp_k = 280.4;
    double min_pc = 1e300, max_relief = 0.0;
    for (long i = 0; i < 500; ++i) {
      in.command = mission.command(static_cast<double>(i) * dt);
      plant.step(in);
      for (int k = 0; k < kHeliSystems; ++k)
        min_pc = std::min(min_pc, plant.state()[static_cast<std::size_t>(HeliLayout::system(k) + PumpState::kControlPressure)]);
      if (i >= 200) max_relief = std::max(max_relief, plant.truth().system[0].relief_m3_s);
    }
    if (min_pc < 0.0 || max_relief > 0.5 / 60000.0) ++dived;
    EXPECT_GE(min_pc, 0.0) << "seed " << seed;
    EXPECT_LT(max_relief, 0.5 / 60000.0) << "seed " << seed;
  }
  EXPECT_EQ(dived, 0);
}
