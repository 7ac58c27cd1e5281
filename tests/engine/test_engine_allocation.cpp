// Zero heap allocation after init: >= 10^4 engine steps including BIT feature extraction, the
// input checks (range, jump, stuck-at, gap, a tainted run), particle-filter updates and
// complete RUL predictions, then BIT runs through step() after detection (their features
// update the filter, the prediction slices advance inside step()), and the same through the C
// API; under the global allocation counter (operator new/delete and the malloc family, also
// under ASan: tests/support/alloc_counter.hpp) and Eigen's run-time malloc guard. Every test
// first proves the counter counts in this build.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "alloc_counter.hpp"
#include "ehsa/engine/ehsa_engine.h"
#include "ehsa/prognosis/clog_growth_model.hpp"
#include "engine_fixtures.hpp"

using ehsa::core::SensorFrame;
using ehsa::core::Status;
namespace eng = ehsa::engine;

namespace {

// One BIT run of 2000 frames (spool sine, dP = gain x_s + noise: feature gain with
// kPressureOnSpool, 1/gain with the default kSpoolOnPressure), then `idle` idle frames; each
// frame goes to step(frame). Allocation-free itself (frames on the stack).
template <class Step>
void bit_run(std::uint16_t id, double usage_h, double gain, int idle, std::uint64_t& t,
             ehsa::core::Rng& rng, Step&& step) {
  for (int i = 0; i < 2000 + idle; ++i) {
    SensorFrame f = ehsa::test::ehsa_frame();
    f.time_us = (t += 1000);
    f.usage_h = usage_h;
    if (i < 2000) {
      f.phase = ehsa::core::Phase::kBit;
      f.window_id = id;
      f.value[ehsa::core::kChSpool] = 40e-6 * std::sin(0.003 * i);
      f.value[ehsa::core::kChDp] = gain * f.value[ehsa::core::kChSpool] + 1e4 * rng.normal();
    } else {
      f.value[ehsa::core::kChDp] = 1e4 * rng.normal();
    }
    step(f);
  }
}

}  // namespace

TEST(AllocCounterTest, CountsMallocCallocReallocNewAndTheirFrees) {
  // If this fails, the counter cannot see allocations in this build (e.g. a sanitizer runtime
  // without allocator hooks) and every zero-allocation assertion here would be meaningless.
  ASSERT_TRUE(ehsa::test::alloc_counter_self_test());
}

TEST(PhmEngineAllocationTest, StepsUpdatesAndPredictionsAllocateNothing) {
  ehsa::eval::SyntheticHistoryConfig hc;
  hc.seed = 5;
  const auto history = ehsa::eval::make_synthetic_history(hc);
  // Frames for BIT runs, prepared before the counter is armed.
  std::vector<SensorFrame> frames;
  ehsa::core::Rng rng(6);
  std::uint64_t t = 0;
  for (std::uint16_t b = 1; b <= 6; ++b) {
    for (int i = 0; i < 2000; ++i) {
      SensorFrame f = ehsa::test::ehsa_frame();
      f.time_us = (t += 1000);
      f.phase = ehsa::core::Phase::kBit;
      f.window_id = b;
      f.usage_h = b;
      f.value[ehsa::core::kChSpool] = 40e-6 * std::sin(0.003 * i);
      f.value[ehsa::core::kChDp] = 2e11 * f.value[ehsa::core::kChSpool] + 1e4 * rng.normal();
      frames.push_back(f);
    }
  }
  // A 7th run through every input check: out-of-range, spike, stuck dP, NaN, a time gap
  // (tainted, no feature), then a clean 8th run.
  for (std::uint16_t b = 7; b <= 8; ++b) {
    for (int i = 0; i < 2000; ++i) {
      SensorFrame f = ehsa::test::ehsa_frame();
      f.time_us = (t += (b == 7 && i == 1500) ? 30000 : 1000);
      f.phase = ehsa::core::Phase::kBit;
      f.window_id = b;
      f.usage_h = b;
      f.value[ehsa::core::kChSpool] = 40e-6 * std::sin(0.003 * i);
      f.value[ehsa::core::kChDp] = 2e11 * f.value[ehsa::core::kChSpool] + 1e4 * rng.normal();
      if (b == 7 && i == 100) f.value[ehsa::core::kChDp] = 1e9;                          // out of range
      if (b == 7 && i == 200) f.value[ehsa::core::kChSpool] += 3e-4;                      // spike
      if (b == 7 && i > 300 && i < 400) f.value[ehsa::core::kChDp] = frames.back().value[ehsa::core::kChDp];  // stuck
      if (b == 7 && i == 500) f.value[ehsa::core::kChPos] = std::numeric_limits<double>::quiet_NaN();
      frames.push_back(f);
    }
  }
  auto engine = std::make_unique<eng::PhmEngine>();
  // The BIT frames below give dP = 2e11 x_s; fitted as dP on x_s their feature is 2e11, the
  // synthetic history's healthy level, so both kinds of feature form one consistent history.
  auto config = ehsa::test::synthetic_engine_config();
  config.chains[0].pressure_gain.gain.regression = ehsa::features::GainRegression::kPressureOnSpool;
  ASSERT_EQ(engine->init(config), Status::kOk);
  eng::HealthReport r;

  std::size_t steps = 0, pf_updates = 0, predictions = 0;
  ASSERT_TRUE(ehsa::test::alloc_counter_self_test());
  ehsa::test::AllocScope scope;
  Eigen::internal::set_is_malloc_allowed(false);
  for (const auto& f : frames) {
    (void)engine->step(f, r);
    ++steps;
  }
  for (const auto& p : history) {
    (void)engine->step_feature(p.usage_h + 10.0, p.feature, r);
    ++steps;
    while (r.status & eng::kHealthPredictionPending) {
      (void)engine->continue_prediction(r);
      ++steps;
    }
    if (r.chains[0].prognosis_active) ++pf_updates;
    if (r.chains[0].rul_valid) ++predictions;
    if (pf_updates >= 40) break;  // the rest of the life comes as BIT frames below
  }
  // After detection, through frames: BIT runs whose features (slightly below the last one, the
  // fault growing) update the filter inside step(), and the prediction they restart advances
  // by the budget in the following step() calls (idle frames and the next run's).
  const bool active_before_frames = r.chains[0].prognosis_active;
  const std::uint64_t updates_before_frames = engine->filter().update_count();
  const double last_feature = r.chains[0].feature;
  const double last_usage = r.usage_h;
  std::size_t frame_slices = 0, frame_predictions = 0;
  bool pending = false;
  for (std::uint16_t b = 1; b <= 4; ++b) {
    bit_run(static_cast<std::uint16_t>(100 + b), last_usage + 2.0 * b,
            last_feature * (1.0 - 0.003 * b), 300, t, rng, [&](const SensorFrame& f) {
              (void)engine->step(f, r);
              ++steps;
              const bool now_pending = (r.status & eng::kHealthPredictionPending) != 0;
              if (now_pending) ++frame_slices;
              if (pending && !now_pending && r.chains[0].rul_valid) ++frame_predictions;
              pending = now_pending;
            });
  }
  Eigen::internal::set_is_malloc_allowed(true);
  const auto stats = scope.stop();
  EXPECT_EQ(stats.allocations, 0u) << stats.bytes << " bytes";
  EXPECT_EQ(stats.frees, 0u);
  // The frame path really ran the filter and the predictions.
  EXPECT_TRUE(active_before_frames);
  EXPECT_EQ(engine->filter().update_count(), updates_before_frames + 4);
  EXPECT_GE(frame_slices, 4u);
  EXPECT_EQ(frame_predictions, 4u);
  EXPECT_GE(steps, 10000u);
  EXPECT_GE(engine->filter().update_count(), 20u);  // the PF really ran
  EXPECT_GE(predictions, 20u);
  // The input checks really ran (and their tainted run really yielded nothing).
  EXPECT_GE(r.rejected_range, 1u);
  EXPECT_GE(r.rejected_jump, 1u);
  EXPECT_GE(r.rejected_stuck, 1u);
  EXPECT_GE(r.rejected_non_finite, 1u);
  EXPECT_EQ(r.bits_tainted, 1u);
  (void)pf_updates;
}

// The engine on the shape-estimating model (PhmShapeEngine): a synthetic life to detection
// and through prognosis, every prediction run to completion, allocates nothing; a second
// engine fed the same features reports bit-identical RULs and filter states.
TEST(PhmEngineAllocationTest, ShapeModelEngineAllocatesNothingAndRerunsBitIdentically) {
  ehsa::eval::SyntheticHistoryConfig hc;
  hc.seed = 5;
  const auto history = ehsa::eval::make_synthetic_history(hc);
  auto config = ehsa::test::synthetic_engine_config();
  config.chains[0].growth_form = ehsa::prognosis::GrowthForm::kShape;
  auto run = [&](std::vector<eng::ChainReport>& out, ehsa::test::AllocStats* stats) {
    auto engine = std::make_unique<eng::PhmShapeEngine>();
    ASSERT_EQ(engine->init(config), Status::kOk);
    eng::HealthReport r;
    out.clear();
    out.reserve(history.size());
    ehsa::test::AllocScope scope;
    Eigen::internal::set_is_malloc_allowed(false);
    for (const auto& p : history) {
      (void)engine->step_feature(p.usage_h, p.feature, r);
      while (r.status & eng::kHealthPredictionPending) (void)engine->continue_prediction(r);
      out.push_back(r.chains[0]);
    }
    Eigen::internal::set_is_malloc_allowed(true);
    const auto st = scope.stop();
    if (stats != nullptr) *stats = st;
  };
  ASSERT_TRUE(ehsa::test::alloc_counter_self_test());
  std::vector<eng::ChainReport> a, b;
  ehsa::test::AllocStats stats;
  run(a, &stats);
  EXPECT_EQ(stats.allocations, 0u) << stats.bytes << " bytes";
  EXPECT_EQ(stats.frees, 0u);
  run(b, nullptr);
  ASSERT_EQ(a.size(), b.size());
  int predictions = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::memcmp(&a[i].rul_median_h, &b[i].rul_median_h, sizeof(double)), 0) << i;
    EXPECT_EQ(std::memcmp(&a[i].fault_mean, &b[i].fault_mean, sizeof(double)), 0) << i;
    EXPECT_EQ(std::memcmp(&a[i].growth_rate_mean, &b[i].growth_rate_mean, sizeof(double)), 0) << i;
    predictions += a[i].rul_valid && std::isfinite(a[i].rul_median_h) ? 1 : 0;
  }
  EXPECT_GE(predictions, 20) << "the shape engine never predicted";
  // A growth form the model does not implement is refused by either engine.
  auto shape = std::make_unique<eng::PhmShapeEngine>();
  auto growth = std::make_unique<eng::PhmEngine>();
  auto exponential = config;
  exponential.chains[0].growth_form = ehsa::prognosis::GrowthForm::kExponential;
  EXPECT_EQ(shape->init(exponential), Status::kInvalidArgument);
  EXPECT_EQ(growth->init(config), Status::kInvalidArgument);
}

// The engine on the clogging model (PhmClogEngine): a filter life as flight windows of frames
// through step() (filter resistance R0 (1 + h(c)), c = (t - 1.5 h) / 600 h after a clean
// baseline, 2 % scatter), to detection and through prognosis with every prediction run to
// completion, allocates nothing; a second engine fed the same frames reports bit-identical
// results; the other engines refuse growth_form kClogging and this one every other form.
TEST(PhmEngineAllocationTest, ClogModelEngineStepsAFilterLifeAllocatingNothing) {
  auto config = ehsa::test::filter_engine_config();
  eng::ChainConfig& c = config.chains[0];
  c.growth_form = ehsa::prognosis::GrowthForm::kClogging;
  const double r0 = ehsa::test::kCleanFilterResistance;
  c.failure.mean = c.failure.lower = c.failure.upper = r0 * (1.0 + 0.96 * 0.9 / 0.1);
  c.measurement_sd_relative = 0.02;
  struct Totals {
    std::size_t frames = 0, updates = 0, predictions = 0;
    bool alarm = false;
  };
  auto run = [&](std::vector<eng::ChainReport>& out, Totals& n, ehsa::test::AllocStats* stats) {
    auto engine = std::make_unique<eng::PhmClogEngine>();
    ASSERT_EQ(engine->init(config), Status::kOk);
    eng::HealthReport r;
    out.clear();
    out.reserve(400);
    ehsa::core::Rng rng(4, 1);
    std::uint64_t t_us = 0;
    std::uint16_t id = 0;
    ehsa::test::AllocScope scope;
    Eigen::internal::set_is_malloc_allowed(false);
    for (double t = 0.05; t < 530.0; t += (t < 1.5 ? 0.05 : 3.0)) {
      const double clog = t > 1.5 ? (t - 1.5) / 600.0 : 0.0;
      const double res =
          r0 * (1.0 + ehsa::prognosis::clog_indicator(clog, 0.96, 1.0)) * (1.0 + 0.02 * rng.normal());
      const double q = (25.0 + 5.0 * rng.uniform()) / 6.0e4;
      ++id;
      for (int i = 0; i < 2000; ++i) {
        (void)engine->step(ehsa::test::filter_frame(t_us += 1000, t, id, res, q), r);
        ++n.frames;
      }
      (void)engine->end_window(r);
      while (r.status & eng::kHealthPredictionPending) (void)engine->continue_prediction(r);
      if (r.chains[0].rul_valid && std::isfinite(r.chains[0].rul_median_h)) ++n.predictions;
      n.alarm = n.alarm || r.chains[0].alarm;
      out.push_back(r.chains[0]);
    }
    n.updates = engine->filter().update_count();
    Eigen::internal::set_is_malloc_allowed(true);
    const auto st = scope.stop();
    if (stats != nullptr) *stats = st;
  };
  ASSERT_TRUE(ehsa::test::alloc_counter_self_test());
  std::vector<eng::ChainReport> a, b;
  Totals na, nb;
  ehsa::test::AllocStats stats;
  run(a, na, &stats);
  EXPECT_EQ(stats.allocations, 0u) << stats.bytes << " bytes";
  EXPECT_EQ(stats.frees, 0u);
  EXPECT_GE(na.frames, 300000u);
  EXPECT_TRUE(na.alarm);
  EXPECT_GE(na.updates, 150u);  // the filter ran from detection (c < 0.1) to the end
  EXPECT_GE(na.predictions, 150u);
  run(b, nb, nullptr);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_TRUE(ehsa::test::chain_results_bit_identical(a[i], b[i])) << "window " << i;
  // The fault the chain reports is h(c) (indicator units, like the threshold: 8.64 at EoL),
  // not c: late in life it is far above 1.
  EXPECT_GT(a.back().fault_mean, 5.0);
  // kClogging runs only on this engine; this engine runs only kClogging.
  auto clog = std::make_unique<eng::PhmClogEngine>();
  auto growth = std::make_unique<eng::PhmEngine>();
  auto shape = std::make_unique<eng::PhmShapeEngine>();
  EXPECT_EQ(growth->init(config), Status::kInvalidArgument);
  EXPECT_EQ(shape->init(config), Status::kInvalidArgument);
  auto other = config;
  for (const auto f : {ehsa::prognosis::GrowthForm::kExponential, ehsa::prognosis::GrowthForm::kLinear,
                       ehsa::prognosis::GrowthForm::kPowerLaw, ehsa::prognosis::GrowthForm::kShape}) {
    other.chains[0].growth_form = f;
    EXPECT_EQ(clog->init(other), Status::kInvalidArgument);
  }
  // The clog_* fields are validated at init() (through the model).
  auto bad = [&](auto change) {
    auto b2 = config;
    change(b2.chains[0]);
    return clog->init(b2);
  };
  EXPECT_EQ(bad([](eng::ChainConfig& k) { k.clog_kappa = 0.0; }), Status::kInvalidArgument);
  EXPECT_EQ(bad([](eng::ChainConfig& k) { k.clog_kappa = std::nan(""); }), Status::kNotFinite);
  EXPECT_EQ(bad([](eng::ChainConfig& k) { k.clog_exponent = 4.5; }), Status::kInvalidArgument);
  EXPECT_EQ(bad([](eng::ChainConfig& k) { k.clog_max = 1.0; }), Status::kInvalidArgument);
  EXPECT_EQ(bad([](eng::ChainConfig& k) { k.clog_rate_prior_sd_per_h = -1.0; }),
            Status::kInvalidArgument);
  EXPECT_EQ(bad([](eng::ChainConfig& k) { k.clog_rate_prior_mean_per_h = std::numeric_limits<double>::infinity(); }),
            Status::kNotFinite);
  EXPECT_EQ(bad([](eng::ChainConfig& k) { k.clog_noise_sd_per_sqrt_h = -1.0; }),
            Status::kInvalidArgument);
  EXPECT_EQ(bad([](eng::ChainConfig& k) { k.clog_rate_noise_sd_per_sqrt_h = -1.0; }),
            Status::kInvalidArgument);
  EXPECT_EQ(bad([](eng::ChainConfig&) {}), Status::kOk);
}

// The C API's step path (ehsa_engine_step, ehsa_engine_step_feature,
// ehsa_engine_continue_prediction) with the engine in caller storage: a feature history to
// detection and prognosis, then BIT runs as frames with the filter and the predictions active.
TEST(PhmEngineAllocationTest, CApiStepPathAllocatesNothing) {
  alignas(64) static unsigned char storage[1 << 21];
  ASSERT_LE(ehsa_engine_storage_size(), sizeof storage);
  ASSERT_LE(ehsa_engine_storage_align(), 64u);
  ehsa_engine_config cfg;
  ASSERT_EQ(ehsa_engine_default_config(&cfg), EHSA_OK);
  // The default feature (spool per pressure, m/Pa) rises with the fault: the synthetic history
  // of K_p is fed as 1/K_p, failure at 1/(0.5 K_p healthy).
  cfg.chains[0].direction = EHSA_DIRECTION_RISING;
  cfg.chains[0].failure_in_feature_units = 1;
  cfg.chains[0].failure_mean = cfg.chains[0].failure_lower = cfg.chains[0].failure_upper = 1.0 / 1.0e11;
  cfg.chains[0].failure_sd = 0.0;
  cfg.chains[0].growth_rate_prior_sd = 0.02;
  cfg.chains[0].indicator_noise_sd_per_sqrt_h = 5e-4;
  cfg.chains[0].growth_noise_sd_per_sqrt_h = 1e-4;
  cfg.chains[0].particle_count = 500;
  cfg.chains[0].horizon_steps = 400;
  cfg.chains[0].prediction_dt_h = 5.0;
  cfg.prediction_budget = 20000;
  ehsa_engine* engine = nullptr;
  ASSERT_EQ(ehsa_engine_create(storage, sizeof storage, &cfg, &engine), EHSA_OK);
  ehsa::eval::SyntheticHistoryConfig hc;
  hc.seed = 5;
  const auto history = ehsa::eval::make_synthetic_history(hc);
  ehsa::core::Rng rng(8);
  ehsa_health_report r;
  std::memset(&r, 0, sizeof r);
  std::size_t pf_features = 0, frame_slices = 0, frame_predictions = 0;
  int bad_status = 0;
  bool pending = false;
  std::uint64_t t = 0;
  double last_usage = 0.0, last_gain = 0.0;

  ASSERT_TRUE(ehsa::test::alloc_counter_self_test());
  ehsa::test::AllocScope scope;
  Eigen::internal::set_is_malloc_allowed(false);
  for (const auto& p : history) {
    if (ehsa_engine_step_feature(engine, 0, p.usage_h, 1.0 / p.feature, &r) != EHSA_OK) ++bad_status;
    while (r.status & EHSA_HEALTH_PREDICTION_PENDING)
      if (ehsa_engine_continue_prediction(engine, &r) != EHSA_OK) ++bad_status;
    last_usage = p.usage_h;
    last_gain = p.feature;
    if (r.chains[0].prognosis_active && ++pf_features >= 40) break;
  }
  const int active_before_frames = r.chains[0].prognosis_active;
  for (std::uint16_t b = 1; b <= 3; ++b) {
    bit_run(b, last_usage + 2.0 * b, last_gain * (1.0 - 0.003 * b), 300, t, rng,
            [&](const SensorFrame& f) {
              ehsa_sensor_frame c;
              std::memset(&c, 0, sizeof c);
              c.time_us = f.time_us;
              c.usage_h = f.usage_h;
              c.channel_count = f.channel_count;
              c.valid = f.valid;
              for (std::size_t i = 0; i < f.channel_count; ++i) c.value[i] = f.value[i];
              c.phase = static_cast<std::uint8_t>(f.phase);
              c.window_id = f.window_id;
              (void)ehsa_engine_step(engine, &c, &r);
              const bool now_pending = (r.status & EHSA_HEALTH_PREDICTION_PENDING) != 0;
              if (now_pending) ++frame_slices;
              if (pending && !now_pending && r.chains[0].rul_valid) ++frame_predictions;
              pending = now_pending;
            });
  }
  Eigen::internal::set_is_malloc_allowed(true);
  const auto stats = scope.stop();
  ehsa_engine_destroy(engine);
  EXPECT_EQ(stats.allocations, 0u) << stats.bytes << " bytes";
  EXPECT_EQ(stats.frees, 0u);
  EXPECT_EQ(bad_status, 0);
  EXPECT_TRUE(active_before_frames);
  EXPECT_EQ(r.chains[0].alarm, 1);
  EXPECT_GE(frame_slices, 3u);
  EXPECT_EQ(frame_predictions, 3u);  // each BIT run's feature updated the filter and predicted
  // The last feature is the third run's, from the frames: 1/K_p of that run.
  EXPECT_NEAR(r.chains[0].feature * last_gain * (1.0 - 0.009), 1.0, 0.02);
}
