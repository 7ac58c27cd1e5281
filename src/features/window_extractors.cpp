#include "ehsa/features/window_extractors.hpp"

#include <cmath>

namespace ehsa::features {

using core::Status;

using detail::channel_ok;
using detail::settle_count;
using detail::settle_ok;

Status PressureGainExtractor::configure(const PressureGainExtractorConfig& config,
                                        double sample_hz) noexcept {
  if (!(std::isfinite(sample_hz) && sample_hz > 0.0)) return Status::kInvalidArgument;
  if (!channel_ok(config.pos_channel) || !channel_ok(config.spool_channel) ||
      !channel_ok(config.dp_channel) || !settle_ok(config.settle_s))
    return Status::kInvalidArgument;
  if (!(std::isfinite(config.zero_min_speed_m_s) && config.zero_min_speed_m_s > 0.0) ||
      config.zero_min_samples == 0)
    return Status::kInvalidArgument;
  Status s = signal::validate_cutoff(config.cutoff_hz, sample_hz);
  if (s != Status::kOk) return s;
  s = signal::validate_cutoff(config.speed_bandwidth_hz, sample_hz);
  if (s != Status::kOk) return s;
  PressureGainFeature probe;
  s = probe.configure(config.gain);
  if (s != Status::kOk) return s;
  // Validated above: these cannot fail.
  (void)lp_dp_.configure(config.cutoff_hz, sample_hz);
  (void)lp_spool_.configure(config.cutoff_hz, sample_hz);
  (void)speed_.configure(config.speed_bandwidth_hz, sample_hz);
  (void)dp_rate_.configure(config.speed_bandwidth_hz, sample_hz);
  (void)gain_.configure(config.gain);
  config_ = config;
  settle_samples_ = settle_count(config.settle_s, sample_hz);
  samples_ = 0;
  return Status::kOk;
}

void PressureGainExtractor::begin(const core::SensorFrame& first) noexcept {
  const double dp = first.value[config_.dp_channel];
  const double spool = first.value[config_.spool_channel];
  samples_ = 0;
  lp_dp_.reset(dp);
  lp_spool_.reset(spool);
  speed_.reset(first.value[config_.pos_channel], 0.0);
  dp_rate_.reset(dp, 0.0);
  gain_.begin(0.0);
  zero_sum_out_ = 0.0;
  zero_sum_in_ = 0.0;
  zero_n_out_ = 0;
  zero_n_in_ = 0;
}

FeatureResult PressureGainExtractor::finish() const noexcept {
  FeatureResult r;
  if (!gain_.configured()) return r;
  if (zero_n_out_ >= config_.zero_min_samples && zero_n_in_ >= config_.zero_min_samples) {
    r.dp_zero_valid = true;
    r.dp_zero_pa = 0.5 * (zero_sum_out_ / static_cast<double>(zero_n_out_) +
                          zero_sum_in_ / static_cast<double>(zero_n_in_));
  }
  if (gain_.finish(r.value) == Status::kOk) {
    r.status = Status::kOk;
    r.reason = NoFeature::kNone;
    return r;
  }
  r.reason = gain_.accepted() < config_.gain.min_samples ? NoFeature::kTooFewSamples
                                                           : NoFeature::kTooLittleSpread;
  return r;
}

Status ChannelMeanExtractor::configure(const ChannelMeanConfig& config,
                                       double sample_hz) noexcept {
  if (!(std::isfinite(sample_hz) && sample_hz > 0.0) || !channel_ok(config.channel) ||
      !settle_ok(config.settle_s) || config.min_samples == 0)
    return Status::kInvalidArgument;
  config_ = config;
  settle_samples_ = settle_count(config.settle_s, sample_hz);
  samples_ = used_ = 0;
  sum_ = 0.0;
  return Status::kOk;
}

void ChannelMeanExtractor::begin(const core::SensorFrame&) noexcept {
  samples_ = used_ = 0;
  sum_ = 0.0;
}

void ChannelMeanExtractor::add(const core::SensorFrame& frame) noexcept {
  if (++samples_ <= settle_samples_) return;
  sum_ += frame.value[config_.channel];
  ++used_;
}

FeatureResult ChannelMeanExtractor::finish() const noexcept {
  return mean_feature(sum_, used_, config_.min_samples);
}

}  // namespace ehsa::features
