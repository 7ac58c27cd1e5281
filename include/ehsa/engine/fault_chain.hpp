#pragma once
// FaultChain: everything the engine does for one monitored fault once its window gave a
// feature value (ARCHITECTURE.md, data flow 2-3):
//   feature -> detector (raw feature) -> indicator mapping -> temperature compensation
//   -> (after detection) particle filter -> request for a RUL prediction
// and, when the engine's shared Predictor has run the request, the RUL summary.
//
// Fault indicator. The filter and the hazard zone work on a dimensionless indicator that is 0
// at the healthy baseline and grows with the fault:
//   rising feature:  indicator = feature / baseline_mean - 1
//   falling feature: indicator = 1 - feature / baseline_mean
// The failure threshold is configured in feature units (the only prior knowledge, seed 000
// sec. 1) and mapped to the indicator when the baseline completes.
//
// The filter model is a template parameter: ChainModelTraits<Model> says how the chain's
// configuration and the baseline build the model's prior and which state components are the
// indicator and its growth parameter. GrowthModel (prognosis/growth_model.hpp) is the default;
// ShapeGrowthModel and the physical-state ClogGrowthModel (seed 001's clogging ratio, a
// non-linear measurement) are the others. Optional members of a traits class: kIndicatorIsState
// (default true: the indicator is state[kIndicator]; false: Model::indicator(state), whose
// posterior the chain reports) and a model_config taking the usage since the baseline
// completed as a fourth argument (h; 0 when unknown).
//
// No heap, no exceptions, no clock; configure() validates everything and may refuse.
#include <cmath>
#include <cstdint>
#include <limits>

#include "ehsa/core/status.hpp"
#include "ehsa/detect/detector.hpp"
#include "ehsa/engine/capacity.hpp"
#include "ehsa/engine/health_report.hpp"
#include "ehsa/engine/sensor_check.hpp"
#include "ehsa/features/extractor.hpp"
#include "ehsa/features/filter_resistance.hpp"
#include "ehsa/features/viscosity.hpp"
#include "ehsa/features/window_extractors.hpp"
#include "ehsa/prognosis/clog_growth_model.hpp"
#include "ehsa/prognosis/growth_model.hpp"
#include "ehsa/prognosis/particle_filter.hpp"
#include "ehsa/prognosis/predictor.hpp"
#include "ehsa/prognosis/shape_growth_model.hpp"

namespace ehsa::engine {

enum class ThresholdUnits : std::uint8_t {
  kFeature = 0,    ///< in feature units (mapped from the physical failure definition)
  kIndicator = 1,  ///< directly in indicator units (relative change from the baseline)
};

// Failure threshold: a truncated normal on [lower, upper], or uniform when sd == 0
// (lower == upper: a crisp threshold). There is no default: the threshold is the one piece of
// prior knowledge the filter has (seed 000 sec. 1), and it must come from the physical failure
// definition, so an unset threshold (lower == upper == 0) fails init().
struct FailureThreshold {
  ThresholdUnits units = ThresholdUnits::kFeature;
  double mean = 0.0;
  double sd = 0.0;
  double lower = 0.0;
  double upper = 0.0;
};

enum class MeasurementNoise : std::uint8_t {
  kFromBaseline = 0,  ///< sd of the indicator over the healthy baseline (data-driven)
  kFixed = 1,         ///< ChainConfig::measurement_sd (indicator units)
};

// One fault chain: its window, its feature extractor and its detection and prognosis.
struct ChainConfig {
  // Window and feature.
  core::Phase window_phase = core::Phase::kBit;  ///< the windows this chain's feature comes from
  features::FeatureKind feature_kind = features::FeatureKind::kPressureGain;
  features::PressureGainExtractorConfig pressure_gain{};  ///< for kPressureGain
  features::ChannelMeanConfig channel_mean{};             ///< for kChannelMean
  features::FilterResistanceConfig filter_resistance{};   ///< for kFilterResistance
  // dP transducer zero check (sensor_check.hpp; kPressureGain windows only). Off by default.
  SensorCheckConfig sensor_check{};

  // Temperature compensation of the fault indicator (prognosis): indicator * (nu40/nu(T))^p,
  // T the mean temperature of the window (or the one given to step_feature()). The leak term
  // of the BIT feature is read through the valve's near-null flow gain, which is
  // viscosity-dependent there; p is identified on the model (campaign's threshold sweep).
  // 0 = off. The detector sees the raw feature (its healthy level barely depends on T).
  double temperature_exponent = 0.0;  ///< p (>= 0, <= 3)
  // Temperature compensation of the feature itself, before the detector and the indicator:
  // feature / (nu40/nu(T))^q. The healthy level of the BIT feature is the valve's own null
  // flow-pressure coefficient over its flow gain, which moves with viscosity (about q = 0.15
  // with the geometric null region); q is identified on the healthy points of the same sweep
  // as p. 0 = off (the detector then sees the raw feature).
  double feature_temperature_exponent = 0.0;  ///< q (>= 0, <= 3)
  features::VogelFit viscosity{};     ///< oil viscosity law for nu(T)
  // Supply-pressure compensation, the same two stages (p_s the window's mean supply pressure,
  // EngineConfig::supply_channel, or the one given to feed_feature()):
  //   feature * (p_s / supply_reference_pa)^s_f, then indicator * (p_s / supply_reference_pa)^s_i.
  // The BIT feature is spool opening per load pressure: near null the valve's pressure
  // sensitivity is proportional to the supply pressure (Merritt, critical-centre and underlapped
  // spools: K_p0 = 2 p_s / U for an underlap U), so the healthy feature goes as 1 / p_s and
  // s_f = 1 flattens it; s_i covers the leak term's own dependence. Both are identified with
  // the temperature exponents (campaign's threshold sweep). 0 = off.
  double feature_supply_exponent = 0.0;  ///< s_f (>= -3, <= 3)
  double supply_exponent = 0.0;          ///< s_i (>= -3, <= 3)
  double supply_reference_pa = 20.7e6;   ///< p_ref (> 0): the reference system's supply (Pa)

  // Detection.
  detect::DetectorConfig detector{};  ///< direction: kRising for the default feature (spool
                                      ///< per pressure, m/Pa); kFalling for K_p (Pa/m)

  // Prognosis.
  FailureThreshold failure{};         ///< feature units; required (lower > 0)
  prognosis::GrowthForm growth_form = prognosis::GrowthForm::kExponential;
  double growth_rate_prior_mean = 0.0;   ///< a0 (1/h for exponential), broad prior
  double growth_rate_prior_sd = 0.02;    ///< (1/h)
  double indicator_noise_sd_per_sqrt_h = 0.0;  ///< process noise on the indicator
  double growth_noise_sd_per_sqrt_h = 1e-3;    ///< random walk of a (1/h per sqrt(h))
  MeasurementNoise measurement_noise = MeasurementNoise::kFromBaseline;
  double measurement_sd = 0.0;        ///< used with kFixed (indicator units, > 0)
  double measurement_sd_relative = 0.0;  ///< noise growth with the fault: sd = r0 + this |x|
  // The shape-estimating model (growth_form kShape, ShapeGrowthModel; an engine on that model):
  // priors of the shape b = d ln r / d ln x and of the rate r relative to the indicator at
  // detection, and the random walks of b and ln r. x's own noise is
  // indicator_noise_sd_per_sqrt_h, the floor of its growth law the measurement noise.
  double shape_prior_mean = 0.7;               ///< b0 (-)
  double shape_prior_sd = 0.5;                 ///< (-)
  double shape_min = -1.0;                     ///< b's range (-)
  double shape_max = 1.3;
  double shape_noise_sd_per_sqrt_h = 0.002;    ///< random walk of b (1/sqrt(h))
  double shape_rate_prior_rel_per_h = 0.01;    ///< prior median of r / x at detection (1/h)
  double shape_rate_prior_log_sd = 1.5;        ///< prior sd of ln r (-)
  double shape_log_rate_noise_sd_per_sqrt_h = 0.001;  ///< random walk of ln r (1/sqrt(h))
  // The clogging model (growth_form kClogging, ClogGrowthModel; PhmClogEngine): the state is a
  // filter's clogging ratio c and its rate a = dc/dt, the indicator h(c) = kappa c / (1 - c)^n
  // (HELICOPTER.md sec. 3.3: F_fo1 / F_0 - 1 of a clean-filter baseline F_0, at the reference
  // 30 l/min and 40 C; a rising feature). The prior at detection: c0 = h^-1(indicator), its sd
  // the measurement noise through dh/dc; a0 = c0 / (usage since the baseline completed) when
  // clog_rate_prior_from_usage and both are positive (the baseline saw a clean filter, c = 0,
  // HELICOPTER.md sec. 4.3), with sd max(clog_rate_prior_sd_per_h, a0); otherwise
  // clog_rate_prior_mean_per_h +/- clog_rate_prior_sd_per_h. Defaults for a filter life of
  // 300-600 FH (c 0 -> 0.9: a = 1.5e-3 .. 3e-3 per hour). Validated only on a clogging chain.
  double clog_kappa = 0.96;    ///< kappa (-), > 0: 0.96 for n = 1 at 30 l/min, 40 C
  double clog_exponent = 1.0;  ///< n (-), [0, 4]: 0 a fixed-area cake, 1 the reference
  double clog_max = 0.999;     ///< c's upper clamp (-), (-0.2, 1): keeps h finite (h(0.999) = 959)
  bool clog_rate_prior_from_usage = true;     ///< a0 from c0 and the usage since the baseline
  double clog_rate_prior_mean_per_h = 2e-3;   ///< a0 otherwise (1/h): 0.9 over 450 FH
  double clog_rate_prior_sd_per_h = 2e-3;     ///< (1/h): covers 0 .. 6e-3 (lives down to 150 FH)
  // Random walk of a: 2e-5 / sqrt(h) lets the rate drift 10 % of 2e-3 per 100 h (the debris
  // ingress changes with the missions); c's own noise 5e-4 / sqrt(h), 1.6e-3 per 10 h.
  double clog_rate_noise_sd_per_sqrt_h = 2e-5;  ///< (1/h per sqrt(h)), >= 0
  double clog_noise_sd_per_sqrt_h = 5e-4;       ///< process noise on c (1/sqrt(h)), >= 0
  prognosis::FilterConfig filter{1000, prognosis::ResamplingScheme::kSystematic,
                                 prognosis::ResamplingPolicy::kWhenEssBelow, 0.5, 1, {}};
  double prediction_dt_h = 10.0;      ///< prediction step (h); the first one when adaptive
  std::uint32_t horizon_steps = 500;  ///< prediction horizon in steps (<= kMaxHorizonSteps)
  // A prediction grid scaled to the remaining life (0: off, the fixed prediction_dt_h). When
  // > 0, each prediction after the first takes the step prediction_span_factor * m / K, m the
  // last completed prediction's median RUL and K horizon_steps, so the horizon spans this many
  // medians and the RUL's resolution is a fixed share of it; a median beyond the horizon
  // doubles the step instead. Clamped to [prediction_dt_min_h, prediction_dt_max_h].
  double prediction_span_factor = 0.0;  ///< 0, or [1.5, 100]
  double prediction_dt_min_h = 0.0;     ///< (h) > 0 and <= prediction_dt_h when adaptive
  double prediction_dt_max_h = 0.0;     ///< (h) >= prediction_dt_h when adaptive
  prognosis::RulSummaryConfig rul_summary{0.05, 0.95, 100.0, 50};
};

// How a chain builds its filter model (see the header comment).
template <typename Model>
struct ChainModelTraits;

template <>
struct ChainModelTraits<prognosis::GrowthModel> {
  static constexpr std::size_t kIndicator = prognosis::GrowthModel::kX;
  static constexpr std::size_t kGrowth = prognosis::GrowthModel::kA;
  static constexpr bool kIndicatorIsState = true;  // ChainReport::fault_mean is state[kIndicator]
  static bool accepts(prognosis::GrowthForm f) noexcept {
    return f != prognosis::GrowthForm::kShape && f != prognosis::GrowthForm::kClogging;
  }
  // x0 = the indicator at detection, sd = the measurement noise.
  static prognosis::GrowthModelConfig model_config(const ChainConfig& c, double x0,
                                                   double measurement_sd) noexcept {
    prognosis::GrowthModelConfig mc;
    mc.form = c.growth_form;
    mc.x0_mean = x0;
    mc.x0_sd = measurement_sd;
    mc.a0_mean = c.growth_rate_prior_mean;
    mc.a0_sd = c.growth_rate_prior_sd;
    mc.x_noise_sd_per_sqrt_time = c.indicator_noise_sd_per_sqrt_h;
    mc.a_noise_sd_per_sqrt_time = c.growth_noise_sd_per_sqrt_h;
    mc.measurement_sd = measurement_sd;
    mc.measurement_sd_relative = c.measurement_sd_relative;
    return mc;
  }
};

// The shape-estimating model: x0 the indicator at detection, its sd and the growth law's floor
// the measurement noise; ChainReport::growth_rate_mean is the posterior mean of ln r.
template <>
struct ChainModelTraits<prognosis::ShapeGrowthModel> {
  static constexpr std::size_t kIndicator = prognosis::ShapeGrowthModel::kX;
  static constexpr std::size_t kGrowth = prognosis::ShapeGrowthModel::kLogRate;
  static constexpr bool kIndicatorIsState = true;
  static bool accepts(prognosis::GrowthForm f) noexcept { return f == prognosis::GrowthForm::kShape; }
  static prognosis::ShapeGrowthModelConfig model_config(const ChainConfig& c, double x0,
                                                        double measurement_sd) noexcept {
    prognosis::ShapeGrowthModelConfig mc;
    mc.x0_mean = x0;
    mc.x0_sd = measurement_sd;
    const double x_rate = x0 > measurement_sd ? x0 : measurement_sd;
    const double r0 = x_rate * c.shape_rate_prior_rel_per_h;
    mc.log_rate0_mean = r0 > 0.0 && std::isfinite(r0) ? std::log(r0) : 0.0;
    mc.log_rate0_sd = c.shape_rate_prior_log_sd;
    mc.shape0_mean = c.shape_prior_mean;
    mc.shape0_sd = c.shape_prior_sd;
    mc.shape_min = c.shape_min;
    mc.shape_max = c.shape_max;
    mc.x_noise_sd_per_sqrt_time = c.indicator_noise_sd_per_sqrt_h;
    mc.log_rate_noise_sd_per_sqrt_time = c.shape_log_rate_noise_sd_per_sqrt_h;
    mc.shape_noise_sd_per_sqrt_time = c.shape_noise_sd_per_sqrt_h;
    mc.x_floor = measurement_sd;
    mc.measurement_sd = measurement_sd;
    mc.measurement_sd_relative = c.measurement_sd_relative;
    return mc;
  }
};

// The clogging model: c0 = h^-1(x0), its sd the indicator's measurement noise at x0 over dh/dc
// there; the rate prior from the usage since the baseline (elapsed_h, 0: unknown) or the
// configured one (ChainConfig, the clog_* fields). kIndicatorIsState = false: the indicator is
// h(c), not a state component, so the chain reports the posterior of h(c) (ChainReport::
// fault_mean, in indicator units as for every model) and kIndicator names the state it is a
// function of. ChainReport::growth_rate_mean is the posterior mean of dc/dt (1/h).
template <>
struct ChainModelTraits<prognosis::ClogGrowthModel> {
  static constexpr std::size_t kIndicator = prognosis::ClogGrowthModel::kC;
  static constexpr bool kIndicatorIsState = false;
  static constexpr std::size_t kGrowth = prognosis::ClogGrowthModel::kRate;
  static bool accepts(prognosis::GrowthForm f) noexcept {
    return f == prognosis::GrowthForm::kClogging;
  }
  static prognosis::ClogGrowthModelConfig model_config(const ChainConfig& c, double x0,
                                                       double measurement_sd,
                                                       double elapsed_h = 0.0) noexcept {
    prognosis::ClogGrowthModelConfig mc;
    mc.kappa = c.clog_kappa;
    mc.exponent = c.clog_exponent;
    mc.c_max = c.clog_max;
    const double c0 = prognosis::clog_from_indicator(x0, mc.kappa, mc.exponent, mc.c_min, mc.c_max);
    mc.c0_mean = c0;
    const double slope = prognosis::clog_indicator_slope(c0, mc.kappa, mc.exponent);
    const double sd_y =
        prognosis::indicator_measurement_sd(measurement_sd, c.measurement_sd_relative, x0);
    // A bad kappa or n gives a garbage slope here; configure() refuses the configuration anyway.
    mc.c0_sd = slope > 0.0 && std::isfinite(slope) ? sd_y / slope : 0.0;
    const double from_usage = c0 / elapsed_h;
    if (c.clog_rate_prior_from_usage && elapsed_h > 0.0 && c0 > 0.0 && std::isfinite(from_usage)) {
      mc.rate0_mean = from_usage;
      // Unsure to its own size: the baseline may have seen some clogging, c0 is one noisy value.
      mc.rate0_sd = c.clog_rate_prior_sd_per_h > from_usage ? c.clog_rate_prior_sd_per_h : from_usage;
    } else {
      mc.rate0_mean = c.clog_rate_prior_mean_per_h;
      mc.rate0_sd = c.clog_rate_prior_sd_per_h;
    }
    mc.c_noise_sd_per_sqrt_time = c.clog_noise_sd_per_sqrt_h;
    mc.rate_noise_sd_per_sqrt_time = c.clog_rate_noise_sd_per_sqrt_h;
    mc.measurement_sd = measurement_sd;
    mc.measurement_sd_relative = c.measurement_sd_relative;
    return mc;
  }
};

template <typename Model>
class FaultChain {
 public:
  using Traits = ChainModelTraits<Model>;
  using Filter = prognosis::ParticleFilter<Model, kMaxParticles>;
  using Predictor = prognosis::Predictor<Model, kMaxParticles, kMaxHorizonSteps>;

  // Everything of the chain's configuration except the feature extractor (the engine's).
  static core::Status validate(const ChainConfig& c) noexcept;
  // Validates; the detector is the last fallible step (it keeps its state when it refuses).
  core::Status configure(const ChainConfig& c) noexcept;
  void reset() noexcept;

  // A feature value at usage time usage_h from window window_id (0: none). oil_temp_k: for
  // the compensation (NaN: none applied). Fills the chain's report entry; a filter update
  // raises a prediction request (prediction_wanted()).
  // supply_pa: for the supply compensation (NaN: none applied).
  core::Status on_feature(double usage_h, double feature, double oil_temp_k, double supply_pa,
                          std::uint16_t window_id, ChainReport& report) noexcept;
  // Whether the chain compensates for temperature / supply pressure (windows need them).
  bool needs_temperature() const noexcept {
    return config_.temperature_exponent > 0.0 || config_.feature_temperature_exponent > 0.0;
  }
  bool needs_supply() const noexcept {
    return config_.supply_exponent != 0.0 || config_.feature_supply_exponent != 0.0;
  }
  // The window the chain consumes ended without a feature: why (HealthBits).
  void on_no_feature(std::uint32_t health_bits, ChainReport& report) noexcept {
    report.status |= health_bits;
  }
  // The window's dP zero estimate (FeatureResult::dp_zero_valid / dp_zero_pa). true: a sensor
  // fault, flagged (kHealthSensorFault) and counted; the caller then gives the window's
  // feature to nobody. false: the feature may go to on_feature().
  bool on_sensor_zero(bool valid, double estimate_pa, ChainReport& report) noexcept {
    const bool fault = sensor_check_.check(valid, estimate_pa);
    report.dp_zero_shift_pa = sensor_check_.shift_pa();
    if (fault) {
      ++report.sensor_faults;
      report.status |= kHealthSensorFault;
    }
    return fault;
  }
  const SensorZeroCheck& sensor_check() const noexcept { return sensor_check_; }

  bool prediction_wanted() const noexcept { return prediction_wanted_; }
  // Starts the requested prediction in the shared predictor (clears the request).
  core::Status start_prediction(Predictor& p) noexcept {
    prediction_wanted_ = false;
    return p.start(filter_, prediction_);
  }
  // The predictor finished this chain's prediction with status s.
  void complete_prediction(const Predictor& p, core::Status s, ChainReport& report) noexcept;

  const Filter& filter() const noexcept { return filter_; }
  const detect::Detector& detector() const noexcept { return detector_; }
  const ChainConfig& config() const noexcept { return config_; }
  bool prognosis_active() const noexcept { return prognosis_active_; }
  double last_feature_usage_h() const noexcept { return last_feature_usage_h_; }
  // The hazard zone, step and horizon of the chain's predictions (set when prognosis starts; with
  // prediction_span_factor the step is the next prediction's, set when the last one completed).
  const prognosis::PredictionConfig& prediction_config() const noexcept { return prediction_; }

 private:
  double to_indicator(double feature) const noexcept;
  double compensation(double oil_temp_k) const noexcept;
  double feature_compensation(double oil_temp_k) const noexcept;
  static double supply_factor(double exponent, double supply_pa, double reference_pa) noexcept;
  core::Status start_prognosis(double indicator, double usage_h, ChainReport& report) noexcept;
  void publish_filter(ChainReport& report) const noexcept;

  ChainConfig config_{};
  detect::Detector detector_{};
  SensorZeroCheck sensor_check_{};
  Model model_{};
  Filter filter_{};
  prognosis::PredictionConfig prediction_{};
  double last_feature_usage_h_ = 0.0;
  bool have_feature_time_ = false;
  double baseline_mean_ = 0.0;
  double baseline_sd_ = 0.0;
  double baseline_usage_h_ = 0.0;  ///< usage of the feature that completed the baseline (h)
  bool baseline_ready_ = false;
  bool prognosis_active_ = false;
  bool prediction_wanted_ = false;
};

// The chain type of the engine today (GrowthModel); fault_chain.cpp instantiates it.
using GrowthChain = FaultChain<prognosis::GrowthModel>;
extern template class FaultChain<prognosis::GrowthModel>;
extern template class FaultChain<prognosis::ShapeGrowthModel>;
extern template class FaultChain<prognosis::ClogGrowthModel>;

}  // namespace ehsa::engine
