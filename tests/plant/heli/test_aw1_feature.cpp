// Seed 001's F_Aw1 in flight (eq. 20 as the text defines it, HELICOPTER.md 4.1): the chamber dP
// of a half over its valve's spool position. With the rod free the valve feeds the leak path and
// the piston, K_q x_s = A v + (K_c + k) dP, so the core's in-flight fit
// (features/pressure_gain.hpp, kSpoolOnPressureAndSpeed) regresses the spool on dP and the rod
// speed together and returns (K_c + k) / K_q (m/Pa): linear in the leak coefficient k of the
// half's piston seal (eq. 12 from its worn volume), with A / K_q fitted beside it.
//
// Measured on the plant (tail-rotor actuator, half a, cruise, 40 C, one 2 s window per level, the
// test below): the feature goes from 1.02e-12 to 1.77e-12 m/Pa between a new seal and 2.7 mm^3
// worn (k 4e-15 -> 5.0e-13 m^3/(s Pa)); from one window to the next it moves by about 3 %. On the main-rotor actuators the same fit does not resolve
// the seal (README, seed 001 section): that is a finding, not a check, and has no test here.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "ehsa/core/heli_channels.hpp"
#include "ehsa/features/window_extractors.hpp"
#include "ehsa/plant/heli/heli_frame.hpp"
#include "ehsa/plant/heli/heli_plant.hpp"
#include "ehsa/plant/heli/life.hpp"
#include "ehsa/plant/heli/mission.hpp"

using namespace ehsa;
using namespace ehsa::plant;
namespace H = ehsa::core::heli;

namespace {

struct Aw1Point {
  double k_m3_s_pa = 0.0;   ///< truth: the TRA's piston-seal A leak coefficient
  double aw1_m_pa = 0.0;    ///< in-flight fit's dP coefficient
  double speed_s = 0.0;     ///< its rod-speed coefficient, A / K_q
};

// One cruise window of the TRA's half a at `worn_m3` on its piston seal A: the pool's hover trim
// ramped over 0.5 s into the cruise, 1.5 s of flight, then a 2 s window into the extractor.
Aw1Point tra_window(double worn_m3, double temp_k) {
  HeliParams p;
  p.integrator.max_steps_per_sample = 20000;  // as the life (life.cpp)
  for (auto& s : p.condition.system) s.oil_temp_k = temp_k;
  p.condition.actuator[kHeliTra].piston_a_worn_m3 = worn_m3;
  HeliPlant plant(p, 777);
  const std::vector<PoolSegment> pool = reference_segment_pool();
  const HeliMission mission = segment_transition(pool.front().segment, pool[1].segment, 0.5);
  features::PressureGainExtractorConfig xc;
  xc.pos_channel = H::actuator_channel(kHeliTra, H::kRod);
  xc.spool_channel = H::actuator_channel(kHeliTra, H::kSpoolA);
  xc.dp_channel = H::actuator_channel(kHeliTra, H::kDpA);
  xc.gain.regression = features::GainRegression::kSpoolOnPressureAndSpeed;
  xc.gain.spool_band_m = 1e-3;        // in flight: no window on the spool
  xc.gain.max_rod_speed_m_s = 0.1;    // nor on the rod speed (it is a regressor)
  features::PressureGainExtractor x;
  EXPECT_EQ(x.configure(xc, 1.0 / p.controller.sample_period_s), core::Status::kOk);
  const double dt = p.controller.sample_period_s;
  HeliInputs in;
  in.fuel_temp_k = temp_k;
  Aw1Point out;
  for (long k = 0; k < 3500; ++k) {
    in.command = mission.command(static_cast<double>(k) * dt);
    const HeliSensorFrame sf = plant.step(in);
    if (k < 1500) continue;
    const core::SensorFrame f = to_sensor_frame(sf, stroke_commands(plant.model(), in.command), HeliFrameContext{});
    if (k == 1500) x.begin(f);
    x.add(f);
    out.k_m3_s_pa = plant.truth().actuator[kHeliTra].leak_m3_s_pa[0];
  }
  EXPECT_EQ(x.gain().finish(out.aw1_m_pa, out.speed_s), core::Status::kOk);
  return out;
}

}  // namespace

// Over five worn volumes from new to 2.7 mm^3 (the MRA piston seal's failure volume; on the
// TRA's smaller seal it gives twice the MRA's leak): the feature is linear in the true k (a line
// fit explains >= 95 % of its variance: measured 99.0 %, the rest the windows' ~3 % scatter,
// which alone caps it near 99 % over this range), it rises by >= 40 % (measured 73 %), and its
// slope against k is 1 / K_q at the valve's null. The speed coefficient gives K_q away from
// null (A / b). The valve is critically centred with a 5 um radial clearance: within about that
// of null both metering edges pass flow through the clearance, so its null flow gain lies
// between the outer gain and twice it, and slope x A / b must be in [1, 2] (measured 1.49).
TEST(HeliAw1FeatureTest, TraInFlightGainIsLinearInThePistonSealLeak) {
  const std::array<double, 5> worn{0.0, 1.5e-9, 2.0e-9, 2.4e-9, 2.7e-9};
  std::vector<Aw1Point> pts;
  for (double w : worn) pts.push_back(tra_window(w, 313.15));
  double sk = 0, sa = 0, skk = 0, ska = 0, saa = 0, sb = 0;
  const double n = static_cast<double>(pts.size());
  for (const Aw1Point& q : pts) {
    sk += q.k_m3_s_pa;
    sa += q.aw1_m_pa;
    skk += q.k_m3_s_pa * q.k_m3_s_pa;
    ska += q.k_m3_s_pa * q.aw1_m_pa;
    saa += q.aw1_m_pa * q.aw1_m_pa;
    sb += q.speed_s;
  }
  const double vkk = skk - sk * sk / n, vka = ska - sk * sa / n, vaa = saa - sa * sa / n;
  const double slope = vka / vkk;  // (m/Pa) per (m^3/(s Pa)) = 1 / K_q (s/m^2)
  const double r2 = vka * vka / (vkk * vaa);
  EXPECT_GE(r2, 0.95);
  EXPECT_GT(pts.back().k_m3_s_pa, 50.0 * pts.front().k_m3_s_pa);  // the wear reaches the leak
  EXPECT_GE(pts.back().aw1_m_pa / pts.front().aw1_m_pa, 1.4);
  const double area_m2 = HeliParams{}.tra.area_m2;
  const double gain_ratio = slope * area_m2 / (sb / n);
  EXPECT_GE(gain_ratio, 1.0);
  EXPECT_LE(gain_ratio, 2.0);
}
