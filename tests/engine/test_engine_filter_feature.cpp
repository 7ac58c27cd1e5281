// The engine with a filter-clogging chain (features::FeatureKind::kFilterResistance, seed 001's
// F_fo1): flight windows of synthetic frames whose filter resistance rises after the baseline,
// through the screen, the segmenter, the extractor and the detector. The feature of each window
// is the resistance the frames carry, the chain alarms once it rises, and init() refuses the
// chain when one of its channels is not screened. The clogging engine (PhmClogEngine, seed 001's
// filter prognosis on the clogging ratio) on the same kind of frames alarms, tracks c and
// predicts the RUL to c = 0.9.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "ehsa/prognosis/clog_growth_model.hpp"
#include "engine_fixtures.hpp"

namespace {

namespace eng = ehsa::engine;
namespace core = ehsa::core;
using core::Status;

constexpr std::uint8_t kFilterDp = ehsa::test::kFilterDpChannel;
constexpr std::uint8_t kTankTemp = ehsa::test::kTankTempChannel;
constexpr std::uint8_t kFlow = ehsa::test::kFilterFlowChannel;
constexpr int kWindowFrames = 5000;  // 5 s at 1 kHz
constexpr double kR0 = ehsa::test::kCleanFilterResistance;

double resistance_at(int flight) { return flight <= 40 ? kR0 : kR0 * (1.0 + 0.01 * (flight - 40)); }

// Failure at twice the clean resistance (ehsa::test::filter_engine_config()).
eng::EngineConfig filter_engine() { return ehsa::test::filter_engine_config(); }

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


// One window of frames at usage_h with filter resistance res and flow q (m^3/s), ended.
template <class Engine>
void fly_window(Engine& e, std::uint16_t id, double usage_h, double res, double q, int frames,
                std::uint64_t& t_us, eng::HealthReport& r) {
  for (int i = 0; i < frames; ++i)
    ASSERT_EQ(e.step(ehsa::test::filter_frame(t_us += 1000, usage_h, id, res, q), r), Status::kOk);
  ASSERT_EQ(e.end_window(r), Status::kOk);
}

// A filter clogging linearly in usage, c = (t - t_b) / 600 h after a clean baseline that
// completes at t_b = 1.5 h (30 windows within the first flights, as HELICOPTER.md sec. 4.3
// wants), its resistance R0 (1 + h(c)), h(c) = 0.96 c / (1 - c) (n = 1, kappa 0.96), with a 2 %
// window-to-window scatter; one window per 3 h flight. End of life at c = 0.9 (t_b + 540 h):
// the failure threshold in feature units is R0 (1 + 0.96 * 0.9 / 0.1).
struct ClogRun {
  double alarm_h = -1.0;
  double max_rel_rul_error = 0.0;  // |median RUL - truth| / truth, c 0.5 .. 0.8 (RUL >= 60 h)
  double mean_rel_rul_error = 0.0;
  double max_c_error = 0.0;        // |E[c] - c| from c = 0.3 on
  double max_h_error = 0.0;        // |fault_mean - h(c)| / (0.02 (1 + h)) from c = 0.3 on
  int rul_checks = 0;
};
ClogRun run_clog_engine(std::uint64_t noise_seed, std::uint64_t filter_seed, double kappa = 0.96) {
  constexpr double kBaselineEnd = 1.5, kLife = 600.0, kFlight = 3.0;
  ClogRun out;
  eng::EngineConfig cfg = filter_engine();
  eng::ChainConfig& c = cfg.chains[0];
  c.growth_form = ehsa::prognosis::GrowthForm::kClogging;
  c.clog_kappa = kappa;  // the data's is 0.96
  c.failure.mean = c.failure.lower = c.failure.upper = kR0 * (1.0 + 0.96 * 0.9 / 0.1);
  c.measurement_sd_relative = 0.02;  // 2 % of the feature: sd(y) = 0.02 (1 + y)
  c.filter.seed = filter_seed;
  c.filter.particle_count = 500;
  c.prediction_dt_h = 2.0;
  c.horizon_steps = 400;
  auto e = std::make_unique<eng::PhmClogEngine>();
  EXPECT_EQ(e->init(cfg), Status::kOk);
  core::Rng rng(noise_seed, 1);
  std::uint64_t t_us = 0;
  eng::HealthReport r{};
  const double eol = kBaselineEnd + 0.9 * kLife;
  std::uint16_t id = 0;
  for (double t = 0.05; t < eol - 10.0; t += (t < kBaselineEnd ? 0.05 : kFlight)) {
    const double clog = t > kBaselineEnd ? (t - kBaselineEnd) / kLife : 0.0;
    const double h = ehsa::prognosis::clog_indicator(clog, 0.96, 1.0);
    const double q = (25.0 + 5.0 * rng.uniform()) / 6.0e4;
    fly_window(*e, ++id, t, kR0 * (1.0 + h) * (1.0 + 0.02 * rng.normal()), q, 2000, t_us, r);
    ehsa::test::finish_prediction(*e, r);
    const eng::ChainReport& cr = r.chains[0];
    if (out.alarm_h < 0.0 && cr.alarm) out.alarm_h = cr.alarm_usage_h;
    if (!cr.prognosis_active || clog < 0.3) continue;
    const double c_hat = e->filter().mean(ehsa::prognosis::ClogGrowthModel::kC);
    out.max_c_error = std::fmax(out.max_c_error, std::fabs(c_hat - clog));
    out.max_h_error = std::fmax(out.max_h_error, std::fabs(cr.fault_mean - h) / (0.02 * (1.0 + h)));
    if (clog >= 0.5 && cr.rul_valid && cr.rul_reference_usage_h == t && eol - t >= 60.0) {
      const double truth = eol - t;
      out.max_rel_rul_error =
          std::fmax(out.max_rel_rul_error, std::fabs(cr.rul_median_h - truth) / truth);
      out.mean_rel_rul_error += std::fabs(cr.rul_median_h - truth) / truth;
      ++out.rul_checks;
    }
  }
  if (out.rul_checks > 0) out.mean_rel_rul_error /= out.rul_checks;
  return out;
}

// Tolerances, from 30 noise and filter seeds of this history (not kept as a test; the chain's
// default clog_* noises and priors): the alarm 10-47 h after the baseline (c 0.02-0.08, the
// detector's 1-1.5 scatter widths, HELICOPTER.md sec. 4.3), so before c = 0.1 here; c within
// 0.025 from c = 0.3 (worst 0.016); the reported fault (the posterior mean of h(c), indicator
// units) within 3 measurement sd of h(c) (worst 1.8); every median RUL from c = 0.5 to 0.8
// (RUL 240 .. 60 h, 2 h prediction steps) within 20 % of the truth (worst 15.6 %) and their mean
// error below 8 % (worst 5 %). Wider than the prognosis test's 10 %: the engine's rate
// random walk (2e-5 / sqrt(h), for real filters' varying debris ingress) forgets faster.
TEST(EngineFilterFeature, ClogEngineAlarmsTracksTheCloggingAndPredictsItsRul) {
  const ClogRun a = run_clog_engine(3, 103);
  EXPECT_GT(a.alarm_h, 1.5);   // not on the clean baseline
  EXPECT_LT(a.alarm_h, 61.5);  // before c = 0.1
  EXPECT_LT(a.max_c_error, 0.025);
  EXPECT_LT(a.max_h_error, 3.0);
  EXPECT_EQ(a.rul_checks, 61);
  EXPECT_LT(a.max_rel_rul_error, 0.20);
  EXPECT_LT(a.mean_rel_rul_error, 0.08);
  std::printf("clog engine: alarm at %.1f h, max |c error| %.4f, RUL error max %.1f %% mean %.1f %%\n",
              a.alarm_h, a.max_c_error, 100.0 * a.max_rel_rul_error, 100.0 * a.mean_rel_rul_error);
  // A chain whose kappa is wrong (0.6 against the data's 0.96) fails these checks.
  const ClogRun w = run_clog_engine(3, 103, 0.6);
  EXPECT_GT(w.max_c_error, 0.025);
  EXPECT_GT(w.max_rel_rul_error, 0.20);
  std::printf("clog engine, kappa 0.6: max |c error| %.4f, RUL error max %.1f %% mean %.1f %%\n",
              w.max_c_error, 100.0 * w.max_rel_rul_error, 100.0 * w.mean_rel_rul_error);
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
