// The engine with a filter-clogging chain (features::FeatureKind::kFilterResistance, seed 001's
// F_fo1): flight windows of synthetic frames whose filter resistance rises after the baseline,
// through the screen, the segmenter, the extractor and the detector. The feature of each window
// is the resistance the frames carry, the chain alarms once it rises, and init() refuses the
// chain when one of its channels is not screened.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "engine_fixtures.hpp"

namespace {

namespace eng = ehsa::engine;
namespace core = ehsa::core;
using core::Status;

constexpr std::uint8_t kFilterDp = 20, kTankTemp = 21, kFlow = 22;
constexpr int kWindowFrames = 5000;  // 5 s at 1 kHz
constexpr double kR0 = 1.2e9;        // clean filter at 40 C (Pa s/m^3)

double resistance_at(int flight) { return flight <= 40 ? kR0 : kR0 * (1.0 + 0.01 * (flight - 40)); }

eng::EngineConfig filter_engine() {
  eng::EngineConfig e = eng::default_engine_config();
  const double inf = std::numeric_limits<double>::infinity();
  // The helicopter's channels only (the EHSA's would be flagged stuck at their constant
  // defaults); no engine-level temperature channel: the feature refers itself to 40 C.
  e.checks.channel_count = 0;
  e.temperature_channel = eng::kNoChannel;
  for (std::uint8_t ch : {kFilterDp, kTankTemp, kFlow}) {
    eng::ScreenedChannel& s = e.checks.channels[e.checks.channel_count++];
    s.channel = ch;
    s.role = eng::ChannelRole::kRequired;
    s.limits = eng::ChannelLimits{ch == kTankTemp ? 200.0 : -1e7, ch == kTankTemp ? 450.0 : 1e7, inf, 0.0, 0};
  }
  eng::ChainConfig& c = e.chains[0];
  c.window_phase = core::Phase::kFlight;
  c.feature_kind = ehsa::features::FeatureKind::kFilterResistance;
  c.filter_resistance.dp_channel = kFilterDp;
  c.filter_resistance.temp_channel = kTankTemp;
  c.filter_resistance.flow_channel = kFlow;
  c.filter_resistance.settle_s = 1.0;
  c.detector.direction = ehsa::detect::Direction::kRising;
  c.detector.baseline_count = 30;
  c.detector.window = 5;
  c.failure.units = eng::ThresholdUnits::kFeature;
  c.failure.mean = c.failure.lower = c.failure.upper = 2.0 * kR0;
  c.prediction_dt_h = 5.0;
  c.horizon_steps = 200;
  e.prediction_budget = 20000;
  return e;
}

TEST(EngineFilterFeature, EachFlightWindowGivesItsResistanceAndTheChainAlarmsWhenItRises) {
  auto e = std::make_unique<eng::PhmEngine>();
  ASSERT_EQ(e->init(filter_engine()), Status::kOk);
  core::Rng rng(3, 1);
  std::uint64_t t_us = 0;
  eng::HealthReport r{};
  int first_alarm = -1;
  for (int k = 1; k <= 80; ++k) {
    const double q = (25.0 + 5.0 * rng.uniform()) / 6.0e4;  // 25-30 l/min this flight
    const double res = resistance_at(k) * (1.0 + 0.002 * rng.normal());
    for (int i = 0; i < kWindowFrames; ++i) {
      core::SensorFrame f = ehsa::test::ehsa_frame();
      f.channel_count = kFlow + 1;
      f.valid |= core::channel_bit(kFilterDp) | core::channel_bit(kTankTemp) | core::channel_bit(kFlow);
      f.time_us = (t_us += 1000);
      f.usage_h = 1.5 * k;
      f.phase = core::Phase::kFlight;
      f.window_id = static_cast<std::uint16_t>(k);
      f.value[kFlow] = q;
      f.value[kFilterDp] = res * q;
      f.value[kTankTemp] = 313.15;
      ASSERT_EQ(e->step(f, r), Status::kOk);
    }
    ASSERT_EQ(e->end_window(r), Status::kOk);
    ASSERT_TRUE(r.chains[0].feature_new) << "flight " << k;
    // A constant ratio through the 0.5 Hz low-passes, both started at the window's first
    // sample: exact to rounding.
    EXPECT_NEAR(r.chains[0].feature / res, 1.0, 1e-12) << "flight " << k;
    ehsa::test::finish_prediction(*e, r);
    if (first_alarm < 0 && r.chains[0].alarm) first_alarm = k;
  }
  // No alarm on the 40 clean flights; an alarm within 15 flights of the onset (by then the
  // resistance is up 15 %, 75 times the flight-to-flight scatter).
  EXPECT_GT(first_alarm, 40);
  EXPECT_LE(first_alarm, 55);
}

TEST(EngineFilterFeature, InitRefusesAChainWhoseFlowChannelIsNotScreened) {
  auto e = std::make_unique<eng::PhmEngine>();
  eng::EngineConfig c = filter_engine();
  c.chains[0].filter_resistance.flow_channel = 30;  // not in the screen's list
  EXPECT_EQ(e->init(c), Status::kInvalidArgument);
  c = filter_engine();
  c.chains[0].filter_resistance.flow_source = ehsa::features::FlowSource::kRodSpeeds;
  c.chains[0].filter_resistance.rod_count = 1;
  c.chains[0].filter_resistance.rod_channel[0] = core::kChPos;  // not screened here
  c.chains[0].filter_resistance.rod_area_m2[0] = 20e-4;
  EXPECT_EQ(e->init(c), Status::kInvalidArgument);
  eng::ScreenedChannel& rod = c.checks.channels[c.checks.channel_count++];
  rod.channel = core::kChPos;
  rod.role = eng::ChannelRole::kRequired;
  rod.limits = eng::ChannelLimits{-0.1, 0.1, std::numeric_limits<double>::infinity(), 0.0, 0};
  EXPECT_EQ(e->init(c), Status::kOk);
}

}  // namespace
