#include "ehsa/engine/phm_engine.hpp"

#include <cmath>
#include <limits>

namespace ehsa::engine {

using core::Status;

namespace {
// Two-sided 90 % interval of a normal: the fault estimate's band.
constexpr double kZ90 = 1.6448536269514722;
// Floor of the data-driven measurement noise (indicator units): a baseline of identical
// values would otherwise give sd = 0, which the growth model refuses.
constexpr double kMinMeasurementSd = 1e-6;

bool finite_positive(double v) noexcept { return std::isfinite(v) && v > 0.0; }

constexpr std::uint32_t kUsedChannels = core::channel_bit(core::kChPos) |
                                        core::channel_bit(core::kChSpool) |
                                        core::channel_bit(core::kChDp);

Status check_filter_config(const prognosis::FilterConfig& f) noexcept {
  if (f.particle_count == 0) return Status::kInvalidArgument;
  if (f.particle_count > kMaxParticles) return Status::kCapacityExceeded;
  if (!(f.ess_threshold >= 0.0 && f.ess_threshold <= 1.0)) return Status::kInvalidArgument;
  return Status::kOk;
}
}  // namespace

EngineConfig default_engine_config() noexcept {
  EngineConfig c;
  // The default BIT feature is the spool opening per unit pressure (1/K_p), which rises
  // with internal leakage.
  c.detector.direction = detect::Direction::kRising;
  return c;
}

Status PhmEngine::check(const EngineConfig& c) const noexcept {
  if (!finite_positive(c.sample_hz)) return Status::kInvalidArgument;
  Status s = signal::validate_cutoff(c.conditioning_cutoff_hz, c.sample_hz);
  if (s != Status::kOk) return s;
  s = signal::validate_cutoff(c.speed_bandwidth_hz, c.sample_hz);
  if (s != Status::kOk) return s;
  if (!(std::isfinite(c.bit_settle_s) && c.bit_settle_s >= 0.0)) return Status::kInvalidArgument;
  if (!(c.temperature_exponent >= 0.0 && c.temperature_exponent <= 3.0))
    return Status::kInvalidArgument;
  if (!std::isfinite(features::viscosity_ratio_to_40c(313.15 + 30.0, c.viscosity)))
    return Status::kInvalidArgument;
  if (!(std::isfinite(c.max_time_gap_factor) && c.max_time_gap_factor > 1.0))
    return Status::kInvalidArgument;
  const FrameChecks& k = c.checks;
  if (!valid_limits(k.pos) || !valid_limits(k.spool) || !valid_limits(k.dp) ||
      !valid_limits(k.oil_temp) || !std::isfinite(k.usage_min_h) || k.reanchor_after == 0 ||
      !(k.bit_max_gap_s > 0.0) || !(k.bit_max_bad_share >= 0.0 && k.bit_max_bad_share <= 1.0))
    return Status::kInvalidArgument;
  features::PressureGainFeature probe_feature;
  s = probe_feature.configure(c.feature);
  if (s != Status::kOk) return s;

  const FailureThreshold& t = c.failure;
  if (!std::isfinite(t.mean) || !std::isfinite(t.sd) || !std::isfinite(t.lower) ||
      !std::isfinite(t.upper) || t.sd < 0.0 || t.lower > t.upper ||
      (t.lower == 0.0 && t.upper == 0.0))
    return Status::kInvalidArgument;
  if (t.sd > 0.0 && !(t.lower < t.upper)) return Status::kInvalidArgument;
  if (t.units == ThresholdUnits::kFeature && !(t.lower > 0.0)) return Status::kInvalidArgument;

  prognosis::GrowthModelConfig mc;
  mc.form = c.growth_form;
  mc.a0_mean = c.growth_rate_prior_mean;
  mc.a0_sd = c.growth_rate_prior_sd;
  mc.x_noise_sd_per_sqrt_time = c.indicator_noise_sd_per_sqrt_h;
  mc.a_noise_sd_per_sqrt_time = c.growth_noise_sd_per_sqrt_h;
  mc.measurement_sd = c.measurement_noise == MeasurementNoise::kFixed ? c.measurement_sd : 1.0;
  mc.measurement_sd_relative = c.measurement_sd_relative;
  prognosis::GrowthModel probe_model;
  s = probe_model.configure(mc);
  if (s != Status::kOk) return s;
  s = check_filter_config(c.filter);
  if (s != Status::kOk) return s;
  if (!finite_positive(c.prediction_dt_h) || c.horizon_steps == 0 || c.prediction_budget == 0)
    return Status::kInvalidArgument;
  if (c.horizon_steps > kMaxHorizonSteps) return Status::kCapacityExceeded;
  return prognosis::validate(c.rul_summary);
}

Status PhmEngine::init(const EngineConfig& config) noexcept {
  Status s = check(config);
  if (s != Status::kOk) return s;
  // The detector is the last fallible step: it keeps its previous state when it refuses.
  s = detector_.configure(config.detector);
  if (s != Status::kOk) return s;
  config_ = config;
  // Pre-validated above: these cannot fail.
  (void)lp_dp_.configure(config.conditioning_cutoff_hz, config.sample_hz);
  (void)lp_spool_.configure(config.conditioning_cutoff_hz, config.sample_hz);
  (void)speed_.configure(config.speed_bandwidth_hz, config.sample_hz);
  (void)dp_rate_.configure(config.speed_bandwidth_hz, config.sample_hz);
  (void)feature_.configure(config.feature);
  mon_pos_.configure(config.checks.pos, config.checks.reanchor_after);
  mon_spool_.configure(config.checks.spool, config.checks.reanchor_after);
  mon_dp_.configure(config.checks.dp, config.checks.reanchor_after);
  mon_temp_.configure(config.checks.oil_temp, config.checks.reanchor_after);
  settle_samples_ = static_cast<std::uint32_t>(std::ceil(config.bit_settle_s * config.sample_hz));
  reset_state();
  initialized_ = true;
  return Status::kOk;
}

void PhmEngine::reset_state() noexcept {
  report_ = HealthReport{};
  report_.detector_state = detector_.state();
  last_time_us_ = 0;
  delivered_us_ = 0;
  have_time_ = false;
  last_usage_h_ = 0.0;
  have_usage_ = false;
  usage_rejections_ = 0;
  mon_pos_.start(0.0, 0);
  mon_spool_.start(0.0, 0);
  mon_dp_.start(0.0, 0);
  mon_temp_.start(0.0, 0);
  have_temp_ = false;
  bit_rejected_ = bit_missing_ = 0.0;
  run_taint_ = 0;
  in_bit_ = false;
  bit_id_ = 0;
  bit_samples_ = 0;
  bit_usage_h_ = 0.0;
  bit_temp_sum_k_ = 0.0;
  bit_temp_n_ = 0;
  last_feature_usage_h_ = 0.0;
  have_feature_time_ = false;
  baseline_mean_ = 0.0;
  baseline_sd_ = 0.0;
  baseline_ready_ = false;
  prognosis_active_ = false;
  prediction_pending_ = false;
}

// The checks in the order a dropped frame is counted under: validity bits, finite values,
// clock, usage clock, range (every frame); then stuck-at and jump against the BIT run's own
// samples (only frames that continue the run in progress).
Status PhmEngine::screen(const core::SensorFrame& f, std::uint32_t& bits,
                         std::uint32_t& channels, bool& reanchored) noexcept {
  if ((f.valid & kUsedChannels) != kUsedChannels) {
    bits |= kHealthFrameInvalid;
    channels |= kUsedChannels & ~f.valid;
    return Status::kInvalidArgument;
  }
  if (!std::isfinite(f.pos_m) || !std::isfinite(f.spool_m) || !std::isfinite(f.dp_pa) ||
      !std::isfinite(f.usage_h)) {
    bits |= kHealthFrameNonFinite;
    return Status::kNotFinite;
  }
  if (have_time_ && f.time_us <= last_time_us_) {
    bits |= kHealthFrameTimeBackwards;
    return Status::kOutOfRange;
  }
  const FrameChecks& k = config_.checks;
  if (f.usage_h < k.usage_min_h) {
    bits |= kHealthFrameUsageInvalid;
    return Status::kOutOfRange;
  }
  if (have_usage_ && f.usage_h < last_usage_h_) {
    // A single corrupted (too large) usage value must not lock every later frame out.
    if (usage_rejections_ < k.reanchor_after) {
      ++usage_rejections_;
      bits |= kHealthFrameUsageInvalid;
      return Status::kOutOfRange;
    }
    reanchored = true;
    bits |= kHealthFrameReanchored;
  }
  if (!mon_pos_.in_range(f.pos_m)) channels |= core::channel_bit(core::kChPos);
  if (!mon_spool_.in_range(f.spool_m)) channels |= core::channel_bit(core::kChSpool);
  if (!mon_dp_.in_range(f.dp_pa)) channels |= core::channel_bit(core::kChDp);
  if (channels != 0) {
    bits |= kHealthFrameOutOfRange;
    return Status::kOutOfRange;
  }
  if (in_bit_ && f.phase == core::Phase::kBit && f.bit_id == bit_id_)
    return judge_channels(f, bits, channels, reanchored);
  return Status::kOk;
}

Status PhmEngine::judge_channels(const core::SensorFrame& f, std::uint32_t& bits,
                                 std::uint32_t& channels, bool& reanchored) noexcept {
  struct Item {
    ChannelMonitor& monitor;
    double value;
    core::SensorChannel channel;
  };
  Item items[] = {{mon_pos_, f.pos_m, core::kChPos},
                  {mon_spool_, f.spool_m, core::kChSpool},
                  {mon_dp_, f.dp_pa, core::kChDp}};
  std::uint32_t drop_bits = 0, drop_channels = 0, anchor_channels = 0;
  // Every channel is judged (no early exit), so each one's run length and jump count see
  // every frame of the run.
  for (Item& it : items) {
    switch (it.monitor.judge(it.value, f.time_us)) {
      case ChannelVerdict::kOk: break;
      case ChannelVerdict::kStuck:
        drop_bits |= kHealthFrameStuck;
        drop_channels |= core::channel_bit(it.channel);
        break;
      case ChannelVerdict::kJump:
        drop_bits |= kHealthFrameJump;
        drop_channels |= core::channel_bit(it.channel);
        break;
      case ChannelVerdict::kReanchored:
        anchor_channels |= core::channel_bit(it.channel);
        break;
    }
  }
  if (drop_bits != 0) {
    bits |= drop_bits;
    channels |= drop_channels;
    return (drop_bits & kHealthFrameStuck) ? Status::kInvalidArgument : Status::kOutOfRange;
  }
  if (anchor_channels != 0) {
    reanchored = true;
    bits |= kHealthFrameReanchored;
    channels |= anchor_channels;
  }
  for (Item& it : items) it.monitor.accept(it.value);
  return Status::kOk;
}

void PhmEngine::count_rejection(std::uint32_t bits) noexcept {
  ++report_.frames_rejected;
  // One cause per frame: the first check that failed (screen()'s order); stuck wins over a
  // jump on another channel of the same frame.
  if (bits & kHealthFrameInvalid) ++report_.rejected_invalid;
  else if (bits & kHealthFrameNonFinite) ++report_.rejected_non_finite;
  else if (bits & kHealthFrameTimeBackwards) ++report_.rejected_time;
  else if (bits & kHealthFrameUsageInvalid) ++report_.rejected_usage;
  else if (bits & kHealthFrameOutOfRange) ++report_.rejected_range;
  else if (bits & kHealthFrameStuck) ++report_.rejected_stuck;
  else ++report_.rejected_jump;
}

Status PhmEngine::step(const core::SensorFrame& frame, HealthReport& report) noexcept {
  if (!initialized_) return Status::kNotInitialized;
  report_.status = 0;
  report_.feature_new = false;
  report_.channels = 0;
  std::uint32_t bits = 0, channels = 0;
  bool reanchored = false;
  const Status verdict = screen(frame, bits, channels, reanchored);
  if (verdict != Status::kOk) {
    // A frame that arrived, even unusable, is not a missing sample: remember its time for the
    // gap measurement (unless its clock is the problem).
    if (!(bits & kHealthFrameTimeBackwards) && (!have_time_ || frame.time_us > last_time_us_) &&
        frame.time_us > delivered_us_)
      delivered_us_ = frame.time_us;
    count_rejection(bits);
    if (in_bit_) {  // a drop inside a run counts against its share of good samples
      bit_rejected_ += 1.0;
      if (bits & kHealthFrameStuck) run_taint_ |= kTaintStuck;
      report_.bit_taint = run_taint_;
    }
    report_.status = bits;
    report_.channels = channels;
    report = report_;
    return verdict;
  }
  // Gap: the time without any frame delivered (dropped ones included, they are counted as
  // dropped, not missing).
  double dt_s = 0.0;
  if (have_time_) {
    const std::uint64_t since_us =
        delivered_us_ > last_time_us_ && delivered_us_ < frame.time_us ? delivered_us_
                                                                        : last_time_us_;
    dt_s = static_cast<double>(frame.time_us - since_us) * 1e-6;
    if (dt_s * config_.sample_hz > config_.max_time_gap_factor) bits |= kHealthFrameTimeGap;
  }
  const bool bit_frame = frame.phase == core::Phase::kBit;
  if (in_bit_ && bit_frame && frame.bit_id == bit_id_) {
    const double periods = dt_s * config_.sample_hz;
    if (periods >= 1.5) bit_missing_ += std::round(periods) - 1.0;
    if (dt_s > config_.checks.bit_max_gap_s) run_taint_ |= kTaintTimeGap;
    if (reanchored) run_taint_ |= kTaintReanchored;
  }
  last_time_us_ = frame.time_us;
  delivered_us_ = frame.time_us;
  have_time_ = true;
  last_usage_h_ = frame.usage_h;
  have_usage_ = true;
  usage_rejections_ = 0;
  report_.time_us = frame.time_us;
  report_.usage_h = frame.usage_h;

  // A run that ends here publishes its causes (end_bit()), even if the next one begins on the
  // same frame; otherwise the report shows the run in progress, or the last one between runs.
  const bool ended = in_bit_ && (!bit_frame || frame.bit_id != bit_id_);
  if (ended) end_bit();
  if (bit_frame && !in_bit_) begin_bit(frame);
  if (in_bit_ && !ended) report_.bit_taint = run_taint_;

  Status result = Status::kOk;
  if (in_bit_) {
    // Finite by screen(): these updates cannot refuse.
    (void)lp_dp_.update(frame.dp_pa);
    (void)lp_spool_.update(frame.spool_m);
    (void)speed_.update(frame.pos_m);
    (void)dp_rate_.update(lp_dp_.value());
    add_temperature(frame, bits, channels);
    if (++bit_samples_ > settle_samples_) {
      result = feature_.add(lp_spool_.value(), lp_dp_.value(), speed_.value(), dp_rate_.value());
    }
  }
  advance_prediction();
  report_.status |= bits;
  report_.channels = channels;
  report = report_;
  return result;
}

// The oil temperature only serves the compensation: a doubtful one leaves the run's mean, the
// frame (spool, dP) stays. Its jump check runs against the run's last accepted temperature.
void PhmEngine::add_temperature(const core::SensorFrame& f, std::uint32_t& bits,
                                std::uint32_t& channels) noexcept {
  if (!(f.valid & core::channel_bit(core::kChOilTemp))) return;  // the source has none
  const double t_k = f.oil_temp_k;
  bool ok = std::isfinite(t_k) && mon_temp_.in_range(t_k);
  if (ok && !have_temp_) {
    mon_temp_.start(t_k, f.time_us);
    have_temp_ = true;
  } else if (ok) {
    const ChannelVerdict v = mon_temp_.judge(t_k, f.time_us);
    ok = v == ChannelVerdict::kOk || v == ChannelVerdict::kReanchored;
    if (ok) mon_temp_.accept(t_k);
  }
  if (!ok) {
    bits |= kHealthOilTempRejected;
    channels |= core::channel_bit(core::kChOilTemp);
    return;
  }
  bit_temp_sum_k_ += t_k;
  ++bit_temp_n_;
}

void PhmEngine::begin_bit(const core::SensorFrame& f) noexcept {
  in_bit_ = true;
  bit_id_ = f.bit_id;
  bit_samples_ = 0;
  bit_usage_h_ = f.usage_h;
  bit_temp_sum_k_ = 0.0;
  bit_temp_n_ = 0;
  bit_rejected_ = bit_missing_ = 0.0;
  run_taint_ = 0;
  mon_pos_.start(f.pos_m, f.time_us);
  mon_spool_.start(f.spool_m, f.time_us);
  mon_dp_.start(f.dp_pa, f.time_us);
  have_temp_ = false;
  lp_dp_.reset(f.dp_pa);
  lp_spool_.reset(f.spool_m);
  speed_.reset(f.pos_m, 0.0);
  dp_rate_.reset(f.dp_pa, 0.0);
  feature_.begin(0.0);
}

void PhmEngine::end_bit() noexcept {
  in_bit_ = false;
  const double bad = bit_rejected_ + bit_missing_;
  if (bad > config_.checks.bit_max_bad_share * (bad + static_cast<double>(bit_samples_)))
    run_taint_ |= kTaintBadShare;
  // With the compensation on, an uncompensated indicator is not comparable with the others.
  if (config_.temperature_exponent > 0.0 && bit_temp_n_ == 0)
    run_taint_ |= kTaintNoTemperature;
  report_.bit_taint = run_taint_;
  if (run_taint_ != 0) {
    report_.status |= kHealthBitTainted;
    ++report_.bits_tainted;
    return;
  }
  double gain = 0.0;
  if (feature_.finish(gain) != Status::kOk) {
    report_.status |= kHealthBitIncomplete;
    return;
  }
  const double temp_k = bit_temp_n_ > 0 ? bit_temp_sum_k_ / static_cast<double>(bit_temp_n_)
                                         : std::numeric_limits<double>::quiet_NaN();
  (void)process_feature(bit_usage_h_, gain, temp_k);
}

Status PhmEngine::step_feature(double usage_h, double feature, HealthReport& report,
                               double oil_temp_k) noexcept {
  if (!initialized_) return Status::kNotInitialized;
  report_.status = 0;
  report_.feature_new = false;
  report_.channels = 0;
  const Status s = process_feature(usage_h, feature, oil_temp_k);
  advance_prediction();
  report = report_;
  return s;
}

Status PhmEngine::continue_prediction(HealthReport& report) noexcept {
  if (!initialized_) return Status::kNotInitialized;
  report_.status = 0;
  report_.feature_new = false;
  report_.channels = 0;
  advance_prediction();
  report = report_;
  return Status::kOk;
}

double PhmEngine::to_indicator(double feature) const noexcept {
  if (!baseline_ready_ || !(baseline_mean_ != 0.0)) return 0.0;
  const double r = feature / baseline_mean_ - 1.0;
  switch (config_.detector.direction) {
    case detect::Direction::kRising: return r;
    case detect::Direction::kFalling: return -r;
    case detect::Direction::kTwoSided: return std::fabs(r);
  }
  return r;
}

double PhmEngine::compensation(double oil_temp_k) const noexcept {
  if (!(config_.temperature_exponent > 0.0) || !std::isfinite(oil_temp_k)) return 1.0;
  const double r = features::viscosity_ratio_to_40c(oil_temp_k, config_.viscosity);
  return std::isfinite(r) && r > 0.0 ? std::pow(r, config_.temperature_exponent) : 1.0;
}

Status PhmEngine::process_feature(double usage_h, double feature, double oil_temp_k) noexcept {
  if (!std::isfinite(feature) || !std::isfinite(usage_h)) {
    report_.status |= kHealthFeatureRejected;
    return Status::kNotFinite;
  }
  if (have_feature_time_ && !(usage_h > last_feature_usage_h_)) {
    report_.status |= kHealthFeatureTimeInvalid;
    return Status::kOutOfRange;
  }
  const detect::DetectionResult det = detector_.update(feature);
  if (det.status != Status::kOk) {
    report_.status |= kHealthFeatureRejected;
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
  }
  const double indicator =
      baseline_ready_ ? to_indicator(feature) * compensation(oil_temp_k) : 0.0;

  report_.feature_new = true;
  report_.feature = feature;
  report_.indicator = indicator;
  ++report_.feature_count;
  report_.usage_h = usage_h;
  report_.detector_state = det.state;
  report_.confidence = det.confidence;
  if (det.latched_now) {
    report_.alarm = true;
    report_.alarm_usage_h = usage_h;
  }

  Status s = Status::kOk;
  if (report_.alarm && !prognosis_active_) {
    s = start_prognosis(indicator);
  } else if (prognosis_active_ && !first_feature) {
    s = filter_.update(indicator, dt_h);
    if (s == Status::kDegenerate) report_.status |= kHealthFilterDegenerate;
    else if (s != Status::kOk) report_.status |= kHealthFilterRejected;
    if (s == Status::kOk) {
      prediction_pending_ = filter_.start_prediction(prediction_) == Status::kOk;
      report_.rul_reference_usage_h = usage_h;
    }
  }
  publish_filter();
  return s;
}

Status PhmEngine::start_prognosis(double indicator) noexcept {
  if (!(baseline_mean_ > 0.0)) return Status::kDegenerate;  // ratio indicator undefined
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
  Status s = sd > 0.0 ? prediction_.hazard.set_truncated_normal(mean, sd, lo, hi)
                      : prediction_.hazard.set_uniform(lo, hi);
  if (s != Status::kOk) return s;
  prediction_.dt = config_.prediction_dt_h;
  prediction_.horizon_steps = config_.horizon_steps;
  prediction_.summary = config_.rul_summary;

  double meas_sd = config_.measurement_sd;
  if (config_.measurement_noise == MeasurementNoise::kFromBaseline) {
    meas_sd = baseline_sd_ / baseline_mean_;
    if (!(meas_sd >= kMinMeasurementSd)) meas_sd = kMinMeasurementSd;
  }
  prognosis::GrowthModelConfig mc;
  mc.form = config_.growth_form;
  mc.x0_mean = indicator;
  mc.x0_sd = meas_sd;
  mc.a0_mean = config_.growth_rate_prior_mean;
  mc.a0_sd = config_.growth_rate_prior_sd;
  mc.x_noise_sd_per_sqrt_time = config_.indicator_noise_sd_per_sqrt_h;
  mc.a_noise_sd_per_sqrt_time = config_.growth_noise_sd_per_sqrt_h;
  mc.measurement_sd = meas_sd;
  mc.measurement_sd_relative = config_.measurement_sd_relative;
  s = model_.configure(mc);
  if (s != Status::kOk) return s;
  s = filter_.init(model_, config_.filter);
  if (s != Status::kOk) return s;
  prognosis_active_ = true;
  prediction_pending_ = filter_.start_prediction(prediction_) == Status::kOk;
  report_.rul_reference_usage_h = report_.usage_h;
  return Status::kOk;
}

void PhmEngine::advance_prediction() noexcept {
  if (!prediction_pending_) return;
  const Status s = filter_.continue_prediction(config_.prediction_budget);
  if (s == Status::kBudgetExhausted) {
    report_.status |= kHealthPredictionPending;
    return;
  }
  prediction_pending_ = false;
  if (s != Status::kOk) return;
  const prognosis::RulSummary& r = filter_.rul();
  report_.rul_valid = true;
  report_.rul_mean_h = r.mean_s;
  report_.rul_median_h = r.median_s;
  report_.rul_lower_h = r.interval_lower_s;
  report_.rul_upper_h = r.interval_upper_s;
  // Normalised by the total mass: a sum of normalised weights can round 1-3 ulp above 1 (found
  // by the engine fuzzer with 32 particles); beyond / (within + beyond) cannot exceed 1 under
  // IEEE rounding (the rounded sum of non-negative terms is at least each term).
  const double total = r.mass_within_horizon + r.mass_beyond_horizon;
  report_.rul_beyond_horizon = total > 0.0 ? r.mass_beyond_horizon / total : 0.0;
}

void PhmEngine::publish_filter() noexcept {
  report_.prognosis_active = prognosis_active_;
  if (!prognosis_active_) return;
  const double m = filter_.mean(prognosis::GrowthModel::kX);
  const double sd = std::sqrt(filter_.variance(prognosis::GrowthModel::kX));
  report_.fault_mean = m;
  report_.fault_lower = m - kZ90 * sd;
  report_.fault_upper = m + kZ90 * sd;
  report_.growth_rate_mean = filter_.mean(prognosis::GrowthModel::kA);
}

}  // namespace ehsa::engine
