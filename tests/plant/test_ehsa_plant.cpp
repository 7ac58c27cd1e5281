#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/plant/ehsa/ehsa_model.hpp"
#include "ehsa/plant/ehsa/ehsa_plant.hpp"
#include "plant_test_util.hpp"

using namespace ehsa::plant;
using ehsa::plant::test::mean_of;
using ehsa::plant::test::quiet_params;
using ehsa::core::SensorFrame;

namespace {

constexpr double kPi = 3.14159265358979323846;


PlantInputs open_loop(double current_a) {
  PlantInputs in;
  in.open_loop = true;
  in.current_cmd_a = current_a;
  return in;
}

// Lowest natural frequency (Hz) of the linear 3-DOF chain ground -k_m- case -K_h- rod -k_re-
// load, from K v = w^2 M v: the independent closed form the simulated ring-down is compared to.
double chain_frequency_hz(const MechanicsParams& m, double k_h) {
  Eigen::Matrix3d k;
  k << m.mount_stiffness_n_m + k_h, -k_h, 0.0,
       -k_h, k_h + m.rod_end_stiffness_n_m, -m.rod_end_stiffness_n_m,
       0.0, -m.rod_end_stiffness_n_m, m.rod_end_stiffness_n_m;
  const Eigen::Vector3d inv_sqrt_m(1.0 / std::sqrt(m.case_mass_kg), 1.0 / std::sqrt(m.rod_mass_kg),
                                   1.0 / std::sqrt(m.load_mass_kg));
  const Eigen::Matrix3d a = inv_sqrt_m.asDiagonal() * k * inv_sqrt_m.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(a);
  return std::sqrt(es.eigenvalues().minCoeff()) / (2.0 * kPi);
}

// Ring-down after an external-force step with the valve at null and no friction; frequency
// from the mean period between upward zero crossings of the load speed. Returns {measured,
// 3-DOF closed form, PHYSICS.md formula sqrt(K / m) with K the series stiffness}.
struct RingDown {
  double measured_hz, chain_hz, formula_hz;
};
RingDown ring_down(double mount_n_m, double rod_end_n_m) {
  EhsaParams p = quiet_params();
  p.mechanics.mount_stiffness_n_m = mount_n_m;
  p.mechanics.rod_end_stiffness_n_m = rod_end_n_m;
  p.mechanics.mount_damping_n_s_m = 0.0;
  p.mechanics.rod_end_damping_n_s_m = 0.0;
  p.friction.seal_breakaway_n = 0.0;
  p.friction.seal_pressure_coef_n_pa = 0.0;
  p.friction.viscous_n_s_m = 0.0;
  p.controller.sample_period_s = 5.0e-5;
  p.integrator.rel_tol = 1e-8;
  p.integrator.abs_tol_fraction = 1e-8;
  p.integrator.max_steps_per_sample = 100000;
  EhsaPlant plant(p, 1);
  PlantInputs in = open_loop(0.0);
  for (int k = 0; k < 400; ++k) plant.step(in);  // 20 ms at rest
  in.ext_force_n = 500.0;                        // small step: linear regime
  std::vector<double> crossings;
  double prev = plant.truth().load_vel_m_s;
  for (int k = 0; k < 2400 && crossings.size() < 7; ++k) {
    const double t_prev = plant.time_s();
    plant.step(in);
    const double v = plant.truth().load_vel_m_s;
    if (prev < 0.0 && v >= 0.0) crossings.push_back(t_prev + (plant.time_s() - t_prev) * (-prev) / (v - prev));
    prev = v;
  }
  EXPECT_GE(crossings.size(), 5u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const auto& a = p.actuator;
  const double v1 = a.dead_volume_1_m3 + a.area_1_m2 * 0.5 * a.stroke_m;
  const double v2 = a.dead_volume_2_m3 + a.area_2_m2 * 0.5 * a.stroke_m;
  const auto& t = plant.truth();
  const double k_h = t.beta1_pa * a.area_1_m2 * a.area_1_m2 / v1 + t.beta2_pa * a.area_2_m2 * a.area_2_m2 / v2;
  const double k_series = 1.0 / (1.0 / k_h + 1.0 / mount_n_m + 1.0 / rod_end_n_m);
  return {1.0 / period, chain_frequency_hz(p.mechanics, k_h),
          std::sqrt(k_series / p.mechanics.load_mass_kg) / (2.0 * kPi)};
}


}  // namespace

// PHYSICS.md: no-load rate at rated current about 142 mm/s = Q_R sqrt(20.3 / 7) / A, a figure
// that assumes the spool opening does not depend on the drop. Two checks: (1) the rate equals
// the orifice law of the measured spool opening, C_d w x_s sqrt((ps - pr - pL) / rho) / A, to
// 2 % (clearance flow of the covered lands, pilot, friction transients), with the opening
// x_s + u (u the land underlap, < 0 overlap); (2) it is within 10 %
// of 142 mm/s: the flow force (Merritt 5-66) closes the spool by about 9 % at the full drop
// compared to the 7 MPa rating point, which the idealised figure ignores.
TEST(EhsaPlantTest, NoLoadRateAtRatedCurrentFollowsTheValveOrificeLaw) {
  EhsaParams p = quiet_params();
  p.mechanics.initial_position_m = -0.02;
  EhsaPlant plant(p, 3);
  const PlantInputs in = open_loop(p.servovalve.rated_current_a);
  std::vector<double> v, xs, pl;
  for (int k = 0; k < 250; ++k) {
    plant.step(in);
    if (k >= 100) {
      v.push_back(plant.truth().vel_rel_m_s);
      xs.push_back(plant.truth().spool_m);
      pl.push_back(plant.truth().p1_pa - plant.truth().p2_pa);
    }
  }
  ASSERT_LT(plant.truth().pos_rel_m, 0.5 * p.actuator.stroke_m);  // still short of the stop
  const double rho = plant.truth().density_kg_m3;
  const double opening = mean_of(xs) + p.servovalve.underlap_m;  // u < 0: overlap
  const double law = p.servovalve.orifice_cd * p.servovalve.area_gradient_m * opening *
                     std::sqrt((in.supply_pa - in.return_pa - mean_of(pl)) / rho) / p.actuator.area_1_m2;
  EXPECT_NEAR(mean_of(v) / law, 1.0, 0.02);
  EXPECT_NEAR(mean_of(v) / 0.142, 1.0, 0.10);
  std::printf("no-load rate %.1f mm/s\n", 1e3 * mean_of(v));
}

// PHYSICS.md: omega_h = sqrt(4 beta A^2 / (V_t m)), about 80 Hz for m = 1000 kg on a rigid
// mount. The ring-down frequency must match the 3-DOF closed form to 1 % (valve and leakage
// damping shift a damped frequency by zeta^2 / 2 < 0.1 %; zero-crossing timing at 20 kHz) and
// the two-parameter formula to 2 % (it ignores the 5 kg rod).
TEST(EhsaPlantTest, HydraulicNaturalFrequencyMatchesClosedFormOnRigidMount) {
  const RingDown r = ring_down(1.0e12, 1.0e12);
  EXPECT_NEAR(r.measured_hz / r.chain_hz, 1.0, 0.01);
  EXPECT_NEAR(r.measured_hz / r.formula_hz, 1.0, 0.02);
  EXPECT_NEAR(r.measured_hz, 80.0, 4.0);  // PHYSICS.md "about 80 Hz" with the model's beta
  std::printf("rigid: %.2f Hz (chain %.2f, formula %.2f)\n", r.measured_hz, r.chain_hz, r.formula_hz);
}

// The same with the 1e8 N/m mount in series: about 42 Hz (PHYSICS.md).
TEST(EhsaPlantTest, HydraulicNaturalFrequencyDropsWithMountCompliance) {
  const RingDown r = ring_down(1.0e8, 1.0e12);
  EXPECT_NEAR(r.measured_hz / r.chain_hz, 1.0, 0.01);
  EXPECT_NEAR(r.measured_hz / r.formula_hz, 1.0, 0.02);
  EXPECT_NEAR(r.measured_hz, 42.0, 2.5);
  std::printf("mount 1e8: %.2f Hz (chain %.2f, formula %.2f)\n", r.measured_hz, r.chain_hz, r.formula_hz);
}

// Seed 000 eq. (1) with the rod blocked (surface on a 1e10 N/m spring): at steady state the
// valve feeds exactly the leakage, Q1 = Q_leak = k1 dp + k2 sqrt(dp). The model's leakage is
// compared to eq. (1) with the exact root (smoothing error < 0.25 % above 10 bar, dp0 = 1 bar)
// and the valve flow to the leakage (mass balance; the rod still creeps by Q / A on the spring,
// 1e-4 of the flow): 1 %.
TEST(EhsaPlantTest, LeakageFlowFollowsEquationOneWithTheRodBlocked) {
  EhsaParams p = quiet_params();
  p.leakage.k1_m3_s_pa = 2.0e-13;
  p.leakage.k2_m3_s_sqrtpa = 3.0e-10;
  p.mechanics.load_stiffness_n_m = 1.0e10;
  for (double current : {0.0002, 0.0005, 0.001}) {
    EhsaPlant plant(p, 5);
    const PlantInputs in = open_loop(current);
    // Settling time constant (V / beta) / (K_c + k1) is about 0.3 s near null: run 3 s.
    for (int k = 0; k < 3000; ++k) plant.step(in);
    const auto& t = plant.truth();
    const double dp = t.p1_pa - t.p2_pa;
    ASSERT_GT(dp, 1.0e6);
    const double eq1 = p.leakage.k1_m3_s_pa * dp + p.leakage.k2_m3_s_sqrtpa * std::sqrt(dp);
    EXPECT_NEAR(t.leak_m3_s / eq1, 1.0, 0.0025) << current;
    EXPECT_NEAR(t.q1_m3_s / t.leak_m3_s, 1.0, 0.01) << current;
    EXPECT_NEAR(-t.q2_m3_s / t.leak_m3_s, 1.0, 0.01) << current;
  }
}

// Seed 000 section 1: the loop hides leakage by opening the valve; the spool offset grows by
// about dQ_leak / K_q, K_q = dQ1/dx_s of the valve at the operating point (central difference
// of the valve component). 10 %: K_q changes across the offset (near null the flow leaves the
// laminar clearance regime), and the loop's steady state still carries noise.
TEST(EhsaPlantTest, SteadySpoolOffsetGrowsWithLeakageAsLeakOverFlowGain) {
  auto hold = [](double k1, double* leak, double* spool, double* kq) {
    EhsaParams p = quiet_params();
    p.leakage.k1_m3_s_pa = k1;
    EhsaPlant plant(p, 11);
    PlantInputs in;
    in.ext_force_n = -20000.0;  // pushes the rod in: p1 > p2 holds it
    std::vector<double> l, s;
    for (int k = 0; k < 1500; ++k) {
      plant.step(in);
      if (k >= 1000) {
        l.push_back(plant.truth().leak_m3_s);
        s.push_back(plant.truth().spool_m);
      }
    }
    *leak = mean_of(l);
    *spool = mean_of(s);
    EhsaModel m(p);
    ModelInputs mi;
    m.set_inputs(mi);
    auto x = m.rest_state(mi.supply_pa, mi.return_pa);
    x[EhsaModel::kP1] = plant.truth().p1_pa;
    x[EhsaModel::kP2] = plant.truth().p2_pa;
    const double h = 2.0e-7;
    x[EhsaModel::kSpool] = *spool + h;
    const double qp = m.aux(0.0, x.data()).valve.q1;
    x[EhsaModel::kSpool] = *spool - h;
    const double qm = m.aux(0.0, x.data()).valve.q1;
    *kq = (qp - qm) / (2.0 * h);
  };
  double leak0, spool0, kq0, leak1, spool1, kq1;
  hold(4.0e-15, &leak0, &spool0, &kq0);
  hold(4.0e-13, &leak1, &spool1, &kq1);
  const double kq = 0.5 * (kq0 + kq1);
  EXPECT_GT(spool1 - spool0, 0.0);
  EXPECT_NEAR((spool1 - spool0) / ((leak1 - leak0) / kq), 1.0, 0.10);
}

// PHYSICS.md: closed-loop -3 dB at 3-6 Hz with Kv 20-35 1/s. Gain of true rod position over
// command (0.5 mm sines, noise on) measured at 1-8 Hz; the -3 dB point by log interpolation.
TEST(EhsaPlantTest, ClosedLoopBandwidthLiesInTheReferenceRange) {
  const EhsaParams p;
  auto gain_at = [&](double f_hz) {
    EhsaPlant plant(p, 21);
    PlantInputs in;
    const double amp = 0.0005, dt = plant.sample_period_s(), w = 2.0 * kPi * f_hz;
    const int settle = static_cast<int>(1.0 / dt), n = static_cast<int>(std::ceil(3.0 / f_hz / dt));
    double c = 0.0, s = 0.0;
    for (int k = 0; k < settle + n; ++k) {
      const double t = k * dt;
      in.pos_cmd_m = amp * std::sin(w * t);
      plant.step(in);
      if (k >= settle) {
        c += plant.truth().pos_rel_m * std::cos(w * plant.time_s());
        s += plant.truth().pos_rel_m * std::sin(w * plant.time_s());
      }
    }
    return 2.0 * std::hypot(c, s) / n / amp;
  };
  double f_prev = 1.0, db_prev = 20.0 * std::log10(gain_at(f_prev)), f3 = -1.0;
  for (double f = 2.0; f <= 10.0; f += 1.0) {
    const double db = 20.0 * std::log10(gain_at(f));
    if (db < -3.0) {
      f3 = f_prev * std::pow(f / f_prev, (-3.0 - db_prev) / (db - db_prev));
      break;
    }
    f_prev = f;
    db_prev = db;
  }
  EXPECT_GE(f3, 3.0);
  EXPECT_LE(f3, 6.0);
  std::printf("closed loop -3 dB at %.2f Hz\n", f3);
}

// Mass conservation per chamber: integral of (Q1 - Q_leak) dt = dV1 + integral of V1 / beta1
// dp1, with the rod moving under an open-loop current sine. Trapezoids at 10 us on a 50 Hz
// motion: (w dt)^2 / 12 = 8e-6 relative; CVODE at rel_tol 1e-9. Tolerance 1e-4 of the
// integral of |Q1| dt.
TEST(EhsaPlantTest, ChamberFlowsConserveMass) {
  EhsaParams p = quiet_params();
  p.controller.sample_period_s = 1.0e-5;
  p.integrator.rel_tol = 1e-9;
  p.integrator.abs_tol_fraction = 1e-9;
  p.integrator.max_steps_per_sample = 100000;
  p.leakage.k1_m3_s_pa = 2.0e-13;
  EhsaPlant plant(p, 9);
  const auto& a = p.actuator;
  auto state = [&](double* v1, double* p1, double* beta, double* qnet, double* q) {
    const auto& t = plant.truth();
    *v1 = a.dead_volume_1_m3 + a.area_1_m2 * (0.5 * a.stroke_m + t.pos_rel_m);
    *p1 = t.p1_pa;
    *beta = t.beta1_pa;
    *qnet = t.q1_m3_s - t.leak_m3_s;
    *q = std::fabs(t.q1_m3_s);
  };
  PlantInputs in = open_loop(0.0);
  double v0, p0, b0, qn0, qa0;
  state(&v0, &p0, &b0, &qn0, &qa0);
  const double v_start = v0;
  double lhs = 0.0, compress = 0.0, scale = 0.0;
  for (int k = 0; k < 5000; ++k) {
    in.current_cmd_a = 0.006 * std::sin(2.0 * kPi * 50.0 * k * 1e-5);
    plant.step(in);
    double v, pr, b, qn, qa;
    state(&v, &pr, &b, &qn, &qa);
    lhs += 0.5 * (qn + qn0) * 1e-5;
    scale += 0.5 * (qa + qa0) * 1e-5;
    compress += 0.5 * (v / b + v0 / b0) * (pr - p0);
    v0 = v; p0 = pr; b0 = b; qn0 = qn; qa0 = qa;
  }
  ASSERT_GT(scale, 1e-6);
  EXPECT_NEAR(lhs, (v0 - v_start) + compress, 1e-4 * scale);
}

// The analytic (dual-number) Jacobian against central differences of the right-hand side at
// states away from the non-smooth points (end stops, nozzle contact). Each column is scaled by
// its state's magnitude; 1e-5 of the column norm covers the O(h^2) truncation at h = 1e-5 of
// that magnitude and round-off.
TEST(EhsaPlantTest, AnalyticJacobianMatchesFiniteDifferences) {
  EhsaParams p;
  p.leakage.k2_m3_s_sqrtpa = 1.0e-10;
  EhsaModel m(p);
  ModelInputs mi;
  mi.held.value[ModelInputs::kHeldCurrent] = {0.002, 0.004};  // ramps over the sample
  mi.held.value[ModelInputs::kHeldAeroForce] = {0.0, 1500.0};
  mi.aero_stiffness_n_m = -3.0e5;
  m.set_inputs(mi);
  const auto rest = m.rest_state(mi.supply_pa, mi.return_pa);
  const auto scale = m.state_scale();
  std::vector<EhsaModel::State> states{rest};
  EhsaModel::State moving = rest;
  const double shifts[EhsaModel::kN] = {0.004, 2e-4, 0.3, 1.2e6, -0.8e6, 1.5e-4, 0.01,
                                        3.0e6, -2.0e6, 2e-5, 0.01, 0.005, 0.05, 0.0049, 0.048};
  for (int i = 0; i < EhsaModel::kN; ++i) moving[i] += shifts[i];
  states.push_back(moving);
  for (const auto& x0 : states) {
    double jac[EhsaModel::kN * EhsaModel::kN];
    ASSERT_TRUE(m.jacobian(0.0005, x0.data(), jac));
    for (int col = 0; col < EhsaModel::kN; ++col) {
      const double h = 1e-5 * scale[col];
      EhsaModel::State xp = x0, xm = x0;
      xp[col] += h;
      xm[col] -= h;
      double fp[EhsaModel::kN], fm[EhsaModel::kN];
      ASSERT_TRUE(m.rhs(0.0005, xp.data(), fp));
      ASSERT_TRUE(m.rhs(0.0005, xm.data(), fm));
      double norm = 0.0;
      for (int row = 0; row < EhsaModel::kN; ++row)
        norm = std::fmax(norm, std::fabs(jac[col * EhsaModel::kN + row] * scale[col]));
      for (int row = 0; row < EhsaModel::kN; ++row) {
        const double fd = (fp[row] - fm[row]) / (2.0 * h) * scale[col];
        EXPECT_NEAR(jac[col * EhsaModel::kN + row] * scale[col], fd, 1e-5 * norm + 1e-300)
            << "row " << row << " col " << col;
      }
    }
  }
}

TEST(EhsaPlantTest, SameSeedGivesBitIdenticalFramesAndAnotherSeedDiffers) {
  const EhsaParams p;
  EhsaPlant a(p, 77), b(p, 77), c(p, 78);
  PlantInputs in;
  in.on_ground = false;
  in.airspeed_m_s = 110.0;
  in.altitude_m = 200.0;
  bool any_diff = false;
  for (int k = 0; k < 500; ++k) {
    in.pos_cmd_m = 0.004 * std::sin(2.0 * kPi * 1.5 * k * 1e-3);
    const SensorFrame fa = a.step(in), fb = b.step(in), fc = c.step(in);
    ASSERT_EQ(std::memcmp(&fa.value[ehsa::core::kChPos], &fb.value[ehsa::core::kChPos], sizeof(double)), 0);
    ASSERT_EQ(std::memcmp(&fa.value[ehsa::core::kChDp], &fb.value[ehsa::core::kChDp], sizeof(double)), 0);
    ASSERT_EQ(std::memcmp(&fa.value[ehsa::core::kChSpool], &fb.value[ehsa::core::kChSpool], sizeof(double)), 0);
    ASSERT_EQ(std::memcmp(&fa.value[ehsa::core::kChCurrent], &fb.value[ehsa::core::kChCurrent], sizeof(double)), 0);
    ASSERT_EQ(fa.time_us, fb.time_us);
    ASSERT_EQ(fa.valid, fb.valid);
    any_diff = any_diff || fa.value[ehsa::core::kChPos] != fc.value[ehsa::core::kChPos];
  }
  EXPECT_TRUE(any_diff);
}

// Frames are on the fixed grid, in SI, and p1/p2 are flagged invalid unless fitted.
// A dP transducer zero offset (sensors.dp_offset_pa, a sensor fault) shifts the dP reading by the
// offset and nothing else: same seed, same noise draws, the truth unchanged; the readings differ
// by the offset within one ADC step (50 MPa / 2^14 = 3.05 kPa: the two values quantise apart).
TEST(EhsaPlantTest, DpTransducerOffsetShiftsOnlyTheDpReading) {
  EhsaParams p;
  EhsaParams q = p;
  q.sensors.dp_offset_pa = 1.0e6;
  EhsaPlant a(p, 5), b(q, 5);
  PlantInputs in;
  in.pos_cmd_m = 0.002;
  for (int k = 0; k < 300; ++k) {
    const auto fa = a.step(in);
    const auto fb = b.step(in);
    EXPECT_NEAR(fb.value[ehsa::core::kChDp] - fa.value[ehsa::core::kChDp], 1.0e6, 3.1e3);
    EXPECT_EQ(fb.value[ehsa::core::kChPos], fa.value[ehsa::core::kChPos]);
  }
  EXPECT_EQ(a.truth().p1_pa, b.truth().p1_pa);
}

TEST(EhsaPlantTest, FramesAdvanceOneSamplePeriodWithValidityBits) {
  EhsaParams p;
  EhsaPlant plant(p, 1);
  PlantInputs in;
  for (int k = 1; k <= 5; ++k) {
    const SensorFrame f = plant.step(in);
    EXPECT_EQ(f.time_us, static_cast<std::uint64_t>(k) * 1000u);
    using namespace ehsa::core;
    EXPECT_EQ(f.valid, kEhsaAllChannels & ~(channel_bit(kChP1) | channel_bit(kChP2)));
    EXPECT_NEAR(f.value[ehsa::core::kChSupply], in.supply_pa, 1e6);  // noise 0.05 MPa + 12-bit LSB 8.5 kPa
  }
  p.sensors.chamber_pressures_fitted = true;
  EhsaPlant fitted(p, 1);
  EXPECT_EQ(fitted.step(in).valid, ehsa::core::kEhsaAllChannels);
}

TEST(EhsaPlantTest, RejectsNonFiniteAndOutOfRangeInputsNamingThem) {
  EhsaPlant plant(EhsaParams{}, 1);
  PlantInputs in;
  in.pos_cmd_m = std::numeric_limits<double>::quiet_NaN();
  try {
    plant.step(in);
    FAIL() << "NaN command accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("input.pos_cmd_m"), std::string::npos) << e.what();
  }
  in.pos_cmd_m = 0.0;
  in.oil_temp_k = 600.0;
  try {
    plant.step(in);
    FAIL() << "600 K accepted";
  } catch (const ParameterError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("input.oil_temp_k"), std::string::npos) << msg;
    EXPECT_NE(msg.find("600"), std::string::npos) << msg;
    EXPECT_NE(msg.find("450"), std::string::npos) << msg;
  }
  EXPECT_EQ(plant.stats().samples, 0);  // rejected inputs advance nothing
}

TEST(EhsaPlantTest, ConstructorAndSetParamsRejectInvalidParametersAndKeepTheOldOnes) {
  EhsaParams bad;
  bad.mechanics.load_mass_kg = -1.0;
  EXPECT_THROW(EhsaPlant(bad, 1), ParameterError);
  EhsaPlant plant(EhsaParams{}, 1);
  EXPECT_THROW(plant.set_params(bad), ParameterError);
  plant.step(PlantInputs{});
  EXPECT_EQ(plant.params().mechanics.load_mass_kg, EhsaParams{}.mechanics.load_mass_kg);
  EhsaParams good;
  good.leakage.k1_m3_s_pa = 3.3e-13;
  plant.set_params(good);
  plant.step(PlantInputs{});
  EXPECT_EQ(plant.params().leakage.k1_m3_s_pa, 3.3e-13);  // exact: applied, not adjusted
}

// A solver failure names the call, the flag, the time and the state: one internal step per
// sample at a 1e-10 tolerance cannot reach the stop time.
TEST(EhsaPlantTest, SolverFailureReportsCallFlagTimeAndState) {
  EhsaParams p;
  p.integrator.max_steps_per_sample = 1;
  p.integrator.rel_tol = 1e-10;
  EhsaPlant plant(p, 1);
  PlantInputs in;
  in.pos_cmd_m = 0.01;
  try {
    for (int k = 0; k < 10; ++k) plant.step(in);
    FAIL() << "no solver failure";
  } catch (const SolverError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.call(), "CVode");
    EXPECT_NE(msg.find("CV_TOO_MUCH_WORK"), std::string::npos) << msg;
    EXPECT_NE(msg.find("t = "), std::string::npos) << msg;
    EXPECT_EQ(e.state().size(), static_cast<std::size_t>(EhsaModel::kN));
    EXPECT_GE(e.time_s(), 0.0);
  }
}

// A progressive profile drives the parameter through visit_params on the plant's clock, and
// the leakage the plant computes follows it.
TEST(EhsaPlantTest, ProfileRampsLeakageOverTime) {
  EhsaParams p;
  EhsaPlant plant(p, 1);
  plant.set_profiles({{"leakage.k1_m3_s_pa", 4e-15, 4e-13, 0.1, 0.3, kShapeLinear}});
  PlantInputs in;
  in.ext_force_n = -15000.0;
  double leak_early = 0.0;
  for (int k = 0; k < 400; ++k) {
    plant.step(in);
    if (k == 99) leak_early = plant.truth().leak_m3_s;
    if (k == 200) {  // applied at the step start, t = 0.200 s: halfway
      EXPECT_NEAR(plant.params().leakage.k1_m3_s_pa, 4e-15 + (4e-13 - 4e-15) * 0.5, 1e-27);
    }
  }
  EXPECT_EQ(plant.params().leakage.k1_m3_s_pa, 4e-13);
  EXPECT_GT(plant.truth().leak_m3_s, 50.0 * leak_early);  // 100x k1 at about the same dp
  EXPECT_THROW(plant.set_profiles({{"leakage.nope", 0, 1, 0, 1, kShapeLinear}}), ParameterError);
}

// On ground there is no aerodynamic load and no gust; airborne the hinge moment loads the rod.
TEST(EhsaPlantTest, AerodynamicLoadOnlyWhenAirborne) {
  EhsaPlant ground(EhsaParams{}, 1), air(EhsaParams{}, 1);
  PlantInputs in;
  PlantInputs fly;
  fly.on_ground = false;
  fly.airspeed_m_s = 120.0;
  fly.altitude_m = 100.0;
  for (int k = 0; k < 200; ++k) {
    ground.step(in);
    air.step(fly);
  }
  EXPECT_EQ(ground.truth().aero_force_n, 0.0);
  EXPECT_EQ(ground.truth().gust_m_s, 0.0);
  EXPECT_LT(air.truth().aero_force_n, -1000.0);  // C_h_alpha alpha < 0 at alpha = 0.05 rad
  EXPECT_NE(air.truth().gust_m_s, 0.0);
  // The loop holds position against it: the hydraulic force balances the hinge load. 20 %:
  // gusts keep the surface moving, so inertia and seal friction take part of the load.
  EXPECT_NEAR(air.truth().hydraulic_force_n / -air.truth().aero_force_n, 1.0, 0.2);
}

// The integrator options change cost, not physics: Eigen's LU and SUNLinSol_Dense factor the
// same matrix (round-off differences only), and difference-quotient Jacobians change Newton's
// convergence but not the converged solution. Open loop (a closed loop would amplify round-off
// through flipped ADC codes), 3 mA at 2 Hz, tolerances 1e-8 so that the integration error
// (about 1e-8 of the 0.1 m/s motion over 1 ms steps) is far below the 1e-8 m bound.
TEST(EhsaPlantTest, LinearSolverAndJacobianChoicesAgreeWithinTolerance) {
  EhsaParams a;
  a.integrator.rel_tol = 1e-8;
  a.integrator.abs_tol_fraction = 1e-8;
  a.integrator.max_steps_per_sample = 100000;
  EhsaParams b = a;
  b.integrator.linear_solver = kLinSolSundialsDense;
  EhsaParams c = a;
  c.integrator.analytic_jacobian = false;
  EhsaPlant pa(a, 5), pb(b, 5), pc(c, 5);
  PlantInputs in = open_loop(0.0);
  double worst_b = 0.0, worst_c = 0.0;
  for (int k = 0; k < 400; ++k) {
    in.current_cmd_a = 0.003 * std::sin(2.0 * kPi * 2.0 * k * 1e-3);
    pa.step(in);
    pb.step(in);
    pc.step(in);
    worst_b = std::fmax(worst_b, std::fabs(pa.truth().pos_rel_m - pb.truth().pos_rel_m));
    worst_c = std::fmax(worst_c, std::fabs(pa.truth().pos_rel_m - pc.truth().pos_rel_m));
  }
  EXPECT_GT(std::fabs(pa.truth().pos_rel_m), 1e-3);  // it did move
  EXPECT_LT(worst_b, 1e-8);
  EXPECT_LT(worst_c, 1e-8);
  // Difference quotients cost kN extra right-hand sides per Jacobian.
  EXPECT_GT(pc.stats().rhs_evals, pa.stats().rhs_evals);
}

// The accuracy the default integrator settings are documented with (params.hpp): against a
// 1e-8 reference on the benchmark's airborne 1.5 Hz, 4 mm motion (rod noise off, so the two
// runs see the same ADC codes), rms errors about 3 um at the rod, 0.3-0.5 bar in p1, 0.2 um at the
// spool (1.7 um, 0.18 bar and 0.12 um since the EHSA's 0.5 ms step limit). The bounds are those figures with a 1.5-2x margin; they fail if a change to the model or
// the tolerances degrades the default accuracy.
TEST(EhsaPlantTest, DefaultToleranceMeetsItsDocumentedAccuracy) {
  EhsaParams p;
  p.sensors.rod_lvdt.ch.noise_sd = 0.0;
  EhsaParams ref = p;
  ref.integrator.rel_tol = 1e-8;
  ref.integrator.abs_tol_fraction = 1e-8;
  ref.integrator.max_order = 5;
  ref.integrator.max_steps_per_sample = 100000;
  EhsaPlant a(ref, 7), b(p, 7);
  PlantInputs in;
  in.on_ground = false;
  in.airspeed_m_s = 110.0;
  in.altitude_m = 300.0;
  double ex = 0.0, ep = 0.0, es = 0.0;
  int m = 0;
  for (int k = 0; k < 1500; ++k) {
    in.pos_cmd_m = 0.004 * std::sin(2.0 * kPi * 1.5 * k * 1e-3);
    a.step(in);
    b.step(in);
    if (k < 200) continue;
    const auto& ta = a.truth();
    const auto& tb = b.truth();
    ex += std::pow(ta.pos_rel_m - tb.pos_rel_m, 2);
    ep += std::pow(ta.p1_pa - tb.p1_pa, 2);
    es += std::pow(ta.spool_m - tb.spool_m, 2);
    ++m;
  }
  EXPECT_LT(std::sqrt(ex / m), 6.0e-6);
  EXPECT_LT(std::sqrt(ep / m), 0.8e5);
  EXPECT_LT(std::sqrt(es / m), 0.5e-6);
  std::printf("default vs reference rms: rod %.2g m, p1 %.2g Pa, spool %.2g m\n", std::sqrt(ex / m),
              std::sqrt(ep / m), std::sqrt(es / m));
}

// ---------------------------------------------------------------------------------------------
// Degradation profiles resolved once, and new parameters applied by reinitialising CVODE.

namespace {
PlantInputs airborne() {
  PlantInputs in;
  in.on_ground = false;
  in.airspeed_m_s = 110.0;
  in.altitude_m = 300.0;
  return in;
}
}  // namespace

// Five ramps at once, in every dependency class (leakage read live by the RHS, the valve's
// constants, the fluid state, the chamber geometry, the mechanics' constants): the run is bit
// for bit the one the string-lookup implementation produced (path search, full validate() and
// a parameter copy every sample; recorded at commit fa6d5b6 with the same inputs and seed, and
// re-recorded with the geometric null region of the valve and again with the EHSA's integrator
// defaults (max step 0.5 ms, tighter mechanical tolerances), which change every trajectory).
TEST(EhsaPlantProfileTest, ResolvedPathsReproduceTheStringLookupRunBitForBit) {
  EhsaPlant plant(EhsaParams{}, 42);
  plant.set_profiles({{"leakage.k1_m3_s_pa", 4e-15, 3e-13, 0.2, 1.2, kShapeLinear},
                      {"servovalve.magnet_strength", 1.0, 0.8, 0.1, 1.4, kShapeExp},
                      {"fluid.air_content", 0.001, 0.01, 0.0, 1.0, kShapeLinear},
                      {"actuator.dead_volume_1_m3", 3e-5, 5e-5, 0.5, 1.0, kShapeLinear},
                      {"mechanics.rod_end_stiffness_n_m", 3e8, 1.5e8, 0.3, 0.9, kShapeLinear}});
  PlantInputs in = airborne();
  double sum_pos = 0.0, sum_dp = 0.0;
  for (int k = 0; k < 1500; ++k) {
    in.pos_cmd_m = 0.004 * std::sin(2.0 * kPi * 1.5 * k * 1e-3);
    in.ext_force_n = k < 700 ? 2000.0 : -8000.0;
    const auto f = plant.step(in);
    sum_pos += f.value[ehsa::core::kChPos];
    sum_dp += f.value[ehsa::core::kChDp];
  }
  const PlantTruth& t = plant.truth();
  EXPECT_EQ(sum_pos, 0x1.0ce99999999abp-2);
  EXPECT_EQ(sum_dp, 0x1.11345e9c8cp+31);
  EXPECT_EQ(t.pos_rel_m, 0x1.9e321ab4aa678p-9);
  EXPECT_EQ(t.p1_pa, 0x1.7b10d6987802ap+23);
  EXPECT_EQ(t.p2_pa, 0x1.0840f52ceb1b4p+23);
  EXPECT_EQ(t.spool_m, 0x1.a55ad0fa38fep-15);
  EXPECT_EQ(t.coil_current_a, 0x1.b24dfb7dd77d1p-10);
  EXPECT_EQ(t.leak_m3_s, 0x1.2ef81d5794544p-20);
  EXPECT_EQ(plant.stats().steps, 4425);
  EXPECT_EQ(plant.stats().rhs_evals, 5268);
  // A ramp changes its field a little every sample, like a held input: no restart.
  EXPECT_EQ(plant.stats().reinits, 0);
  EXPECT_EQ(plant.stats().rebuilds, 0);
  EXPECT_EQ(plant.params().servovalve.magnet_strength, 0.8);
}

// A profile faster than the sample grid is a jump of the RHS: applied with one CVodeReInit at
// the sample it lands on, never a rebuild; the leakage follows eq. (1) with the new k1 after.
TEST(EhsaPlantProfileTest, StepProfileReinitialisesCvodeOnceAndNeverRebuildsIt) {
  EhsaPlant plant(EhsaParams{}, 3);
  plant.set_profiles({{"leakage.k1_m3_s_pa", 4e-15, 4e-13, 0.25, 0.25, kShapeLinear}});
  PlantInputs in;
  in.ext_force_n = -15000.0;
  for (int k = 0; k < 400; ++k) {
    plant.step(in);
    // The value is `from` up to t0_s inclusive: the jump lands on the sample after 0.25 s.
    if (k == 250) {
      EXPECT_EQ(plant.stats().reinits, 0);
    }
    if (k == 251) {
      EXPECT_EQ(plant.stats().reinits, 1);
    }
  }
  EXPECT_EQ(plant.stats().reinits, 1);
  EXPECT_EQ(plant.stats().rebuilds, 0);
  const PlantTruth& t = plant.truth();
  EXPECT_NEAR(t.leak_m3_s, 4e-13 * (t.p1_pa - t.p2_pa), 1e-9 * std::fabs(t.leak_m3_s));
  EXPECT_EQ(plant.stats().samples, 400);
}

// set_params reinitialises CVODE at the current state (counted), a new linear solver or
// Jacobian source rebuilds it; the statistics carry over both.
TEST(EhsaPlantProfileTest, SetParamsReinitialisesCvodeAndOnlyANewLinearSolverRebuildsIt) {
  EhsaPlant plant(EhsaParams{}, 5);
  PlantInputs in;
  in.pos_cmd_m = 0.002;
  for (int k = 0; k < 100; ++k) plant.step(in);
  const long steps_before = plant.stats().steps;
  EhsaParams p = plant.params();
  p.leakage.k1_m3_s_pa = 1e-13;
  p.integrator.rel_tol = 5e-4;
  plant.set_params(p);
  for (int k = 0; k < 100; ++k) plant.step(in);
  EXPECT_EQ(plant.stats().reinits, 1);
  EXPECT_EQ(plant.stats().rebuilds, 0);
  EXPECT_GT(plant.stats().steps, steps_before);  // carried over the reinit
  p.integrator.linear_solver = kLinSolSundialsDense;
  plant.set_params(p);
  for (int k = 0; k < 100; ++k) plant.step(in);
  EXPECT_EQ(plant.stats().reinits, 1);
  EXPECT_EQ(plant.stats().rebuilds, 1);
  EXPECT_NEAR(plant.truth().pos_rel_m, 0.002, 2e-4);  // still tracking
}

// Only the moved value is range-checked per sample, but the cross-field rules run whenever a
// profile moved something: a magnetic spring ramped past the armature's static stability
// (K_a + K_w (r + b)^2 - K_m = 7.8 N m/rad at the reference) stops the run there, naming it.
TEST(EhsaPlantProfileTest, ProfileCrossingACrossFieldRuleThrowsAtThatSample) {
  EhsaPlant plant(EhsaParams{}, 1);
  plant.set_profiles({{"servovalve.magnetic_spring_n_m_rad", 2.4, 12.4, 0.0, 1.0, kShapeLinear}});
  int failed_at = -1;
  try {
    for (int k = 0; k < 1000; ++k) {
      failed_at = k;
      plant.step(PlantInputs{});
    }
    failed_at = -1;
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.path(), "servovalve.magnetic_spring_n_m_rad");
  }
  // K_m = 2.4 + 10 t reaches 7.8 at t = 0.54 s: the sample starting there.
  EXPECT_EQ(failed_at, 540);
}

// The sample grid and the integrator settings are not profile targets (set_params reinitialises
// CVODE for them); an unknown path or a non-double field is refused as before; a refused list
// leaves the previous profiles in place.
TEST(EhsaPlantProfileTest, RejectsProfilesOnTheGridTheIntegratorAndUnknownFields) {
  EhsaPlant plant(EhsaParams{}, 1);
  plant.set_profiles({{"leakage.k1_m3_s_pa", 4e-15, 8e-15, 0.0, 0.01, kShapeLinear}});
  EXPECT_THROW(plant.set_profiles({{"controller.sample_period_s", 1e-3, 2e-3, 0, 1, kShapeLinear}}), ParameterError);
  EXPECT_THROW(plant.set_profiles({{"integrator.rel_tol", 1e-3, 1e-4, 0, 1, kShapeLinear}}), ParameterError);
  EXPECT_THROW(plant.set_profiles({{"integrator.max_order", 1, 2, 0, 1, kShapeLinear}}), ParameterError);
  EXPECT_THROW(plant.set_profiles({{"leakage.nope", 0, 1, 0, 1, kShapeLinear}}), ParameterError);
  for (int k = 0; k < 20; ++k) plant.step(PlantInputs{});
  EXPECT_EQ(plant.params().leakage.k1_m3_s_pa, 8e-15);  // the first list still applies
}

// A profile on an LVDT's bandwidth re-discretises its demodulation filter (the sensor filter is
// derived state, refreshed when its field moves): at 2 Hz the reading of a rod moving at about
// 20 mm/s lags the truth by the filter's delay 2 z / w = 0.11 s, i.e. by millimetres, where at
// the reference 300 Hz it lags by micrometres.
TEST(EhsaPlantProfileTest, LvdtBandwidthProfileReconfiguresTheDemodulationFilter) {
  EhsaParams p;
  p.sensors.rod_lvdt.ch.noise_sd = 0.0;
  EhsaPlant slow(p, 1), ref(p, 1);
  slow.set_profiles({{"sensors.rod_lvdt.bandwidth_hz", 300.0, 2.0, 0.0, 0.0, kShapeLinear}});
  PlantInputs in;
  double lag_slow = 0.0, lag_ref = 0.0;
  for (int k = 0; k < 300; ++k) {
    in.pos_cmd_m = 0.02 * 1e-3 * k;  // 20 mm/s ramp
    const double m_slow = slow.step(in).value[ehsa::core::kChPos];
    const double m_ref = ref.step(in).value[ehsa::core::kChPos];
    lag_slow = slow.truth().pos_rel_m - m_slow;
    lag_ref = ref.truth().pos_rel_m - m_ref;
  }
  EXPECT_GT(lag_slow, 1e-3);
  EXPECT_LT(std::fabs(lag_ref), 5e-5);
}
