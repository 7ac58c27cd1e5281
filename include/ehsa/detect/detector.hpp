#pragma once
// Data-driven fault detector of seed 001 section 6.1 (the same idea as seed 000): the first N
// feature values form the healthy baseline; the threshold covers the quantile q of the baseline
// distribution; the alarm is raised when the recent values differ from the baseline at a
// confidence >= the configured level.
//
// The statistic (PHM.md "Detection"): over the last M values count the exceedances k of the
// threshold. Under the baseline each value exceeds with probability p0 = 1 - q, so K ~
// Binomial(M, p0), and the confidence that the recent distribution has moved in the fault's
// direction is the one-sided binomial tail P(K < k | M, p0). The alarm condition is
// confidence >= confidence_level; the alarm latches once the condition held in persistence_k
// of the last persistence_n updates, and stays latched until reset_alarm() or reset().
//
// The window holds the last M feature values whatever the phase: when the baseline completes,
// its newest min(M, N) values seed the window (their exceedances counted against the new
// threshold), so monitoring starts with a full window instead of testing on 1, 2, 3... values
// where a single exceedance would already reach 95 %. While the window is not full (M > N) the
// confidence is still reported, computed over the values present, but the alarm condition is not
// evaluated.
//
// Optional CUSUM (cusum_enabled, default off: the exceedance test alone, bit for bit as before).
// Page's one-sided cumulative sum on the value standardised by the baseline,
// z = (x - mean) / sd in the fault's direction (sign flipped when falling):
//   S_n = clamp(S_{n-1} + z_n - k, 0, kCusumCap h),  S_0 = 0 (also after reset_alarm()),
// with the reference value k (cusum_drift, baseline sd; k = delta / 2 is optimal for a mean
// shift of delta sd) and the decision interval h (cusum_threshold, baseline sd). Two-sided
// runs one sum per direction and reports the larger. The CUSUM condition S_n >= h joins the
// exceedance condition by OR before the persistence filter. It reacts to a step faster than the
// windowed count at the same false-alarm rate (tests/detect: CusumDetectsAStep...), because it
// accumulates the whole shift of every value, not only whether the value crossed the threshold.
// A baseline with sd 0 standardises by the smallest positive double: z is then finite or
// +/-inf, never NaN, and the clamp keeps S finite.
//
// Fixed size, no allocation after construction, no exceptions. update() costs O(1) with a full
// window (a table of P(K < k | M, p0) for k = 0..M is built by configure()); the update that
// completes the baseline sorts it (O(N log N), N <= kMaxBaseline).
#include <array>
#include <cstddef>
#include <cstdint>

#include "ehsa/core/ring_buffer.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/detect/capacity.hpp"
#include "ehsa/signal/running_stats.hpp"

namespace ehsa::detect {

enum class ThresholdMethod : std::uint8_t {
  kEmpiricalQuantile = 0,  ///< type-6 sample quantile of the baseline (distribution-free)
  kNormalFit = 1,          ///< mean + Phi^-1(q) sd of a normal fitted to the baseline
};

// How the feature moves with the fault.
enum class Direction : std::uint8_t {
  kRising = 0,    ///< exceedance: value > q-quantile (e.g. filter clogging F_fo1 rises)
  kFalling = 1,   ///< exceedance: value < (1 - q)-quantile (e.g. pressure gain falls with leak)
  kTwoSided = 2,  ///< outside the central q interval [(1-q)/2, (1+q)/2]
};

enum class DetectorState : std::uint8_t {
  kUnconfigured = 0,
  kCollectingBaseline = 1,
  kMonitoring = 2,
  kAlarm = 3,  ///< latched
};

struct DetectorConfig {
  std::size_t baseline_count = 100;  ///< N, seed 001 section 6.1; 2 <= N <= kMaxBaseline
  double threshold_quantile = 0.95;  ///< q in (0, 1): threshold covers q of the baseline
  ThresholdMethod threshold_method = ThresholdMethod::kEmpiricalQuantile;
  // M = 20: with p0 = 0.05 the test alarms at k* = 4 exceedances, a healthy false-alarm
  // probability of 1.6 % per update (well under the 5 % the level allows: the binomial is
  // discrete), an abrupt large fault is confirmed after 4 features, and a 1-sd mean shift is
  // caught by one full window with probability 0.80 (2 sd: 1.00). M = 10 gives 0.50 at 1 sd;
  // M = 40 gives 0.99 but doubles the delay and raises the false-alarm rate to 4.8 %.
  std::size_t window = 20;         ///< M, 1 <= M <= kMaxWindow
  double confidence_level = 0.95;  ///< alarm when P(K < k | M, p0) >= this; in (0, 1)
  Direction direction = Direction::kRising;
  std::size_t persistence_k = 1;  ///< the condition must hold in k of the last n updates
  std::size_t persistence_n = 1;  ///< 1 <= k <= n <= kMaxPersistence
  // Repeatability floor of the baseline's spread, relative to its mean (>= 0, < 1; 0: off).
  // A baseline flown in one flight sees one temperature, one vibration level and one segment,
  // not the feature's spread between flights; the threshold then lies at least as far out as
  // mean + Phi^-1(q) * min_relative_sd * |mean| (falling: mean - ...). Set it from the
  // feature's between-flight scatter on healthy histories.
  double min_relative_sd = 0.0;
  // CUSUM beside the exceedance test (see the header comment); off by default.
  bool cusum_enabled = false;
  double cusum_drift = 0.5;      ///< k, reference value (baseline sd); finite, >= 0
  double cusum_threshold = 5.0;  ///< h, decision interval (baseline sd); (0, kMaxCusumThreshold]
};

// The CUSUM statistic is clamped to this multiple of h (keeps it finite; recovery after a
// long excursion takes at most kCusumCap h / k healthy updates).
constexpr double kCusumCap = 4.0;
// Largest accepted decision interval h (baseline sd): keeps kCusumCap h finite.
constexpr double kMaxCusumThreshold = 1e6;

// Result of one update. Plain data; every field is meaningful on every call.
struct DetectionResult {
  DetectorState state = DetectorState::kUnconfigured;
  double confidence = 0.0;          ///< P(K < k | window, p0); 0 while collecting the baseline
  double threshold = 0.0;           ///< the threshold in the fault's direction (0 until ready)
  double threshold_low = 0.0;       ///< exceedance if value < this (-inf when rising only)
  double threshold_high = 0.0;      ///< exceedance if value > this (+inf when falling only)
  std::size_t exceedances = 0;      ///< k: exceedances among the values in the window
  std::size_t window_fill = 0;      ///< values in the window (M once full)
  double baseline_mean = 0.0;       ///< running while collecting, final afterwards
  double baseline_sd = 0.0;         ///< sample sd (n - 1), as baseline_mean
  std::uint64_t sample_index = 0;   ///< 0-based index of this value among accepted values
  std::uint64_t rejected = 0;       ///< non-finite inputs refused so far
  bool alarm_condition = false;     ///< exceedance OR CUSUM condition on this update
  bool exceedance_condition = false;  ///< confidence >= level on this update (full window)
  bool cusum_condition = false;     ///< cusum >= cusum_threshold (false when CUSUM off)
  double cusum = 0.0;               ///< CUSUM statistic S_n (baseline sd; 0 when off)
  bool latched_now = false;         ///< the alarm latched on this update
  core::Status status = core::Status::kNotInitialized;
};

class Detector {
 public:
  // Validates and applies a configuration, then starts collecting a new baseline.
  // kCapacityExceeded: baseline_count > kMaxBaseline, window > kMaxWindow or
  //   persistence_n > kMaxPersistence.
  // kInvalidArgument: baseline_count < 2, window 0, q or level not in (0, 1) or not finite,
  //   persistence k = 0 or k > n, an empirical threshold whose quantile lies outside the
  //   baseline's order statistics ((N + 1) q_tail outside [1, N], e.g. q = 0.999 with N = 100,
  //   where the threshold would be the maximum and p0 would be wrong), or a configuration
  //   that could never alarm (P(K < M | M, p0) < level), cusum_drift negative or not finite,
  //   cusum_threshold not in (0, kMaxCusumThreshold] (checked also when the CUSUM is off).
  // On failure the detector keeps its previous configuration and state.
  core::Status configure(const DetectorConfig& config) noexcept;
  // The checks of configure() alone: the same status, nothing changes.
  static core::Status validate(const DetectorConfig& config) noexcept;

  // One feature value. Non-finite: refused (status kNotFinite), counted, state unchanged.
  // Before a successful configure(): status kNotInitialized.
  DetectionResult update(double value) noexcept;

  // Clears the latch and the recent window (values, persistence) but keeps the baseline.
  void reset_alarm() noexcept;
  // Forgets everything but the configuration: collects a new baseline.
  void reset() noexcept;

  // Thresholds once the baseline is complete; kNotReady before (kNotInitialized unconfigured).
  core::Status threshold(double& low, double& high) const noexcept;
  // Confidence P(K < k | fill, p0) the detector would report for k exceedances among `fill`.
  double confidence_for(std::size_t exceedances, std::size_t fill) const noexcept;
  // k*: smallest exceedance count that reaches the confidence level with a full window.
  std::size_t alarm_exceedances() const noexcept { return k_star_; }

  DetectorState state() const noexcept { return state_; }
  const DetectorConfig& config() const noexcept { return config_; }
  double p0() const noexcept { return p0_; }
  std::uint64_t accepted() const noexcept { return accepted_; }
  std::uint64_t rejected() const noexcept { return rejected_; }

 private:
  void finish_baseline() noexcept;
  bool exceeds(double value) const noexcept;
  void push_exceedance(bool e) noexcept;
  bool update_cusum(double value) noexcept;  // the CUSUM condition after this value
  DetectionResult make_result(core::Status s) const noexcept;

  DetectorConfig config_{};
  DetectorState state_ = DetectorState::kUnconfigured;
  double p0_ = 0.05;
  double q_low_ = 0.0;   // quantile of the low threshold (0 if unused)
  double q_high_ = 1.0;  // quantile of the high threshold (1 if unused)
  std::size_t k_star_ = 0;
  // confidence_table_[k] = P(K < k | M, p0) for the full window, k = 0..M.
  std::array<double, kMaxWindow + 1> confidence_table_{};

  std::array<double, kMaxBaseline> baseline_{};  // in arrival order
  std::array<double, kMaxBaseline> sorted_{};
  signal::RunningStats baseline_stats_{};
  double threshold_low_ = 0.0;
  double threshold_high_ = 0.0;
  double confidence_ = 0.0;
  bool condition_ = false;
  bool exceedance_condition_ = false;
  bool cusum_condition_ = false;
  double cusum_high_ = 0.0;  // S of the rising side (baseline sd)
  double cusum_low_ = 0.0;   // S of the falling side (baseline sd)
  double cusum_scale_ = 1.0;  // baseline sd (or the smallest positive double if 0)

  core::RingBuffer<std::uint8_t, kMaxWindow> window_{};
  std::size_t exceedances_ = 0;
  core::RingBuffer<std::uint8_t, kMaxPersistence> persistence_{};
  std::size_t persistence_hits_ = 0;

  std::uint64_t accepted_ = 0;
  std::uint64_t rejected_ = 0;
};

}  // namespace ehsa::detect
