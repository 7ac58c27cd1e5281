#pragma once
// The feature-extractor interface of the PHM engine: one feature value per window (a BIT run,
// a flight segment) from the frames the engine's screen accepted.
//
//   core::Status configure(const Config&, double sample_hz);  // init: may refuse, never later
//   void begin(const core::SensorFrame& first);  // a window starts (first is then add()ed too)
//   void add(const core::SensorFrame& frame);    // one accepted frame of the window
//   FeatureResult finish() const;                // the window ended: a value, or why not
//
// add() reads only the channels its configuration names; the engine has checked those that
// the screen lists (finite, valid, in range, no jump, not stuck) before it calls add(). The
// extractors are a small closed set, dispatched by FeatureKind in the engine
// (engine/feature_slot.hpp): the configuration stays plain data (YAML, C API, link), the
// engine's storage is fixed at compile time, and no virtual call or RTTI is needed on the
// Cortex-M7. A new extractor is a new class with these four members, a FeatureKind and one
// case per member in the slot.
#include <cmath>
#include <cstdint>

#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/core/status.hpp"

namespace ehsa::features {

enum class FeatureKind : std::uint8_t {
  kPressureGain = 0,  ///< blocked-load pressure gain of a BIT run (pressure_gain.hpp)
  kChannelMean = 1,   ///< mean of one channel over the window's settled samples
  kFilterResistance = 2,  ///< seed 001's F_fo1 / F_fo2 (filter_resistance.hpp)
};

// Why a window gave no feature (FeatureResult::reason).
enum class NoFeature : std::uint8_t {
  kNone = 0,          ///< a value was produced
  kTooFewSamples,     ///< fewer accepted samples than the extractor's minimum
  kTooLittleSpread,   ///< the regressor did not move enough for a slope
  kNotConfigured,
};

struct FeatureResult {
  core::Status status = core::Status::kNotReady;  ///< kOk with a value, else kNotReady
  double value = 0.0;                             ///< the feature (extractor's unit)
  NoFeature reason = NoFeature::kNotConfigured;
  // dP transducer zero estimate of the window (PressureGainExtractor; engine/sensor_check.hpp):
  // the mean of the measured dP while the rod moved out, plus that while it moved in, halved.
  bool dp_zero_valid = false;  ///< enough moving samples in both directions
  double dp_zero_pa = 0.0;     ///< (Pa), valid when dp_zero_valid
};

// Configuration checks the extractors share.
namespace detail {
inline bool channel_ok(std::uint8_t c) noexcept { return c < core::kMaxChannels; }
inline bool settle_ok(double settle_s) noexcept { return std::isfinite(settle_s) && settle_s >= 0.0; }
// Samples in settle_s at sample_hz, rounded up (settle_ok() checked), saturated far beyond any
// window so the conversion stays defined.
inline std::uint32_t settle_count(double settle_s, double sample_hz) noexcept {
  const double n = std::ceil(settle_s * sample_hz);
  return n >= 4.0e9 ? 4000000000u : static_cast<std::uint32_t>(n);
}
}  // namespace detail

// A window mean as a feature: sum / used, or kTooFewSamples below min_samples (or none at all).
inline FeatureResult mean_feature(double sum, std::uint32_t used, std::uint32_t min_samples) noexcept {
  FeatureResult r;
  if (used < min_samples || used == 0) {
    r.reason = NoFeature::kTooFewSamples;
    return r;
  }
  r.status = core::Status::kOk;
  r.reason = NoFeature::kNone;
  r.value = sum / static_cast<double>(used);
  return r;
}

}  // namespace ehsa::features
