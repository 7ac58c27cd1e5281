// The leakage BIT stimulus on the reference plant (ehsa/sim/bit.hpp) with the built-in
// config/bit.yaml: the holds reach their pressure levels on the stop, the cold lockout skips the
// run, a bad configuration names its field, the BIT runs on the ground whatever the
// environment says; and the one Environment -> PlantInputs conversion copies every field.
#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/sim/bit.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "ehsa/plant/ehsa/params.hpp"
#include "ehsa/sim/bit_config.hpp"
#include "ehsa/sim/plant_inputs.hpp"

namespace ehsa::sim {
namespace {

TEST(PlantInputsTest, CopiesEveryEnvironmentFieldAndNoCommand) {
  Environment env;
  env.oil_temp_k = 250.5;
  env.supply_pa = 18.25e6;
  env.return_pa = 0.75e6;
  env.airspeed_m_s = 123.0;
  env.altitude_m = 4567.0;
  env.on_ground = false;
  const plant::PlantInputs in = plant_inputs(env);
  EXPECT_EQ(in.oil_temp_k, 250.5);
  EXPECT_EQ(in.supply_pa, 18.25e6);
  EXPECT_EQ(in.return_pa, 0.75e6);
  EXPECT_EQ(in.airspeed_m_s, 123.0);
  EXPECT_EQ(in.altitude_m, 4567.0);
  EXPECT_FALSE(in.on_ground);
  const plant::PlantInputs none;
  EXPECT_EQ(in.pos_cmd_m, none.pos_cmd_m);
  EXPECT_EQ(in.ext_force_n, none.ext_force_n);
  EXPECT_EQ(in.open_loop, none.open_loop);
  EXPECT_EQ(in.current_cmd_a, none.current_cmd_a);
}

TEST(LeakageBitStimulusTest, HoldsReachTheirPressureLevelsOnTheStop) {
  const BitConfig bit = load_builtin_bit_config();
  plant::EhsaPlant plant(plant::EhsaParams{}, 5);
  long frames = 0;
  const BitResult r = run_bit(plant, Environment{}, bit, 7, 12.5,
                              [&](const core::SensorFrame& f, const plant::PlantTruth&) {
                                EXPECT_EQ(f.phase, core::Phase::kBit);
                                EXPECT_EQ(f.window_id, 7);
                                EXPECT_EQ(f.usage_h, 12.5);
                                ++frames;
                              });
  ASSERT_TRUE(r.ran);
  EXPECT_EQ(frames, r.samples);
  EXPECT_EQ(static_cast<double>(frames) * plant.sample_period_s(), bit_duration_s(bit));
  ASSERT_EQ(r.holds.size(), bit.dp_levels_pa.size());
  for (std::size_t i = 0; i < r.holds.size(); ++i) {
    const BitHold& h = r.holds[i];
    EXPECT_EQ(h.target_dp_pa, bit.dp_levels_pa[i]);
    // The PI loop settles within 0.4 s; over the settled 40 % the mean is within 2 % of the
    // target (dP sensor noise averages out; the residual is the loop's slow tail).
    EXPECT_NEAR(h.dp_pa, h.target_dp_pa, 0.02 * h.target_dp_pa);
    // On the stop: the rod is past the hold command, at +25 mm (the stop, with its compliance).
    EXPECT_NEAR(h.pos_m, 0.025, 2e-4);
  }
}

TEST(LeakageBitStimulusTest, ColdLockoutSkipsTheRun) {
  const BitConfig bit = load_builtin_bit_config();
  plant::EhsaPlant plant(plant::EhsaParams{}, 3);
  Environment env;
  env.oil_temp_k = bit.min_oil_temp_k - 0.5;
  int frames = 0;
  const BitResult r =
      run_bit(plant, env, bit, 1, 1.0, [&](const auto&, const auto&) { ++frames; });
  EXPECT_FALSE(r.ran);
  EXPECT_NE(r.skipped.find("cold lockout"), std::string::npos) << r.skipped;
  EXPECT_EQ(frames, 0);
  env.oil_temp_k = bit.min_oil_temp_k;  // the limit itself is warm enough
  EXPECT_TRUE(run_bit(plant, env, bit, 1, 1.0, {}).ran);
}

TEST(LeakageBitStimulusTest, RunsOnTheGroundWhateverTheEnvironmentSays) {
  const BitConfig bit = load_builtin_bit_config();
  const auto dp_of = [&](const Environment& env) {
    plant::EhsaPlant plant(plant::EhsaParams{}, 9);
    std::vector<double> dp;
    const FrameCallback keep = [&](const core::SensorFrame& f, const plant::PlantTruth&) {
      dp.push_back(f.value[ehsa::core::kChDp]);
    };
    (void)run_bit(plant, env, bit, 1, 1.0, keep);
    return dp;
  };
  Environment airborne;
  airborne.on_ground = false;
  airborne.airspeed_m_s = 150.0;
  airborne.altitude_m = 3000.0;
  // Bit for bit the frames of a BIT on the ground: no aerodynamic load, no gusts.
  EXPECT_EQ(dp_of(airborne), dp_of(Environment{}));
}

TEST(LeakageBitStimulusTest, BadConfigurationNamesTheField) {
  plant::EhsaPlant plant(plant::EhsaParams{}, 5);
  BitConfig bit = load_builtin_bit_config();
  bit.level_s = -1.0;
  try {
    (void)run_bit(plant, Environment{}, bit, 1, 1.0, {});
    FAIL() << "accepted a negative level time";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("level_s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ehsa::sim
