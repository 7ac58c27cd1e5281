#pragma once
// PhmEngine: the onboard PHM chain for one monitored fault (ARCHITECTURE.md, data flow):
//   SensorFrame -> conditioning (low-pass, derivative) -> BIT feature -> detector
//   -> (after detection) particle filter -> RUL prediction, split across steps.
// init(config) may be called at any time (it is the only place that changes sizes); step()
// and step_feature() never allocate, throw, log or read a clock. The object is large (the
// particle filter's buffers are members): give it static storage or allocate it at start-up.
//
// Fault indicator. The filter and the hazard zone work on a dimensionless indicator that is 0
// at the healthy baseline and grows with the fault:
//   rising feature:  indicator = feature / baseline_mean - 1
//   falling feature: indicator = 1 - feature / baseline_mean
// The failure threshold is configured in feature units (the only prior knowledge, seed 000
// sec. 1) and mapped to the indicator when the baseline completes.
#include <cstdint>
#include <limits>

#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/detect/detector.hpp"
#include "ehsa/engine/capacity.hpp"
#include "ehsa/engine/frame_monitor.hpp"
#include "ehsa/engine/health_report.hpp"
#include "ehsa/features/pressure_gain.hpp"
#include "ehsa/features/viscosity.hpp"
#include "ehsa/prognosis/growth_model.hpp"
#include "ehsa/prognosis/particle_filter.hpp"
#include "ehsa/signal/derivative.hpp"
#include "ehsa/signal/low_pass.hpp"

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
  kFixed = 1,         ///< EngineConfig::measurement_sd (indicator units)
};

struct EngineConfig {
  // Conditioning (per sample).
  double sample_hz = 1000.0;          ///< frame rate (Hz)
  double conditioning_cutoff_hz = 5.0;  ///< 2nd-order low-pass on dP and spool (Hz)
  double speed_bandwidth_hz = 5.0;    ///< rod-speed and dP-rate derivative bandwidth (Hz)
  double bit_settle_s = 0.2;          ///< samples ignored at the start of a BIT run (s)
  double max_time_gap_factor = 3.0;   ///< dt above this many sample periods flags a gap
  FrameChecks checks{};               ///< input plausibility checks (frame_monitor.hpp)
  features::PressureGainConfig feature{};

  // Temperature compensation of the fault indicator (prognosis): indicator * (nu40/nu(T))^p,
  // T the mean oil temperature of the BIT run (or the one given to step_feature()). The leak
  // term of the BIT feature is read through the valve's near-null flow gain, which is
  // viscosity-dependent there; p is identified on the model (campaign's threshold sweep).
  // 0 = off. The detector sees the raw feature (its healthy level barely depends on T).
  double temperature_exponent = 0.0;  ///< p (>= 0, <= 3)
  features::VogelFit viscosity{};     ///< oil viscosity law for nu(T)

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
  prognosis::FilterConfig filter{1000, prognosis::ResamplingScheme::kSystematic,
                                 prognosis::ResamplingPolicy::kWhenEssBelow, 0.5, 1, {}};
  double prediction_dt_h = 10.0;      ///< prediction step (h)
  std::uint32_t horizon_steps = 500;  ///< prediction horizon in steps (<= kMaxHorizonSteps)
  std::uint32_t prediction_budget = 50000;  ///< particle-steps per step() call (> 0)
  prognosis::RulSummaryConfig rul_summary{0.05, 0.95, 100.0, 50};
};

// A default configuration for the reference EHSA's pressure-gain feature.
EngineConfig default_engine_config() noexcept;

class PhmEngine {
 public:
  using Filter = prognosis::ParticleFilter<prognosis::GrowthModel, kMaxParticles,
                                           kMaxHorizonSteps>;

  // Validates everything; on failure the engine keeps its previous configuration and state
  // (an engine never initialised stays uninitialised).
  core::Status init(const EngineConfig& config) noexcept;

  // One sensor frame: conditioning, BIT feature accumulation; at the end of a BIT run the
  // feature goes to detection and prognosis; a pending prediction advances by the budget.
  // Bad frames are dropped and flagged in report.status (health_report.hpp); they change no
  // conditioning, feature, detector or filter state, only counters and the checks' memory
  // (identical-run lengths, consecutive-jump counts). Returns kInvalidArgument (validity bit
  // clear, stuck channel), kNotFinite, kOutOfRange (time backwards, usage, range, jump) for a
  // dropped frame. A BIT run that lost its credibility (re-anchored channel, stuck channel,
  // time gap, too many dropped or missing samples, see FrameChecks) is tainted: it yields no
  // feature (kHealthBitTainted); the next clean run works normally.
  core::Status step(const core::SensorFrame& frame, HealthReport& report) noexcept;

  // A feature computed elsewhere (another extractor, a replay), at usage time usage_h.
  // oil_temp_k: for the temperature compensation (NaN: none applied to this feature).
  core::Status step_feature(double usage_h, double feature, HealthReport& report,
                            double oil_temp_k = std::numeric_limits<double>::quiet_NaN()) noexcept;

  // Advances a pending prediction without new data (e.g. in idle cycles).
  core::Status continue_prediction(HealthReport& report) noexcept;

  bool initialized() const noexcept { return initialized_; }
  const EngineConfig& config() const noexcept { return config_; }
  const HealthReport& last_report() const noexcept { return report_; }
  const Filter& filter() const noexcept { return filter_; }
  const detect::Detector& detector() const noexcept { return detector_; }

 private:
  core::Status check(const EngineConfig& c) const noexcept;
  void reset_state() noexcept;
  core::Status screen(const core::SensorFrame& f, std::uint32_t& bits, std::uint32_t& channels,
                      bool& reanchored) noexcept;
  core::Status judge_channels(const core::SensorFrame& f, std::uint32_t& bits,
                              std::uint32_t& channels, bool& reanchored) noexcept;
  void count_rejection(std::uint32_t bits) noexcept;
  void add_temperature(const core::SensorFrame& f, std::uint32_t& bits,
                       std::uint32_t& channels) noexcept;
  void begin_bit(const core::SensorFrame& f) noexcept;
  void end_bit() noexcept;
  core::Status process_feature(double usage_h, double feature, double oil_temp_k) noexcept;
  double compensation(double oil_temp_k) const noexcept;
  core::Status start_prognosis(double indicator) noexcept;
  double to_indicator(double feature) const noexcept;
  void advance_prediction() noexcept;
  void publish_filter() noexcept;

  EngineConfig config_{};
  bool initialized_ = false;

  signal::LowPass2 lp_dp_{};
  signal::LowPass2 lp_spool_{};
  signal::Derivative speed_{};
  signal::Derivative dp_rate_{};
  features::PressureGainFeature feature_{};
  detect::Detector detector_{};
  prognosis::GrowthModel model_{};
  Filter filter_{};
  prognosis::PredictionConfig prediction_{};

  HealthReport report_{};
  std::uint64_t last_time_us_ = 0;
  std::uint64_t delivered_us_ = 0;     ///< latest frame since then, dropped ones too (us)
  bool have_time_ = false;
  double last_usage_h_ = 0.0;          ///< usage of the last accepted frame (h)
  bool have_usage_ = false;
  std::uint32_t usage_rejections_ = 0; ///< consecutive frames dropped for decreasing usage
  ChannelMonitor mon_pos_{};
  ChannelMonitor mon_spool_{};
  ChannelMonitor mon_dp_{};
  ChannelMonitor mon_temp_{};
  bool have_temp_ = false;             ///< mon_temp_ has a reference in this run
  double bit_rejected_ = 0.0;          ///< frames of the run in progress: dropped (used ones:
                                       ///< bit_samples_),
  double bit_missing_ = 0.0;           ///< missing (from the time stamps)
  std::uint32_t run_taint_ = 0;        ///< BitTaint causes of the run in progress
  bool in_bit_ = false;
  std::uint16_t bit_id_ = 0;
  std::uint32_t bit_samples_ = 0;      ///< frames of the run in progress used
  std::uint32_t settle_samples_ = 0;
  double bit_usage_h_ = 0.0;
  double bit_temp_sum_k_ = 0.0;
  std::uint32_t bit_temp_n_ = 0;
  double last_feature_usage_h_ = 0.0;
  bool have_feature_time_ = false;
  double baseline_mean_ = 0.0;
  double baseline_sd_ = 0.0;
  bool baseline_ready_ = false;
  bool prognosis_active_ = false;
  bool prediction_pending_ = false;
};

}  // namespace ehsa::engine
