#pragma once
// The engine's closed set of feature extractors (features/extractor.hpp says why a closed set):
// one slot per chain, dispatched by FeatureKind. The extractors are small (a few hundred
// bytes), so the slot holds each of them instead of a union.
#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/features/extractor.hpp"
#include "ehsa/features/filter_resistance.hpp"
#include "ehsa/features/window_extractors.hpp"

namespace ehsa::engine {

class FeatureSlot {
 public:
  core::Status configure(features::FeatureKind kind,
                         const features::PressureGainExtractorConfig& pressure_gain,
                         const features::ChannelMeanConfig& channel_mean,
                         const features::FilterResistanceConfig& filter_resistance,
                         double sample_hz) noexcept {
    switch (kind) {
      case features::FeatureKind::kPressureGain: {
        const core::Status s = pressure_gain_.configure(pressure_gain, sample_hz);
        if (s == core::Status::kOk) kind_ = kind;
        return s;
      }
      case features::FeatureKind::kChannelMean: {
        const core::Status s = channel_mean_.configure(channel_mean, sample_hz);
        if (s == core::Status::kOk) kind_ = kind;
        return s;
      }
      case features::FeatureKind::kFilterResistance: {
        const core::Status s = filter_resistance_.configure(filter_resistance, sample_hz);
        if (s == core::Status::kOk) kind_ = kind;
        return s;
      }
    }
    return core::Status::kInvalidArgument;
  }
  void begin(const core::SensorFrame& first) noexcept {
    switch (kind_) {
      case features::FeatureKind::kPressureGain: pressure_gain_.begin(first); return;
      case features::FeatureKind::kChannelMean: channel_mean_.begin(first); return;
      case features::FeatureKind::kFilterResistance: filter_resistance_.begin(first); return;
    }
  }
  void add(const core::SensorFrame& f) noexcept {
    switch (kind_) {
      case features::FeatureKind::kPressureGain: pressure_gain_.add(f); return;
      case features::FeatureKind::kChannelMean: channel_mean_.add(f); return;
      case features::FeatureKind::kFilterResistance: filter_resistance_.add(f); return;
    }
  }
  features::FeatureResult finish() const noexcept {
    switch (kind_) {
      case features::FeatureKind::kPressureGain: return pressure_gain_.finish();
      case features::FeatureKind::kChannelMean: return channel_mean_.finish();
      case features::FeatureKind::kFilterResistance: return filter_resistance_.finish();
    }
    return features::FeatureResult{};
  }
  features::FeatureKind kind() const noexcept { return kind_; }

 private:
  features::FeatureKind kind_ = features::FeatureKind::kPressureGain;
  features::PressureGainExtractor pressure_gain_{};
  features::ChannelMeanExtractor channel_mean_{};
  features::FilterResistanceExtractor filter_resistance_{};
};

}  // namespace ehsa::engine
