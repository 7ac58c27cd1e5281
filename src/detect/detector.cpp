#include "ehsa/detect/detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ehsa/detect/statistics.hpp"

namespace ehsa::detect {

using core::Status;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

bool in_open_unit(double x) noexcept { return std::isfinite(x) && x > 0.0 && x < 1.0; }
}  // namespace

namespace {
// The checks of configure(); on kOk the quantiles and the exceedance probability.
Status check_config(const DetectorConfig& c, double& q_low, double& q_high,
                    double& p0) noexcept {
  if (c.baseline_count > kMaxBaseline || c.window > kMaxWindow ||
      c.persistence_n > kMaxPersistence) {
    return Status::kCapacityExceeded;
  }
  if (c.baseline_count < 2 || c.window == 0) return Status::kInvalidArgument;
  if (!in_open_unit(c.threshold_quantile) || !in_open_unit(c.confidence_level)) {
    return Status::kInvalidArgument;
  }
  if (c.persistence_k == 0 || c.persistence_k > c.persistence_n) return Status::kInvalidArgument;
  if (c.direction != Direction::kRising && c.direction != Direction::kFalling &&
      c.direction != Direction::kTwoSided) {
    return Status::kInvalidArgument;
  }
  if (!std::isfinite(c.cusum_drift) || c.cusum_drift < 0.0 ||
      !std::isfinite(c.cusum_threshold) || c.cusum_threshold <= 0.0 || c.cusum_threshold > kMaxCusumThreshold) {
    return Status::kInvalidArgument;
  }
  if (c.threshold_method != ThresholdMethod::kEmpiricalQuantile &&
      c.threshold_method != ThresholdMethod::kNormalFit) {
    return Status::kInvalidArgument;
  }
  if (!(std::isfinite(c.min_relative_sd) && c.min_relative_sd >= 0.0 && c.min_relative_sd < 1.0))
    return Status::kInvalidArgument;

  const double q = c.threshold_quantile;
  q_low = 0.0;
  q_high = 1.0;
  switch (c.direction) {
    case Direction::kRising: q_high = q; break;
    case Direction::kFalling: q_low = 1.0 - q; break;
    case Direction::kTwoSided:
      q_low = 0.5 * (1.0 - q);
      q_high = 0.5 * (1.0 + q);
      break;
  }
  if (c.threshold_method == ThresholdMethod::kEmpiricalQuantile) {
    // The type-6 rank (N + 1) q must fall between the first and the last order statistic;
    // otherwise the threshold clamps to the extreme and the exceedance probability is
    // 1 / (N + 1), not p0.
    const double n1 = static_cast<double>(c.baseline_count + 1);
    const double n = static_cast<double>(c.baseline_count);
    if (q_low > 0.0 && n1 * q_low < 1.0) return Status::kInvalidArgument;
    if (q_high < 1.0 && n1 * q_high > n) return Status::kInvalidArgument;
  }

  p0 = 1.0 - q;
  const long m = static_cast<long>(c.window);
  // Confidence of k exceedances among M is P(K <= k - 1). Reject a level no count can reach.
  if (binomial_cdf(m - 1, m, p0) < c.confidence_level) return Status::kInvalidArgument;
  return Status::kOk;
}
}  // namespace

Status Detector::validate(const DetectorConfig& c) noexcept {
  double q_low = 0.0, q_high = 1.0, p0 = 0.0;
  return check_config(c, q_low, q_high, p0);
}

Status Detector::configure(const DetectorConfig& c) noexcept {
  double q_low = 0.0, q_high = 1.0, p0 = 0.0;
  const Status s = check_config(c, q_low, q_high, p0);
  if (s != Status::kOk) return s;
  const long m = static_cast<long>(c.window);
  config_ = c;
  p0_ = p0;
  q_low_ = q_low;
  q_high_ = q_high;
  k_star_ = c.window + 1;
  for (std::size_t k = 0; k <= c.window; ++k) {
    confidence_table_[k] = k == 0 ? 0.0 : binomial_cdf(static_cast<long>(k) - 1, m, p0);
    if (k_star_ > c.window && confidence_table_[k] >= c.confidence_level) k_star_ = k;
  }
  reset();
  return Status::kOk;
}

void Detector::reset() noexcept {
  if (k_star_ == 0) return;  // never configured: k* >= 1 after any successful configure()
  state_ = DetectorState::kCollectingBaseline;
  baseline_stats_.reset();
  threshold_low_ = 0.0;
  threshold_high_ = 0.0;
  accepted_ = 0;
  rejected_ = 0;
  reset_alarm();
  state_ = DetectorState::kCollectingBaseline;
}

void Detector::reset_alarm() noexcept {
  window_.clear();
  exceedances_ = 0;
  persistence_.clear();
  persistence_hits_ = 0;
  confidence_ = 0.0;
  condition_ = false;
  exceedance_condition_ = false;
  cusum_condition_ = false;
  cusum_high_ = 0.0;
  cusum_low_ = 0.0;
  if (state_ == DetectorState::kAlarm) state_ = DetectorState::kMonitoring;
}

bool Detector::exceeds(double value) const noexcept {
  return value > threshold_high_ || value < threshold_low_;
}

void Detector::push_exceedance(bool e) noexcept {
  // The ring keeps up to kMaxWindow flags; the window is the newest M of them.
  if (window_.size() >= config_.window) exceedances_ -= window_[window_.size() - config_.window];
  window_.push(e ? 1 : 0);
  exceedances_ += e ? 1 : 0;
}

double Detector::confidence_for(std::size_t exceedances, std::size_t fill) const noexcept {
  if (fill == 0 || exceedances == 0) return 0.0;
  if (fill == config_.window && exceedances <= fill) return confidence_table_[exceedances];
  return binomial_cdf(static_cast<long>(exceedances) - 1, static_cast<long>(fill), p0_);
}

void Detector::finish_baseline() noexcept {
  const std::size_t n = config_.baseline_count;
  std::copy(baseline_.begin(), baseline_.begin() + static_cast<std::ptrdiff_t>(n),
            sorted_.begin());
  std::sort(sorted_.begin(), sorted_.begin() + static_cast<std::ptrdiff_t>(n));
  const bool empirical = config_.threshold_method == ThresholdMethod::kEmpiricalQuantile;
  const double mean = baseline_stats_.mean();
  const double sd = baseline_stats_.stddev();
  threshold_low_ = -kInf;
  threshold_high_ = kInf;
  if (q_low_ > 0.0) {
    threshold_low_ = empirical ? empirical_quantile_sorted(sorted_.data(), n, q_low_)
                               : mean + normal_quantile(q_low_) * sd;
  }
  if (q_high_ < 1.0) {
    threshold_high_ = empirical ? empirical_quantile_sorted(sorted_.data(), n, q_high_)
                                : mean + normal_quantile(q_high_) * sd;
  }
  // The repeatability floor: the thresholds lie at least as far out as a normal of sd
  // min_relative_sd |mean| puts them (0: off, the thresholds above unchanged).
  if (config_.min_relative_sd > 0.0) {
    const double floor_sd = config_.min_relative_sd * std::fabs(mean);
    if (q_low_ > 0.0) threshold_low_ = std::min(threshold_low_, mean + normal_quantile(q_low_) * floor_sd);
    if (q_high_ < 1.0) threshold_high_ = std::max(threshold_high_, mean + normal_quantile(q_high_) * floor_sd);
  }
  cusum_scale_ = sd > 0.0 ? sd : std::numeric_limits<double>::denorm_min();
  state_ = DetectorState::kMonitoring;
  // Seed the window with the newest baseline values (see the header): they are healthy by
  // definition, so monitoring starts from a full window.
  const std::size_t seed = std::min(n, config_.window);
  for (std::size_t i = n - seed; i < n; ++i) push_exceedance(exceeds(baseline_[i]));
}

bool Detector::update_cusum(double value) noexcept {
  // value and the baseline mean are finite, the scale positive: z is finite or +/-inf, and
  // S + z - k is never inf - inf because S is finite.
  const double z = (value - baseline_stats_.mean()) / cusum_scale_;
  const double cap = kCusumCap * config_.cusum_threshold;
  const auto step = [&](double s, double zz) noexcept {
    return std::min(cap, std::max(0.0, s + zz - config_.cusum_drift));
  };
  if (config_.direction != Direction::kFalling) cusum_high_ = step(cusum_high_, z);
  if (config_.direction != Direction::kRising) cusum_low_ = step(cusum_low_, -z);
  return std::max(cusum_high_, cusum_low_) >= config_.cusum_threshold;
}

DetectionResult Detector::update(double value) noexcept {
  if (state_ == DetectorState::kUnconfigured) return make_result(Status::kNotInitialized);
  if (!std::isfinite(value)) {
    ++rejected_;
    return make_result(Status::kNotFinite);
  }
  DetectionResult r;
  const std::uint64_t index = accepted_++;
  bool latched_now = false;
  if (state_ == DetectorState::kCollectingBaseline) {
    baseline_[static_cast<std::size_t>(index)] = value;
    (void)baseline_stats_.update(value);  // finite: cannot be refused
    if (baseline_stats_.count() == config_.baseline_count) finish_baseline();
    // A baseline value is compared with nothing: confidence 0 by contract, also on the update
    // that completes the baseline (the seeded window is first tested by the next value).
    confidence_ = 0.0;
    condition_ = false;
    exceedance_condition_ = false;
    cusum_condition_ = false;
  } else {
    push_exceedance(exceeds(value));
    const std::size_t fill = window_.size() < config_.window ? window_.size() : config_.window;
    confidence_ = confidence_for(exceedances_, fill);
    exceedance_condition_ = fill == config_.window && confidence_ >= config_.confidence_level;
    cusum_condition_ = config_.cusum_enabled && update_cusum(value);
    condition_ = exceedance_condition_ || cusum_condition_;
    if (persistence_.size() >= config_.persistence_n) {
      persistence_hits_ -= persistence_[persistence_.size() - config_.persistence_n];
    }
    persistence_.push(condition_ ? 1 : 0);
    persistence_hits_ += condition_ ? 1 : 0;
    if (state_ == DetectorState::kMonitoring && persistence_hits_ >= config_.persistence_k) {
      state_ = DetectorState::kAlarm;
      latched_now = true;
    }
  }
  r = make_result(Status::kOk);
  r.sample_index = index;
  r.latched_now = latched_now;
  return r;
}

DetectionResult Detector::make_result(Status s) const noexcept {
  DetectionResult r;
  r.status = s;
  r.state = state_;
  r.sample_index = accepted_;  // refused values report the index they would have taken
  r.rejected = rejected_;
  if (state_ == DetectorState::kUnconfigured) return r;
  r.confidence = confidence_;
  r.baseline_mean = baseline_stats_.mean();
  r.baseline_sd = baseline_stats_.stddev();
  if (state_ != DetectorState::kCollectingBaseline) {
    r.threshold_low = threshold_low_;
    r.threshold_high = threshold_high_;
    r.threshold = config_.direction == Direction::kFalling ? threshold_low_ : threshold_high_;
    r.exceedances = exceedances_;
    r.window_fill = window_.size() < config_.window ? window_.size() : config_.window;
    r.alarm_condition = condition_;
    r.exceedance_condition = exceedance_condition_;
    r.cusum_condition = cusum_condition_;
    r.cusum = std::max(cusum_high_, cusum_low_);
  }
  return r;
}

Status Detector::threshold(double& low, double& high) const noexcept {
  if (state_ == DetectorState::kUnconfigured) return Status::kNotInitialized;
  if (state_ == DetectorState::kCollectingBaseline) return Status::kNotReady;
  low = threshold_low_;
  high = threshold_high_;
  return Status::kOk;
}

}  // namespace ehsa::detect
