#pragma once
// The member definitions of FaultChain<Model> (fault_chain.hpp). fault_chain.cpp instantiates
// them for GrowthModel; a project that adds a model (and its ChainModelTraits) includes this
// file in one translation unit and instantiates FaultChain<ItsModel> there.
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "ehsa/engine/fault_chain.hpp"

namespace ehsa::engine {

namespace chain_detail {
// Two-sided 90 % interval of a normal: the fault estimate's band.
constexpr double kZ90 = 1.6448536269514722;
// Floor of the data-driven measurement noise (indicator units): a baseline of identical
// values would otherwise give sd = 0, which the growth model refuses.
constexpr double kMinMeasurementSd = 1e-6;

inline bool finite_positive(double v) noexcept { return std::isfinite(v) && v > 0.0; }

// The optional members of ChainModelTraits (fault_chain.hpp): kIndicatorIsState (default true)
// and a model_config that takes the usage since the baseline.
template <typename T, typename = void>
struct IndicatorIsState : std::true_type {};
template <typename T>
struct IndicatorIsState<T, std::void_t<decltype(T::kIndicatorIsState)>>
    : std::bool_constant<T::kIndicatorIsState> {};
template <typename T, typename = void>
struct TakesElapsed : std::false_type {};
template <typename T>
struct TakesElapsed<T, std::void_t<decltype(T::model_config(std::declval<const ChainConfig&>(),
                                                            0.0, 0.0, 0.0))>> : std::true_type {};

template <typename Traits>
auto model_config(const ChainConfig& c, double x0, double measurement_sd,
                  double elapsed_h) noexcept {
  if constexpr (TakesElapsed<Traits>::value) {
    return Traits::model_config(c, x0, measurement_sd, elapsed_h);
  } else {
    (void)elapsed_h;
    return Traits::model_config(c, x0, measurement_sd);
  }
}
}  // namespace chain_detail

template <typename Model>
core::Status FaultChain<Model>::validate(const ChainConfig& c) noexcept {
  if (c.window_phase != core::Phase::kBit && c.window_phase != core::Phase::kFlight)
    return core::Status::kInvalidArgument;
  if (!(c.temperature_exponent >= 0.0 && c.temperature_exponent <= 3.0))
    return core::Status::kInvalidArgument;
  if (!(c.feature_temperature_exponent >= 0.0 && c.feature_temperature_exponent <= 3.0))
    return core::Status::kInvalidArgument;
  if (!std::isfinite(features::viscosity_ratio_to_40c(313.15 + 30.0, c.viscosity)))
    return core::Status::kInvalidArgument;
  if (!(c.feature_supply_exponent >= -3.0 && c.feature_supply_exponent <= 3.0) ||
      !(c.supply_exponent >= -3.0 && c.supply_exponent <= 3.0) ||
      !(std::isfinite(c.supply_reference_pa) && c.supply_reference_pa > 0.0))
    return core::Status::kInvalidArgument;
  const FailureThreshold& t = c.failure;
  if (!std::isfinite(t.mean) || !std::isfinite(t.sd) || !std::isfinite(t.lower) ||
      !std::isfinite(t.upper) || t.sd < 0.0 || t.lower > t.upper ||
      (t.lower == 0.0 && t.upper == 0.0))
    return core::Status::kInvalidArgument;
  if (t.sd > 0.0 && !(t.lower < t.upper)) return core::Status::kInvalidArgument;
  if (t.units == ThresholdUnits::kFeature && !(t.lower > 0.0))
    return core::Status::kInvalidArgument;
  core::Status s = detect::Detector::validate(c.detector);
  if (s != core::Status::kOk) return s;
  s = SensorZeroCheck::validate(c.sensor_check);
  if (s != core::Status::kOk) return s;

  const double probe_sd = c.measurement_noise == MeasurementNoise::kFixed ? c.measurement_sd : 1.0;
  if (!Traits::accepts(c.growth_form)) return core::Status::kInvalidArgument;
  Model probe_model;
  s = probe_model.configure(chain_detail::model_config<Traits>(c, 0.0, probe_sd, 0.0));
  if (s != core::Status::kOk) return s;
  const prognosis::FilterConfig& f = c.filter;
  if (f.particle_count == 0) return core::Status::kInvalidArgument;
  if (f.particle_count > kMaxParticles) return core::Status::kCapacityExceeded;
  if (!(f.ess_threshold >= 0.0 && f.ess_threshold <= 1.0)) return core::Status::kInvalidArgument;
  if (!chain_detail::finite_positive(c.prediction_dt_h) || c.horizon_steps == 0)
    return core::Status::kInvalidArgument;
  if (c.horizon_steps > kMaxHorizonSteps) return core::Status::kCapacityExceeded;
  if (c.prediction_span_factor != 0.0 &&
      !(c.prediction_span_factor >= 1.5 && c.prediction_span_factor <= 100.0 &&
        chain_detail::finite_positive(c.prediction_dt_min_h) &&
        c.prediction_dt_min_h <= c.prediction_dt_h && std::isfinite(c.prediction_dt_max_h) &&
        c.prediction_dt_max_h >= c.prediction_dt_h))
    return core::Status::kInvalidArgument;
  return prognosis::validate(c.rul_summary);
}

template <typename Model>
core::Status FaultChain<Model>::configure(const ChainConfig& c) noexcept {
  core::Status s = validate(c);
  if (s != core::Status::kOk) return s;
  s = detector_.configure(c.detector);  // validated: cannot refuse
  if (s != core::Status::kOk) return s;
  config_ = c;
  sensor_check_.configure(c.sensor_check);
  reset();
  return core::Status::kOk;
}

template <typename Model>
void FaultChain<Model>::reset() noexcept {
  last_feature_usage_h_ = 0.0;
  have_feature_time_ = false;
  baseline_mean_ = 0.0;
  baseline_sd_ = 0.0;
  baseline_usage_h_ = 0.0;
  baseline_ready_ = false;
  prognosis_active_ = false;
  prediction_wanted_ = false;
  sensor_check_.reset();
}

template <typename Model>
double FaultChain<Model>::to_indicator(double feature) const noexcept {
  if (!baseline_ready_ || !(baseline_mean_ != 0.0)) return 0.0;
  const double r = feature / baseline_mean_ - 1.0;
  switch (config_.detector.direction) {
    case detect::Direction::kRising: return r;
    case detect::Direction::kFalling: return -r;
    case detect::Direction::kTwoSided: return std::fabs(r);
  }
  return r;
}

template <typename Model>
double FaultChain<Model>::compensation(double oil_temp_k) const noexcept {
  if (!(config_.temperature_exponent > 0.0) || !std::isfinite(oil_temp_k)) return 1.0;
  const double r = features::viscosity_ratio_to_40c(oil_temp_k, config_.viscosity);
  return std::isfinite(r) && r > 0.0 ? std::pow(r, config_.temperature_exponent) : 1.0;
}

template <typename Model>
double FaultChain<Model>::feature_compensation(double oil_temp_k) const noexcept {
  if (!(config_.feature_temperature_exponent > 0.0) || !std::isfinite(oil_temp_k)) return 1.0;
  const double r = features::viscosity_ratio_to_40c(oil_temp_k, config_.viscosity);
  return std::isfinite(r) && r > 0.0 ? std::pow(r, config_.feature_temperature_exponent) : 1.0;
}

template <typename Model>
double FaultChain<Model>::supply_factor(double exponent, double supply_pa,
                                        double reference_pa) noexcept {
  if (exponent == 0.0 || !(std::isfinite(supply_pa) && supply_pa > 0.0)) return 1.0;
  const double f = std::pow(supply_pa / reference_pa, exponent);
  return std::isfinite(f) && f > 0.0 ? f : 1.0;
}

template <typename Model>
core::Status FaultChain<Model>::on_feature(double usage_h, double raw_feature, double oil_temp_k,
                                           double supply_pa, std::uint16_t window_id,
                                           ChainReport& report) noexcept {
  if (!std::isfinite(raw_feature) || !std::isfinite(usage_h)) {
    report.status |= kHealthFeatureRejected;
    return core::Status::kNotFinite;
  }
  const double p_ref = config_.supply_reference_pa;
  const double feature = raw_feature / feature_compensation(oil_temp_k) *
                         supply_factor(config_.feature_supply_exponent, supply_pa, p_ref);
  if (have_feature_time_ && !(usage_h > last_feature_usage_h_)) {
    report.status |= kHealthFeatureTimeInvalid;
    return core::Status::kOutOfRange;
  }
  const detect::DetectionResult det = detector_.update(feature);
  if (det.status != core::Status::kOk) {
    report.status |= kHealthFeatureRejected;
    return det.status;
  }
  const double dt_h = usage_h - last_feature_usage_h_;
  const bool first_feature = !have_feature_time_;
  last_feature_usage_h_ = usage_h;
  have_feature_time_ = true;

  if (!baseline_ready_ && det.state != detect::DetectorState::kCollectingBaseline) {
    baseline_ready_ = true;
    baseline_mean_ = det.baseline_mean;
    baseline_sd_ = det.baseline_sd;
    baseline_usage_h_ = usage_h;
  }
  const double indicator =
      baseline_ready_ ? to_indicator(feature) * compensation(oil_temp_k) *
                            supply_factor(config_.supply_exponent, supply_pa, p_ref)
                      : 0.0;

  report.window_id = window_id;
  report.feature_new = true;
  report.feature = raw_feature;  // the extractor's value; the detector saw it compensated
  report.indicator = indicator;
  ++report.feature_count;
  report.detector_state = det.state;
  report.confidence = det.confidence;
  if (det.latched_now) {
    report.alarm = true;
    report.alarm_usage_h = usage_h;
  }

  core::Status s = core::Status::kOk;
  if (report.alarm && !prognosis_active_) {
    s = start_prognosis(indicator, usage_h, report);
  } else if (prognosis_active_ && !first_feature) {
    s = filter_.update(indicator, dt_h);
    if (s == core::Status::kDegenerate) report.status |= kHealthFilterDegenerate;
    else if (s != core::Status::kOk) report.status |= kHealthFilterRejected;
    if (s == core::Status::kOk) {
      prediction_wanted_ = true;
      report.rul_reference_usage_h = usage_h;
    }
  }
  publish_filter(report);
  return s;
}

template <typename Model>
core::Status FaultChain<Model>::start_prognosis(double indicator, double usage_h,
                                          ChainReport& report) noexcept {
  if (!(baseline_mean_ > 0.0)) return core::Status::kDegenerate;  // ratio indicator undefined
  // Failure threshold into indicator units.
  const FailureThreshold& t = config_.failure;
  double lo = t.lower, hi = t.upper, mean = t.mean, sd = t.sd;
  if (t.units == ThresholdUnits::kFeature) {
    lo = to_indicator(t.lower);
    hi = to_indicator(t.upper);
    mean = to_indicator(t.mean);
    sd = t.sd / baseline_mean_;
    if (lo > hi) {
      const double tmp = lo;
      lo = hi;
      hi = tmp;
    }
  }
  core::Status s = sd > 0.0 ? prediction_.hazard.set_truncated_normal(mean, sd, lo, hi)
                      : prediction_.hazard.set_uniform(lo, hi);
  if (s != core::Status::kOk) return s;
  prediction_.dt = config_.prediction_dt_h;
  prediction_.horizon_steps = config_.horizon_steps;
  prediction_.summary = config_.rul_summary;

  double meas_sd = config_.measurement_sd;
  if (config_.measurement_noise == MeasurementNoise::kFromBaseline) {
    meas_sd = baseline_sd_ / baseline_mean_;
    if (!(meas_sd >= chain_detail::kMinMeasurementSd))
      meas_sd = chain_detail::kMinMeasurementSd;
  }
  s = model_.configure(chain_detail::model_config<Traits>(config_, indicator, meas_sd,
                                                        usage_h - baseline_usage_h_));
  if (s != core::Status::kOk) return s;
  s = filter_.init(model_, config_.filter);
  if (s != core::Status::kOk) return s;
  prognosis_active_ = true;
  prediction_wanted_ = true;
  report.rul_reference_usage_h = usage_h;
  return core::Status::kOk;
}

template <typename Model>
void FaultChain<Model>::complete_prediction(const Predictor& p, core::Status s,
                                            ChainReport& report) noexcept {
  if (s != core::Status::kOk) return;
  const prognosis::RulSummary& r = p.rul();
  if (config_.prediction_span_factor > 0.0) {
    const double dt = p.dt();
    double next = std::isfinite(r.median)
                      ? config_.prediction_span_factor * r.median /
                            static_cast<double>(config_.horizon_steps)
                      : 2.0 * dt;
    if (!(next >= config_.prediction_dt_min_h)) next = config_.prediction_dt_min_h;  // NaN too
    if (next > config_.prediction_dt_max_h) next = config_.prediction_dt_max_h;
    prediction_.dt = next;  // the step of the chain's next prediction
  }
  report.rul_valid = true;
  report.rul_mean_h = r.mean;
  report.rul_median_h = r.median;
  report.rul_lower_h = r.interval_lower;
  report.rul_upper_h = r.interval_upper;
  // Normalised by the total mass: a sum of normalised weights can round 1-3 ulp above 1 (found
  // by the engine fuzzer with 32 particles); beyond / (within + beyond) cannot exceed 1 under
  // IEEE rounding (the rounded sum of non-negative terms is at least each term).
  const double total = r.mass_within_horizon + r.mass_beyond_horizon;
  report.rul_beyond_horizon = total > 0.0 ? r.mass_beyond_horizon / total : 0.0;
}

template <typename Model>
void FaultChain<Model>::publish_filter(ChainReport& report) const noexcept {
  report.prognosis_active = prognosis_active_;
  if (!prognosis_active_) return;
  double m = 0.0, sd = 0.0;
  if constexpr (chain_detail::IndicatorIsState<Traits>::value) {
    m = filter_.mean(Traits::kIndicator);
    sd = std::sqrt(filter_.variance(Traits::kIndicator));
  } else {
    // The indicator is a function of the state (h(c)): its posterior moments, the filter's
    // mean() and variance() arithmetic on model.indicator(particle).
    const Model& model = filter_.model();
    const std::size_t n = filter_.size();
    for (std::size_t i = 0; i < n; ++i) m += filter_.weight(i) * model.indicator(filter_.particle(i));
    double v = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double e = model.indicator(filter_.particle(i)) - m;
      v += filter_.weight(i) * e * e;
    }
    sd = std::sqrt(v);
  }
  report.fault_mean = m;
  report.fault_lower = m - chain_detail::kZ90 * sd;
  report.fault_upper = m + chain_detail::kZ90 * sd;
  report.growth_rate_mean = filter_.mean(Traits::kGrowth);
}

}  // namespace ehsa::engine
