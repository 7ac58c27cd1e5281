// The engine's input checks on healthy plant data (issue 5: "the defaults must not alter
// healthy-data results"): BIT frames of the reference EHSA plant (ehsa::sim::run_bit, fed
// to the engine the way the campaign feeds it, close_bit between runs) over several seeds, oil
// temperatures 15-70 C, a healthy and a failed leak and a +/-5 % supply must never trip a
// range, jump, stuck-at, usage or oil-temperature check, nor taint a run; every BIT gives a
// feature. Besides "never trips", the margins: the largest sample-to-sample change stays below
// half of each jump allowance and the longest run of identical values below a fifth of the
// stuck-at limit, so noise a little larger than the model's cannot trip them either.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

#include "engine_fixtures.hpp"
#include "ehsa/campaign/engine_setup.hpp"
#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/plant/ehsa/ehsa_plant.hpp"
#include "ehsa/plant/ehsa/params.hpp"
#include "ehsa/sim/bit.hpp"
#include "ehsa/sim/bit_config.hpp"
#include "ehsa/sim/engine_config.hpp"

namespace eng = ehsa::engine;
using ehsa::core::SensorFrame;

namespace {

constexpr std::uint32_t kInputBits =
    eng::kHealthFrameNonFinite | eng::kHealthFrameInvalid | eng::kHealthFrameOutOfRange |
    eng::kHealthFrameJump | eng::kHealthFrameStuck | eng::kHealthFrameUsageInvalid |
    eng::kHealthFrameReanchored | eng::kHealthOilTempRejected | eng::kHealthBitTainted |
    eng::kHealthFrameTimeGap;

// Largest change between consecutive samples and longest run of bit-identical ones.
struct ChannelStats {
  double max_delta = 0.0;
  std::uint32_t max_repeats = 0;
  std::uint32_t repeats = 0;
  double last = 0.0;
  bool have = false;
  void add(double x) {
    if (have) {
      max_delta = std::max(max_delta, std::fabs(x - last));
      repeats = std::memcmp(&x, &last, sizeof x) == 0 ? repeats + 1 : 0;
      max_repeats = std::max(max_repeats, repeats);
    }
    last = x;
    have = true;
  }
};

double allowance_1ms(const eng::ChannelLimits& l) { return l.max_step + l.max_rate_per_s * 1e-3; }

}  // namespace

TEST(PhmEnginePlantBitTest, HealthyPlantBitsTripNoInputCheckAtAnyOilTemperature) {
  const ehsa::plant::EhsaParams base;
  const ehsa::sim::BitConfig bit = ehsa::sim::load_builtin_bit_config();
  eng::EngineConfig config =
      ehsa::sim::bit_engine_config(ehsa::sim::load_builtin_engine_settings().front, bit);
  eng::ChainConfig& leak = config.chains[0];
  leak.failure.units = eng::ThresholdUnits::kIndicator;
  leak.failure.mean = leak.failure.lower = leak.failure.upper = 0.5;
  leak.temperature_exponent = 0.5;  // the oil temperature path in use too
  const eng::FrameChecks& k = config.checks;
  ChannelStats pos, spool, dp, temp;
  int runs = 0;
  for (double k1 : {4e-15, 3e-13}) {  // healthy and failed (PHYSICS.md)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      for (double celsius : {15.0, 30.0, 45.0, 60.0, 70.0}) {
        ehsa::plant::EhsaParams params = base;
        params.leakage.k1_m3_s_pa = k1;
        ehsa::plant::EhsaPlant plant(params, seed);
        auto engine = std::make_unique<eng::PhmEngine>();
        ASSERT_EQ(engine->init(config), ehsa::core::Status::kOk);
        ehsa::sim::Environment env;
        env.oil_temp_k = 273.15 + celsius;
        env.supply_pa = 20.7e6 * (seed % 2 ? 1.05 : 0.95);
        eng::HealthReport r;
        std::uint32_t seen = 0;
        for (std::uint16_t b = 1; b <= 2; ++b) {
          ChannelStats run_pos, run_spool, run_dp, run_temp;  // per run: runs restart the checks
          (void)ehsa::sim::run_bit(
              plant, env, bit, b, 1.0 * b,
              [&](const SensorFrame& f, const ehsa::plant::PlantTruth&) {
                (void)engine->step(f, r);
                seen |= r.status;
                run_pos.add(f.value[ehsa::core::kChPos]);
                run_spool.add(f.value[ehsa::core::kChSpool]);
                run_dp.add(f.value[ehsa::core::kChDp]);
                run_temp.add(f.value[ehsa::core::kChOilTemp]);
              });
          ehsa::campaign::close_bit(*engine, r);
          seen |= r.status;
          EXPECT_TRUE(r.chains[0].feature_new) << "no feature: seed " << seed << ", " << celsius << " C";
          pos.max_delta = std::max(pos.max_delta, run_pos.max_delta);
          spool.max_delta = std::max(spool.max_delta, run_spool.max_delta);
          dp.max_delta = std::max(dp.max_delta, run_dp.max_delta);
          temp.max_delta = std::max(temp.max_delta, run_temp.max_delta);
          spool.max_repeats = std::max(spool.max_repeats, run_spool.max_repeats);
          dp.max_repeats = std::max(dp.max_repeats, run_dp.max_repeats);
          ++runs;
        }
        EXPECT_EQ(seen & kInputBits, 0u) << "seed " << seed << ", " << celsius << " C, k1 " << k1;
        EXPECT_EQ(r.chains[0].feature_count, 2u);
        EXPECT_EQ(r.bits_tainted, 0u);
        // The only frames dropped: the second run's first frame, which carries the time stamp
        // close_bit() gave its idle frame (the plant's clock continues from the last BIT frame).
        EXPECT_EQ(r.frames_rejected, r.rejected_time);
        EXPECT_LE(r.frames_rejected, 1u);
      }
    }
  }
  EXPECT_EQ(runs, 2 * 3 * 5 * 2);
  EXPECT_LT(pos.max_delta, 0.5 * allowance_1ms(ehsa::test::limits(k, ehsa::core::kChPos)));
  EXPECT_LT(spool.max_delta, 0.5 * allowance_1ms(ehsa::test::limits(k, ehsa::core::kChSpool)));
  EXPECT_LT(dp.max_delta, 0.5 * allowance_1ms(ehsa::test::limits(k, ehsa::core::kChDp)));
  EXPECT_LT(temp.max_delta, 0.5 * allowance_1ms(ehsa::test::limits(k, ehsa::core::kChOilTemp)));
  EXPECT_LT(spool.max_repeats, ehsa::test::limits(k, ehsa::core::kChSpool).stuck_frames / 5);
  EXPECT_LT(dp.max_repeats, ehsa::test::limits(k, ehsa::core::kChDp).stuck_frames / 5);
  std::printf("healthy plant BITs (%d runs): max step pos %.3g m, spool %.3g m, dP %.3g Pa, "
              "oil %.3g K; longest identical run spool %u, dP %u\n",
              runs, pos.max_delta, spool.max_delta, dp.max_delta, temp.max_delta,
              spool.max_repeats, dp.max_repeats);
}
