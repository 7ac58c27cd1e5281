#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "engine_fixtures.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/eval/prognostic_metrics.hpp"

using ehsa::core::Phase;
using ehsa::core::SensorFrame;
using ehsa::core::Status;
using ehsa::engine::EngineConfig;
using ehsa::engine::HealthReport;
using ehsa::engine::PhmEngine;
namespace eng = ehsa::engine;
namespace ev = ehsa::eval;

namespace {

// One BIT run of `seconds` at 1 kHz: rod held, spool swept in a triangle through null,
// dP = gain * spool + noise. Frames get consecutive timestamps from *time_us.
void append_bit(std::vector<SensorFrame>& out, std::uint64_t& time_us, std::uint16_t bit_id,
                double usage_h, double gain, double noise_pa, ehsa::core::Rng& rng,
                double seconds = 2.0) {
  const int n = static_cast<int>(seconds * 1000.0);
  for (int i = 0; i < n; ++i) {
    const double phase = static_cast<double>(i) / n;
    const double tri = phase < 0.5 ? 4 * phase - 1 : 3 - 4 * phase;
    SensorFrame f = ehsa::test::ehsa_frame();
    f.time_us = (time_us += 1000);
    f.phase = Phase::kBit;
    f.window_id = bit_id;
    f.usage_h = usage_h;
    f.value[ehsa::core::kChSpool] = 40e-6 * tri;
    f.value[ehsa::core::kChDp] = gain * f.value[ehsa::core::kChSpool] + noise_pa * rng.normal();
    f.value[ehsa::core::kChPos] = 0.01;
    out.push_back(f);
  }
  SensorFrame idle = ehsa::test::ehsa_frame();  // the BIT ends when the phase leaves kBit
  idle.time_us = (time_us += 1000);
  idle.usage_h = usage_h;
  idle.value[ehsa::core::kChPos] = 0.01;
  out.push_back(idle);
}

class PhmEngineTest : public ::testing::Test {
 protected:
  void SetUp() override { engine_ = std::make_unique<PhmEngine>(); }
  std::unique_ptr<PhmEngine> engine_;  // large object: on the heap in tests
  HealthReport report_{};
};

}  // namespace

TEST_F(PhmEngineTest, StepBeforeInitIsRefused) {
  SensorFrame f = ehsa::test::ehsa_frame();
  EXPECT_EQ(engine_->step(f, report_), Status::kNotInitialized);
  EXPECT_EQ(engine_->step_feature(1.0, 1.0, report_), Status::kNotInitialized);
}

TEST_F(PhmEngineTest, InitRejectsParticleCountAboveCapacityAndKeepsPreviousConfig) {
  EngineConfig good = ehsa::test::synthetic_engine_config();
  ASSERT_EQ(engine_->init(good), Status::kOk);
  EngineConfig bad = good;
  bad.chains[0].filter.particle_count = eng::kMaxParticles + 1;
  EXPECT_EQ(engine_->init(bad), Status::kCapacityExceeded);
  EXPECT_EQ(engine_->config().chains[0].filter.particle_count, good.chains[0].filter.particle_count);
  EXPECT_TRUE(engine_->initialized());
}

TEST_F(PhmEngineTest, InitRejectsCutoffAtOrAboveNyquist) {
  EngineConfig c = ehsa::test::synthetic_engine_config();
  c.chains[0].pressure_gain.cutoff_hz = 500.0;  // = fs / 2
  EXPECT_EQ(engine_->init(c), Status::kInvalidArgument);
  c.chains[0].pressure_gain.cutoff_hz = 0.5;
  c.chains[0].pressure_gain.speed_bandwidth_hz = 700.0;
  EXPECT_EQ(engine_->init(c), Status::kInvalidArgument);
  EXPECT_FALSE(engine_->initialized());
}

TEST_F(PhmEngineTest, InitRequiresAFailureThreshold) {
  EngineConfig c = eng::default_engine_config();  // no threshold: it must come from physics
  EXPECT_EQ(engine_->init(c), Status::kInvalidArgument);
  c = ehsa::test::synthetic_engine_config();
  c.chains[0].failure.lower = 2.0e11;  // lower > upper
  EXPECT_EQ(engine_->init(c), Status::kInvalidArgument);
}

TEST_F(PhmEngineTest, InitRejectsAnEmptyBaseline) {
  EngineConfig c = ehsa::test::synthetic_engine_config();
  c.chains[0].detector.baseline_count = 0;
  EXPECT_NE(engine_->init(c), Status::kOk);
  EXPECT_FALSE(engine_->initialized());
}

TEST_F(PhmEngineTest, BitFramesYieldThePressureGainOfTheData) {
  ASSERT_EQ(engine_->init(ehsa::test::synthetic_engine_config()), Status::kOk);
  ehsa::core::Rng rng(11);
  std::vector<SensorFrame> frames;
  std::uint64_t t = 0;
  append_bit(frames, t, 1, 2.0, 1.7e11, 0.0, rng);
  for (const auto& f : frames) ASSERT_EQ(engine_->step(f, report_), Status::kOk);
  ASSERT_EQ(report_.chains[0].feature_count, 1u);
  // dP and spool pass through identical linear filters, so the filtered pair stays exactly
  // proportional: only rounding separates the fit (spool per pressure, the default
  // regression) from the reciprocal of the true gain.
  EXPECT_NEAR(report_.chains[0].feature, 1.0 / 1.7e11, 1e-9 / 1.7e11);
  EXPECT_NEAR(report_.usage_h, 2.0, 0.0);
}

TEST_F(PhmEngineTest, BadFramesAreDroppedFlaggedAndDoNotChangeTheOutcome) {
  const EngineConfig c = ehsa::test::synthetic_engine_config();
  ehsa::core::Rng rng(12);
  std::vector<SensorFrame> clean;
  std::uint64_t t = 0;
  for (std::uint16_t b = 1; b <= 3; ++b) append_bit(clean, t, b, 2.0 * b, 1.9e11, 2e4, rng);

  std::vector<SensorFrame> dirty;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    dirty.push_back(clean[i]);
    if (i % 97 == 5) {  // NaN in a used channel
      SensorFrame bad = clean[i];
      bad.time_us += 1;
      bad.value[ehsa::core::kChDp] = NAN;
      dirty.push_back(bad);
    }
    if (i % 131 == 7) {  // time going backwards
      SensorFrame bad = clean[i];
      bad.time_us -= 500;
      dirty.push_back(bad);
    }
    if (i % 151 == 9) {  // spool channel marked invalid by the source
      SensorFrame bad = clean[i];
      bad.time_us += 2;
      bad.valid &= ~ehsa::core::channel_bit(ehsa::core::kChSpool);
      dirty.push_back(bad);
    }
  }
  PhmEngine& a = *engine_;
  auto b_engine = std::make_unique<PhmEngine>();
  PhmEngine& b = *b_engine;
  ASSERT_EQ(a.init(c), Status::kOk);
  ASSERT_EQ(b.init(c), Status::kOk);
  HealthReport ra, rb;
  for (const auto& f : clean) ASSERT_EQ(a.step(f, ra), Status::kOk);
  std::uint32_t seen_bits = 0, rejected = 0;
  for (const auto& f : dirty) {
    const Status s = b.step(f, rb);
    if (s != Status::kOk) {
      ++rejected;
      seen_bits |= rb.status;
    }
  }
  EXPECT_EQ(rejected, dirty.size() - clean.size());
  EXPECT_EQ(rb.frames_rejected, rejected);
  EXPECT_TRUE(seen_bits & eng::kHealthFrameNonFinite);
  EXPECT_TRUE(seen_bits & eng::kHealthFrameTimeBackwards);
  EXPECT_TRUE(seen_bits & eng::kHealthFrameInvalid);
  ASSERT_EQ(ra.chains[0].feature_count, 3u);
  EXPECT_EQ(rb.chains[0].feature_count, 3u);
  // Bit-identical features: a dropped frame touches nothing.
  EXPECT_TRUE(ehsa::test::bit_equal(ra.chains[0].feature, rb.chains[0].feature));
  EXPECT_TRUE(ehsa::test::bit_equal(ra.chains[0].confidence, rb.chains[0].confidence));
}

TEST_F(PhmEngineTest, FeatureWhoseUsageTimeDoesNotAdvanceIsRefused) {
  ASSERT_EQ(engine_->init(ehsa::test::synthetic_engine_config()), Status::kOk);
  ASSERT_EQ(engine_->step_feature(10.0, 2e11, report_), Status::kOk);
  EXPECT_EQ(engine_->step_feature(10.0, 2e11, report_), Status::kOutOfRange);
  EXPECT_TRUE(report_.status & eng::kHealthFeatureTimeInvalid);
  EXPECT_EQ(engine_->step_feature(12.0, NAN, report_), Status::kNotFinite);
  EXPECT_TRUE(report_.status & eng::kHealthFeatureRejected);
  EXPECT_EQ(report_.chains[0].feature_count, 1u);
}

TEST_F(PhmEngineTest, DetectsTheSyntheticFaultAndItsRulPassesAlphaLambda) {
  ev::SyntheticHistoryConfig hc;
  hc.seed = 3;
  const auto history = ev::make_synthetic_history(hc);
  const double eol_h = ev::synthetic_eol_h(hc);
  ASSERT_EQ(engine_->init(ehsa::test::synthetic_engine_config()), Status::kOk);

  std::vector<ev::RulPrediction> predictions;
  double detection_h = -1.0, detection_truth = -1.0, last_infinite_h = -1.0;
  for (const auto& p : history) {
    const Status s = engine_->step_feature(p.usage_h, p.feature, report_);
    ASSERT_TRUE(s == Status::kOk) << ehsa::core::to_string(s) << " at " << p.usage_h;
    ehsa::test::finish_prediction(*engine_, report_);
    if (report_.chains[0].alarm && detection_h < 0) {
      detection_h = report_.chains[0].alarm_usage_h;
      detection_truth = p.true_indicator;
    }
    if (report_.chains[0].rul_valid && report_.chains[0].rul_reference_usage_h == p.usage_h) {
      // A median beyond the horizon (+inf) is no point estimate; count those instead.
      if (std::isfinite(report_.chains[0].rul_median_h)) {
        predictions.push_back(ev::RulPrediction::point(p.usage_h, report_.chains[0].rul_median_h));
      } else {
        last_infinite_h = p.usage_h;
      }
    }
  }
  ASSERT_GT(detection_h, 0.0) << "never detected";
  // Detection after onset (no false alarm in this run) and well before end of life.
  EXPECT_GT(detection_h, hc.healthy_flights * hc.hours_per_flight);
  EXPECT_LT(detection_truth, 0.25) << "detected only at indicator " << detection_truth;
  ASSERT_GT(predictions.size(), 20u);
  const auto al = ev::alpha_lambda(predictions, eol_h, 0.2, 0.5, 0.5, detection_h);
  ASSERT_TRUE(al.evaluated);
  EXPECT_LT(last_infinite_h, al.t_lambda) << "median still beyond the horizon after t_lambda";
  EXPECT_TRUE(al.passed) << "RUL at t_lambda " << predictions[al.index].rul << " true "
                         << eol_h - predictions[al.index].time;
  // Late in life the median RUL is within 20 % of the truth (convergence).
  const auto& last = predictions.back();
  EXPECT_NEAR(last.rul, eol_h - last.time, 0.2 * (eol_h - last.time) + hc.hours_per_flight * 3);
}

TEST_F(PhmEngineTest, SameSeedGivesBitIdenticalReportsAndADifferentSeedDiffers) {
  ev::SyntheticHistoryConfig hc;
  hc.seed = 4;
  const auto history = ev::make_synthetic_history(hc);
  auto run = [&](std::uint64_t seed) {
    auto e = std::make_unique<PhmEngine>();
    EXPECT_EQ(e->init(ehsa::test::synthetic_engine_config(seed)), Status::kOk);
    std::vector<HealthReport> out;
    HealthReport r;
    for (const auto& p : history) {
      (void)e->step_feature(p.usage_h, p.feature, r);
      ehsa::test::finish_prediction(*e, r);
      out.push_back(r);
    }
    return out;
  };
  const auto a = run(21), b = run(21), c = run(22);
  ASSERT_EQ(a.size(), b.size());
  bool any_rul = false, differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_TRUE(ehsa::test::reports_bit_identical(a[i], b[i])) << "report " << i;
    any_rul = any_rul || a[i].chains[0].rul_valid;
    differs = differs || !ehsa::test::reports_bit_identical(a[i], c[i]);
  }
  EXPECT_TRUE(any_rul) << "the run never reached prognosis: the test would prove nothing";
  EXPECT_TRUE(differs);
}

TEST_F(PhmEngineTest, TemperatureCompensationScalesTheIndicatorByTheViscosityRatio) {
  EngineConfig c = ehsa::test::synthetic_engine_config();
  c.chains[0].temperature_exponent = 0.7;
  c.chains[0].detector.baseline_count = 10;
  c.chains[0].detector.window = 5;
  c.chains[0].detector.threshold_method = ehsa::detect::ThresholdMethod::kNormalFit;
  ASSERT_EQ(engine_->init(c), Status::kOk);
  ehsa::core::Rng rng(5);
  double t = 0.0;
  for (int i = 0; i < 10; ++i)
    ASSERT_EQ(engine_->step_feature(t += 2.0, 2e11 * (1.0 + 0.001 * rng.normal()), report_),
              Status::kOk);
  // A falling feature 10 % below the baseline at 70 C oil: indicator 0.1 * (nu40/nu70)^0.7.
  ASSERT_EQ(engine_->step_feature(t += 2.0, 0.9 * 2e11, report_, 343.15), Status::kOk);
  const double raw = report_.chains[0].indicator / std::pow(ehsa::features::viscosity_ratio_to_40c(343.15), 0.7);
  EXPECT_NEAR(raw, 0.1, 0.003);  // 0.1 up to the baseline mean's own scatter (0.1 % / sqrt(10))
  EXPECT_GT(report_.chains[0].indicator, raw);  // warm oil: nu40/nu70 > 1
  // Without a temperature the indicator is left as it is.
  ASSERT_EQ(engine_->step_feature(t += 2.0, 0.9 * 2e11, report_), Status::kOk);
  EXPECT_NEAR(report_.chains[0].indicator, raw, 1e-12);
  c.chains[0].temperature_exponent = -1.0;
  EXPECT_EQ(engine_->init(c), Status::kInvalidArgument);
}

// The feature's own compensation (feature_temperature_exponent q): a healthy feature that moves
// with the oil as (nu40/nu(T))^q gives the detector a flat baseline, and the indicator of a
// feature at the baseline level is zero at any temperature; without q the same cold-oil feature
// reads as an indicator of (nu40/nu)^q - 1.
TEST_F(PhmEngineTest, FeatureTemperatureCompensationFlattensTheHealthyLevel) {
  EngineConfig c = ehsa::test::synthetic_engine_config();
  c.chains[0].feature_temperature_exponent = 0.15;
  c.chains[0].detector.baseline_count = 10;
  c.chains[0].detector.window = 5;
  c.chains[0].detector.threshold_method = ehsa::detect::ThresholdMethod::kNormalFit;
  auto healthy = [](double temp_k) {
    return 2e11 * std::pow(ehsa::features::viscosity_ratio_to_40c(temp_k), 0.15);
  };
  ASSERT_EQ(engine_->init(c), Status::kOk);
  double t = 0.0;
  const double temps[] = {288.15, 303.15, 323.15, 343.15};
  for (int i = 0; i < 10; ++i)
    ASSERT_EQ(engine_->step_feature(t += 2.0, healthy(temps[i % 4]), report_, temps[i % 4]),
              Status::kOk);
  ASSERT_EQ(engine_->step_feature(t += 2.0, healthy(288.15), report_, 288.15), Status::kOk);
  EXPECT_NEAR(report_.chains[0].indicator, 0.0, 1e-12);  // 15 C: compensated to the baseline
  EXPECT_EQ(report_.chains[0].feature, healthy(288.15));  // the report keeps the raw feature
  EngineConfig off = c;
  off.chains[0].feature_temperature_exponent = 0.0;
  ASSERT_EQ(engine_->init(off), Status::kOk);
  t = 0.0;
  for (int i = 0; i < 10; ++i)
    ASSERT_EQ(engine_->step_feature(t += 2.0, healthy(313.15), report_, 313.15), Status::kOk);
  ASSERT_EQ(engine_->step_feature(t += 2.0, healthy(288.15), report_, 288.15), Status::kOk);
  const double expected = std::pow(ehsa::features::viscosity_ratio_to_40c(288.15), 0.15) - 1.0;
  EXPECT_NEAR(std::fabs(report_.chains[0].indicator), std::fabs(expected), 1e-9);
  EXPECT_GT(std::fabs(expected), 0.05);  // the uncompensated drift is not negligible
  c.chains[0].feature_temperature_exponent = 3.5;
  EXPECT_EQ(engine_->init(c), Status::kInvalidArgument);
}

// Supply compensation (feature_supply_exponent s_f, supply_exponent s_i): a healthy feature that
// goes as (p_s / p_ref)^-s_f gives a flat baseline, and a fault read at another supply pressure
// has its indicator scaled by (p_s / p_ref)^s_i. Without a pressure nothing is applied; bad
// exponents or references are refused.
TEST_F(PhmEngineTest, SupplyCompensationFlattensTheHealthyLevelAndScalesTheIndicator) {
  EngineConfig c = ehsa::test::synthetic_engine_config();
  c.chains[0].feature_supply_exponent = 1.0;
  c.chains[0].supply_exponent = 0.5;
  c.chains[0].detector.baseline_count = 10;
  c.chains[0].detector.window = 5;
  c.chains[0].detector.threshold_method = ehsa::detect::ThresholdMethod::kNormalFit;
  const double p_ref = c.chains[0].supply_reference_pa;
  auto healthy = [&](double p_pa) { return 2e11 * p_ref / p_pa; };
  ASSERT_EQ(engine_->init(c), Status::kOk);
  double t = 0.0;
  const double pressures[] = {19.7e6, 20.7e6, 21.7e6, 20.2e6};
  for (int i = 0; i < 10; ++i)
    ASSERT_EQ(engine_->step_feature(t += 2.0, healthy(pressures[i % 4]), report_, NAN,
                                    pressures[i % 4]),
              Status::kOk);
  ASSERT_EQ(engine_->step_feature(t += 2.0, healthy(19.0e6), report_, NAN, 19.0e6), Status::kOk);
  EXPECT_NEAR(report_.chains[0].indicator, 0.0, 1e-12);  // compensated to the baseline
  EXPECT_EQ(report_.chains[0].feature, healthy(19.0e6));  // the report keeps the raw feature
  // A falling feature 10 % below the healthy level at 22 MPa: indicator 0.1 (22 / 20.7)^0.5.
  ASSERT_EQ(engine_->step_feature(t += 2.0, 0.9 * healthy(22.0e6), report_, NAN, 22.0e6),
            Status::kOk);
  EXPECT_NEAR(report_.chains[0].indicator, 0.1 * std::sqrt(22.0e6 / p_ref), 1e-9);
  // Without a pressure the feature and the indicator are taken as they are.
  ASSERT_EQ(engine_->step_feature(t += 2.0, 0.9 * 2e11, report_), Status::kOk);
  EXPECT_NEAR(report_.chains[0].indicator, 0.1, 1e-9);
  // Off, the same 1 / p_s feature reads as a fault of 1 - 20.7 / 19.0 (falling feature).
  EngineConfig off = c;
  off.chains[0].feature_supply_exponent = 0.0;
  off.chains[0].supply_exponent = 0.0;
  ASSERT_EQ(engine_->init(off), Status::kOk);
  t = 0.0;
  for (int i = 0; i < 10; ++i)
    ASSERT_EQ(engine_->step_feature(t += 2.0, healthy(p_ref), report_, NAN, p_ref), Status::kOk);
  ASSERT_EQ(engine_->step_feature(t += 2.0, healthy(19.0e6), report_, NAN, 19.0e6), Status::kOk);
  EXPECT_NEAR(report_.chains[0].indicator, 1.0 - p_ref / 19.0e6, 1e-9);
  for (double bad : {3.5, -3.5, std::numeric_limits<double>::quiet_NaN()}) {
    EngineConfig b = c;
    b.chains[0].feature_supply_exponent = bad;
    EXPECT_EQ(engine_->init(b), Status::kInvalidArgument) << bad;
    b = c;
    b.chains[0].supply_exponent = bad;
    EXPECT_EQ(engine_->init(b), Status::kInvalidArgument) << bad;
  }
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity()}) {
    EngineConfig b = c;
    b.chains[0].supply_reference_pa = bad;
    EXPECT_EQ(engine_->init(b), Status::kInvalidArgument) << bad;
  }
}

// The prediction grid scaled to the remaining life: after the first prediction (the configured
// step), each one takes the step 3 m / K from the previous median m, clamped to its bounds, and
// a median beyond the horizon doubles the step. Off (factor 0), every prediction keeps the
// configured step. The RUL stays accurate on the finer grid (alpha-lambda as with the fixed one).
TEST_F(PhmEngineTest, AdaptivePredictionGridScalesTheStepToTheLastMedian) {
  ev::SyntheticHistoryConfig hc;
  hc.seed = 3;
  const auto history = ev::make_synthetic_history(hc);
  const double eol_h = ev::synthetic_eol_h(hc);
  for (const double factor : {0.0, 3.0}) {
    EngineConfig c = ehsa::test::synthetic_engine_config();
    eng::ChainConfig& ch = c.chains[0];
    ch.prediction_span_factor = factor;
    ch.prediction_dt_min_h = 0.05 * ch.prediction_dt_h;
    ch.prediction_dt_max_h = 4.0 * ch.prediction_dt_h;
    ASSERT_EQ(engine_->init(c), Status::kOk);
    const double k = static_cast<double>(ch.horizon_steps);
    double expected_dt = ch.prediction_dt_h;
    int predictions = 0, fine = 0;
    std::vector<ev::RulPrediction> points;
    double detection_h = -1.0;
    for (const auto& p : history) {
      ASSERT_EQ(engine_->step_feature(p.usage_h, p.feature, report_), Status::kOk);
      ehsa::test::finish_prediction(*engine_, report_);
      if (report_.chains[0].alarm && detection_h < 0) detection_h = report_.chains[0].alarm_usage_h;
      if (!(report_.chains[0].rul_valid && report_.chains[0].rul_reference_usage_h == p.usage_h))
        continue;
      ++predictions;
      ASSERT_EQ(engine_->predictor().dt(), expected_dt) << "prediction " << predictions;
      const double m = report_.chains[0].rul_median_h;
      if (std::isfinite(m)) points.push_back(ev::RulPrediction::point(p.usage_h, m));
      if (factor > 0.0) {
        double next = std::isfinite(m) ? factor * m / k : 2.0 * expected_dt;
        next = std::min(std::max(next, ch.prediction_dt_min_h), ch.prediction_dt_max_h);
        expected_dt = next;
        fine += next < ch.prediction_dt_h ? 1 : 0;
      }
    }
    ASSERT_GT(predictions, 20) << factor;
    if (factor > 0.0) {
      EXPECT_GT(fine, 5) << "the step never became finer than the fixed one";
    }
    const auto al = ev::alpha_lambda(points, eol_h, 0.2, 0.5, 0.5, detection_h);
    ASSERT_TRUE(al.evaluated) << factor;
    EXPECT_TRUE(al.passed) << "factor " << factor << ": RUL at t_lambda "
                           << points[al.index].rul << " true " << eol_h - points[al.index].time;
  }
  // Refused: a factor under 1.5, bounds that do not bracket the step.
  EngineConfig c = ehsa::test::synthetic_engine_config();
  eng::ChainConfig& ch = c.chains[0];
  ch.prediction_span_factor = 3.0;
  ch.prediction_dt_min_h = 0.5 * ch.prediction_dt_h;
  ch.prediction_dt_max_h = 2.0 * ch.prediction_dt_h;
  ASSERT_EQ(engine_->init(c), Status::kOk);
  EngineConfig b = c;
  b.chains[0].prediction_span_factor = 1.0;
  EXPECT_EQ(engine_->init(b), Status::kInvalidArgument);
  b = c;
  b.chains[0].prediction_dt_min_h = 2.0 * ch.prediction_dt_h;
  EXPECT_EQ(engine_->init(b), Status::kInvalidArgument);
  b = c;
  b.chains[0].prediction_dt_max_h = 0.5 * ch.prediction_dt_h;
  EXPECT_EQ(engine_->init(b), Status::kInvalidArgument);
  b = c;
  b.chains[0].prediction_dt_min_h = 0.0;
  EXPECT_EQ(engine_->init(b), Status::kInvalidArgument);
}

// The supply channel must be an auxiliary channel of the checks, and not the temperature's.
TEST_F(PhmEngineTest, SupplyChannelMustBeAScreenedAuxiliaryChannel) {
  EngineConfig c = ehsa::test::synthetic_engine_config();
  c.supply_channel = ehsa::core::kChSupply;
  EXPECT_EQ(engine_->init(c), Status::kInvalidArgument);  // not in the checks
  c.supply_channel = ehsa::core::kChDp;
  EXPECT_EQ(engine_->init(c), Status::kInvalidArgument);  // a required channel
  c.supply_channel = c.temperature_channel;
  EXPECT_EQ(engine_->init(c), Status::kInvalidArgument);  // the temperature's
  c.supply_channel = ehsa::core::kChSupply;
  ASSERT_LT(c.checks.channel_count, ehsa::engine::kMaxScreenedChannels);
  c.checks.channels[c.checks.channel_count++] = ehsa::engine::ScreenedChannel{
      ehsa::core::kChSupply, ehsa::engine::ChannelRole::kAuxiliary, ehsa::engine::kEhsaSupplyLimits};
  EXPECT_EQ(engine_->init(c), Status::kOk);
}
