// The helicopter's readings as the core's channel frame (plant/heli/heli_frame.hpp,
// core/heli_channels.hpp), and seed 001's F_fo1 computed by the core's extractor on those sensed
// channels against the filter's truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ehsa/core/heli_channels.hpp"
#include "ehsa/features/filter_resistance.hpp"
#include "ehsa/plant/heli/heli_frame.hpp"
#include "ehsa/plant/heli/mission.hpp"

using namespace ehsa::plant;
namespace hc = ehsa::core::heli;

namespace {

TEST(HeliFrame, EveryReadingLandsInItsChannel) {
  HeliParams p;
  HeliPlant plant(p, 7);
  const HeliScenario sc = heli_scenario("forward-flight");
  HeliSensorFrame s;
  HeliInputs in;
  for (int k = 0; k < 50; ++k) {
    in.command = sc.mission.command(k * 1e-3);
    s = plant.step(in);
  }
  const auto cmd = stroke_commands(plant.model(), in.command);
  const ehsa::core::SensorFrame f = to_sensor_frame(s, cmd, HeliFrameContext{12.5, ehsa::core::Phase::kFlight, 3, 0});
  EXPECT_EQ(f.channel_count, hc::kChannelCount);
  EXPECT_EQ(f.time_us, 50000u);
  EXPECT_EQ(f.usage_h, 12.5);
  EXPECT_EQ(f.window_id, 3u);
  EXPECT_EQ(f.valid, hc::kAllChannels);  // in-range readings in forward flight
  for (int k = 0; k < 2; ++k) {
    const HeliSystemReadings& r = s.system[static_cast<std::size_t>(k)];
    EXPECT_EQ(f.value[hc::system_channel(k, hc::kSupply)], r.supply_pa);
    EXPECT_EQ(f.value[hc::system_channel(k, hc::kFilterDp)], r.filter_dp_pa);
    EXPECT_EQ(f.value[hc::system_channel(k, hc::kOrificeDp)], r.orifice_dp_pa);
    EXPECT_EQ(f.value[hc::system_channel(k, hc::kFlow)], r.flow_m3_s);
    EXPECT_EQ(f.value[hc::system_channel(k, hc::kOilTemp)], r.oil_temp_k);
  }
  for (int j = 0; j < 4; ++j) {
    const auto js = static_cast<std::size_t>(j);
    const HeliActuatorReadings& r = s.actuator[js];
    EXPECT_EQ(f.value[hc::actuator_channel(j, hc::kPosCmd)], cmd[js]);
    EXPECT_EQ(f.value[hc::actuator_channel(j, hc::kRod)], r.rod_m);
    EXPECT_EQ(f.value[hc::actuator_channel(j, hc::kSpoolA)], r.spool_m[0]);
    EXPECT_EQ(f.value[hc::actuator_channel(j, hc::kSpoolB)], r.spool_m[1]);
    EXPECT_EQ(f.value[hc::actuator_channel(j, hc::kCurrentA)], r.current_a[0]);
    EXPECT_EQ(f.value[hc::actuator_channel(j, hc::kCurrentB)], r.current_a[1]);
    EXPECT_EQ(f.value[hc::actuator_channel(j, hc::kDpA)], r.chamber_dp_pa[0]);
    EXPECT_EQ(f.value[hc::actuator_channel(j, hc::kDpB)], r.chamber_dp_pa[1]);
    for (int c = 0; c < 4; ++c)
      EXPECT_EQ(f.value[hc::actuator_channel(j, static_cast<hc::ActuatorChannel>(hc::kP1 + c))], r.chamber_pa[static_cast<std::size_t>(c)]);
  }
  // A reading that left its ADC range: its own channel is invalid, its neighbours' not.
  s.actuator[2].rod_valid = false;
  s.system[0].orifice_dp_valid = s.system[0].flow_valid = false;
  const ehsa::core::SensorFrame g = to_sensor_frame(s, cmd, HeliFrameContext{});
  EXPECT_FALSE(g.valid & ehsa::core::channel_bit(hc::actuator_channel(2, hc::kRod)));
  EXPECT_TRUE(g.valid & ehsa::core::channel_bit(hc::actuator_channel(2, hc::kSpoolA)));
  EXPECT_TRUE(g.valid & ehsa::core::channel_bit(hc::actuator_channel(2, hc::kPosCmd)));
  EXPECT_TRUE(g.valid & ehsa::core::channel_bit(hc::actuator_channel(1, hc::kRod)));
  EXPECT_FALSE(g.valid & ehsa::core::channel_bit(hc::system_channel(0, hc::kFlow)));
  EXPECT_FALSE(g.valid & ehsa::core::channel_bit(hc::system_channel(0, hc::kOrificeDp)));
  EXPECT_TRUE(g.valid & ehsa::core::channel_bit(hc::system_channel(0, hc::kFilterDp)));
  EXPECT_TRUE(g.valid & ehsa::core::channel_bit(hc::system_channel(0, hc::kSupply)));
}

struct Fo1Run {
  double feature = 0.0;   ///< the core's F_fo1 on the sensed channels (Pa s/m^3 at 40 C)
  double truth = 0.0;     ///< mean of |dP / Q| nu40/nu(T) of the true HP element, same samples
  double flow_lpm = 0.0;  ///< mean true HP flow
};

// Forward flight at HS01's HP clogging c: the extractor over 8 s of frames, and the same ratio
// on the truth.
Fo1Run fo1_at(double clogging) {
  HeliParams p;
  p.condition.system[0].hp_clogging = clogging;
  HeliPlant plant(p, 11);
  const HeliScenario sc = heli_scenario("forward-flight");
  ehsa::features::FilterResistanceConfig c;
  c.dp_channel = hc::system_channel(0, hc::kFilterDp);
  c.temp_channel = hc::system_channel(0, hc::kOilTemp);
  c.flow_channel = hc::system_channel(0, hc::kFlow);
  c.min_flow_m3_s = 0.0;
  ehsa::features::FilterResistanceExtractor x;
  EXPECT_EQ(x.configure(c, 1000.0), ehsa::core::Status::kOk);
  Fo1Run r;
  double truth_sum = 0.0, q_sum = 0.0;
  int n = 0;
  for (int k = 0; k < 8000; ++k) {
    HeliInputs in;
    in.command = sc.mission.command(k * 1e-3);
    const HeliSensorFrame s = plant.step(in);
    const ehsa::core::SensorFrame f = to_sensor_frame(s, stroke_commands(plant.model(), in.command), HeliFrameContext{});
    if (k == 0) x.begin(f);
    x.add(f);
    if (k >= 3000) {
      const HeliSystemTruth& t = plant.truth().system[0];
      truth_sum += std::fabs(t.hp_dp_pa / t.hp_flow_m3_s) *
                   ehsa::features::viscosity_ratio_to_40c(t.oil_temp_k, c.viscosity);
      q_sum += t.hp_flow_m3_s;
      ++n;
    }
  }
  const auto res = x.finish();
  EXPECT_EQ(res.status, ehsa::core::Status::kOk);
  r.feature = res.value;
  r.truth = truth_sum / n;
  r.flow_lpm = q_sum / n * 6e4;
  return r;
}

TEST(HeliFrame, Fo1OnTheSensedChannelsFollowsTheFiltersTruth) {
  const Fo1Run clean = fo1_at(0.0), clogged = fo1_at(0.5);
  std::printf("clean: F_fo1 %.4g, truth %.4g, Q %.2f l/min; c = 0.5: %.4g, truth %.4g, Q %.2f l/min\n",
              clean.feature, clean.truth, clean.flow_lpm, clogged.feature, clogged.truth, clogged.flow_lpm);
  // 1 %: the sensed path adds the transducers' noise and ADC steps (averaged over 5000
  // samples), the virtual flow sensor's offline map (its density at the tank temperature) and
  // the ratio of 0.5 Hz low-passed signals instead of the mean of instantaneous ratios (measured
  // 0.03 % clean, 0.3 % at c = 0.5). The clogging's effect (x 2.16 here) must come through
  // whole: the ratio of the two within 1 %.
  EXPECT_NEAR(clean.feature / clean.truth, 1.0, 0.01);
  EXPECT_NEAR(clogged.feature / clogged.truth, 1.0, 0.01);
  EXPECT_GT(clogged.feature / clean.feature, 1.5);
  EXPECT_NEAR((clogged.feature / clean.feature) / (clogged.truth / clean.truth), 1.0, 0.01);
}

}  // namespace
