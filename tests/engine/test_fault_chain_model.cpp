// FaultChain with a filter model of its own: a physical damage state c in [0, 1) and its rate,
// seen through a non-linear measurement h(c) = c / (1 - c) (the shape of a filter's pressure
// rise as its open area closes, seed 001 sec. 5.3). The model enters through a
// ChainModelTraits specialisation; neither the particle filter nor the chain is touched
// (issue 9: "a physical-state model with a non-linear measurement can be added").
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

#include "ehsa/core/rng.hpp"
#include "ehsa/engine/fault_chain_impl.hpp"
#include "ehsa/prognosis/ziggurat.hpp"

namespace {

using ehsa::core::Status;
namespace eng = ehsa::engine;

struct RatioModelConfig {
  double c0_mean = 0.0, c0_sd = 0.0;  // damage at detection (1)
  double r0_mean = 0.0, r0_sd = 0.0;  // its rate (1/h)
  double r_noise_sd_per_sqrt_h = 0.0;
  double measurement_sd = 0.0;        // of h(c) (1)
};

class RatioModel {
 public:
  using State = std::array<double, 2>;
  static constexpr std::size_t kStateDim = 2;
  static constexpr double kCMax = 0.999;

  static double h(double c) noexcept { return c / (1.0 - c); }
  static double h_inverse(double y) noexcept { return y / (1.0 + y); }

  Status configure(const RatioModelConfig& c) noexcept {
    if (!(c.measurement_sd > 0.0) || !(c.c0_sd >= 0.0) || !(c.r0_sd >= 0.0) ||
        !(c.r_noise_sd_per_sqrt_h >= 0.0))
      return Status::kInvalidArgument;
    c_ = c;
    configured_ = true;
    return Status::kOk;
  }
  bool configured() const noexcept { return configured_; }
  State sample_initial(ehsa::core::Rng& rng) const noexcept {
    return State{clamp(rng.normal(c_.c0_mean, c_.c0_sd)), rng.normal(c_.r0_mean, c_.r0_sd)};
  }
  State transition(const State& s, double dt, ehsa::core::Rng& rng) const noexcept {
    const double r = s[1] + scale_ * c_.r_noise_sd_per_sqrt_h * std::sqrt(dt) *
                                ehsa::prognosis::ziggurat_normal(rng);
    return State{clamp(s[0] + s[1] * dt), r};
  }
  double predicted_measurement(const State& s) const noexcept { return h(s[0]); }
  double log_likelihood(const State& s, double y) const noexcept {
    const double e = (y - h(s[0])) / c_.measurement_sd;
    return -0.5 * e * e;
  }
  double measurement_variance(double) const noexcept {
    return c_.measurement_sd * c_.measurement_sd;
  }
  double indicator(const State& s) const noexcept { return h(s[0]); }  // the hazard's space
  Status set_noise_scale(double v) noexcept {
    if (!(v > 0.0)) return Status::kInvalidArgument;
    scale_ = v;
    return Status::kOk;
  }
  double noise_scale() const noexcept { return scale_; }

 private:
  static double clamp(double c) noexcept { return c < 0.0 ? 0.0 : (c > kCMax ? kCMax : c); }
  RatioModelConfig c_{};
  double scale_ = 1.0;
  bool configured_ = false;
};

}  // namespace

namespace ehsa::engine {
template <>
struct ChainModelTraits<RatioModel> {
  static constexpr std::size_t kIndicator = 0;  // the damage c
  static constexpr std::size_t kGrowth = 1;     // its rate
  static bool accepts(prognosis::GrowthForm) noexcept { return true; }
  static RatioModelConfig model_config(const ChainConfig& c, double x0,
                                       double measurement_sd) noexcept {
    RatioModelConfig m;
    m.c0_mean = RatioModel::h_inverse(x0 > 0.0 ? x0 : 0.0);
    m.c0_sd = measurement_sd;
    m.r0_mean = c.growth_rate_prior_mean;
    m.r0_sd = c.growth_rate_prior_sd;
    m.r_noise_sd_per_sqrt_h = c.growth_noise_sd_per_sqrt_h;
    m.measurement_sd = measurement_sd;
    return m;
  }
};
template class FaultChain<RatioModel>;
}  // namespace ehsa::engine

TEST(FaultChainModelTest, APhysicalStateModelDetectsTracksAndPredictsThroughTheSameChain) {
  // Truth: c grows linearly from 0 at t_on at 0.002 / h; the feature (rising) is
  // healthy * (1 + h(c)) with 1 % noise; failure at h(c) = 1 (c = 0.5), at t_on + 250 h.
  constexpr double kHealthy = 10.0, kRate = 0.002, kOn = 200.0, kDt = 2.0;
  const double eol = kOn + RatioModel::h_inverse(1.0) / kRate;
  eng::ChainConfig cfg;
  cfg.detector.direction = ehsa::detect::Direction::kRising;
  cfg.detector.baseline_count = 50;
  cfg.failure.units = eng::ThresholdUnits::kFeature;
  cfg.failure.mean = cfg.failure.lower = cfg.failure.upper = 2.0 * kHealthy;  // h(c) = 1
  cfg.growth_rate_prior_mean = 0.0;
  cfg.growth_rate_prior_sd = 0.005;
  cfg.growth_noise_sd_per_sqrt_h = 1e-4;
  cfg.filter.particle_count = 1000;
  cfg.filter.seed = 3;
  cfg.prediction_dt_h = 2.0;
  cfg.horizon_steps = 400;
  auto chain = std::make_unique<eng::FaultChain<RatioModel>>();
  auto predictor = std::make_unique<eng::FaultChain<RatioModel>::Predictor>();
  ASSERT_EQ(chain->configure(cfg), Status::kOk);
  ehsa::core::Rng noise(9);
  eng::ChainReport r;
  double alarm_h = 0.0, last_error = 1e9;
  int predictions = 0;
  for (double t = kDt; t < eol - 20.0; t += kDt) {
    const double c = t > kOn ? kRate * (t - kOn) : 0.0;
    const double feature = kHealthy * (1.0 + RatioModel::h(c)) * (1.0 + 0.01 * noise.normal());
    r.feature_new = false;
    ASSERT_EQ(chain->on_feature(t, feature, std::nan(""), std::nan(""), 0, r), Status::kOk) << t;
    if (r.alarm && alarm_h == 0.0) alarm_h = r.alarm_usage_h;
    if (chain->prediction_wanted()) {
      ASSERT_EQ(chain->start_prediction(*predictor), Status::kOk);
      const Status s = predictor->continue_prediction(1u << 30);
      chain->complete_prediction(*predictor, s, r);
      ++predictions;
      ASSERT_TRUE(r.rul_valid);
      last_error = std::fabs(r.rul_median_h - (eol - t)) / (eol - t);
      // The filter's damage estimate follows the truth (its own state, not the indicator).
      if (t > kOn + 60.0) {
        EXPECT_NEAR(r.fault_mean, c, 0.05) << t;
      }
    }
  }
  EXPECT_GT(alarm_h, kOn);
  EXPECT_LT(alarm_h, kOn + 60.0);
  EXPECT_GT(predictions, 50);
  EXPECT_LT(last_error, 0.25);  // late in life the median RUL is within 25 % of the truth
  EXPECT_GT(r.growth_rate_mean, 0.5 * kRate);
  EXPECT_LT(r.growth_rate_mean, 2.0 * kRate);
}
