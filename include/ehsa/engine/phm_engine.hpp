#pragma once
// PhmEngine: the onboard PHM engine, composed of parts that each do one thing
// (ARCHITECTURE.md, "the shape for two systems"):
//
//   SensorFrame (channel table) -> FrameScreen (per-channel checks, clocks)
//     -> Segmenter (windows: BIT runs, flight segments; their quality)
//     -> FeatureSlot per chain (the chain's extractor over the window's frames)
//     -> FaultChain per chain (detector, indicator, temperature compensation, particle filter)
//     -> one shared Predictor (RUL predictions of every chain, in slices bounded per call)
//     -> HealthReport (frame bits and counters; one ChainReport per chain)
//
// init(config) may be called at any time (it is the only place that changes sizes); step(),
// end_window(), step_feature() and continue_prediction() never allocate, throw, log or read a
// clock. Every call does bounded work: the screen and the extractors O(channels), a window's
// end one detector update and at most one filter update per chain, and the predictor at most
// `prediction_budget` particle-steps in all, whatever the number of chains. The object is
// large (the chains' particle filters are members): give it static storage or allocate it at
// start-up. PhmEngineT<N> holds N chains (sizeof grows by one filter per chain); PhmEngine
// is the one-chain engine of seed 000's leakage.
//
// Predictions. A chain whose filter updated asks for a prediction; the engine runs the
// requests one at a time in the shared Predictor, round robin over the chains, and continues
// with the next request in the same call while budget is left. A prediction depends only on
// its filter's state at the update (Predictor's random stream is keyed to the update count),
// so a chain's RUL is bit-identical to a one-chain engine's fed the same windows, however the
// chains interleave. A new update of a chain abandons its own queued or running prediction.
#include <cstdint>
#include <limits>

#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/detect/detector.hpp"
#include "ehsa/engine/call_budget.hpp"
#include "ehsa/engine/capacity.hpp"
#include "ehsa/engine/fault_chain.hpp"
#include "ehsa/engine/feature_slot.hpp"
#include "ehsa/engine/frame_monitor.hpp"
#include "ehsa/engine/frame_screen.hpp"
#include "ehsa/engine/health_report.hpp"
#include "ehsa/engine/segmenter.hpp"

namespace ehsa::engine {

constexpr std::uint8_t kNoChannel = 0xFF;  ///< EngineConfig::temperature_channel: none

struct EngineConfig {
  double sample_hz = 1000.0;          ///< frame rate (Hz)
  double max_time_gap_factor = 3.0;   ///< dt above this many sample periods flags a gap
  FrameChecks checks{};               ///< input plausibility checks (frame_monitor.hpp)
  // Auxiliary channel of `checks` whose window mean is the temperature of the compensation
  // (kNoChannel: none; a chain with a temperature exponent then needs step_feature()).
  std::uint8_t temperature_channel = core::kChOilTemp;
  // Auxiliary channel of `checks` whose window mean is the supply pressure of the supply
  // compensation (ChainConfig::feature_supply_exponent; kNoChannel: none, the default). A chain
  // with a supply exponent needs it, or step_feature() with the pressure.
  std::uint8_t supply_channel = kNoChannel;
  std::uint32_t prediction_budget = 50000;  ///< particle-steps per call, all chains (> 0)
  // Cycles one call may take on the target (0: no cycle budget). When set, a call that updated a
  // filter runs no prediction slice (the prediction starts at the next call), the slice per call
  // is the smaller of prediction_budget and the slice call_budget.hpp derives from call_cost, and
  // init() refuses a configuration whose filter updates (all chains in one call) exceed it.
  std::uint32_t call_cycle_budget = 0;
  CallCostModel call_cost{};  ///< the target's cycles per part of a call (call_budget.hpp)
  std::uint32_t chain_count = 1;            ///< 1 .. the engine's chain capacity
  ChainConfig chains[kMaxChains];  // entries default-initialised by their members
};

// The reference EHSA's configuration: one chain on the BIT's pressure-gain feature.
EngineConfig default_engine_config() noexcept;

// Model: the chains' filter model (fault_chain.hpp); GrowthModel everywhere but where a
// campaign asks for the shape-estimating model (ShapeGrowthModel, PhmShapeEngine), and the
// filter-clogging model (ClogGrowthModel, PhmClogEngine).
template <std::size_t kChainCapacity, typename Model = prognosis::GrowthModel>
class PhmEngineT {
  static_assert(kChainCapacity >= 1 && kChainCapacity <= kMaxChains,
                "chain capacity 1 .. kMaxChains (HealthReport holds kMaxChains entries)");

 public:
  using Chain = FaultChain<Model>;
  using Filter = typename Chain::Filter;
  using Predictor = typename Chain::Predictor;
  static constexpr std::size_t kChains = kChainCapacity;
  static constexpr std::uint32_t kNoChain = 0xFFFFFFFFu;

  // Validates everything; on failure the engine keeps its previous configuration and state
  // (an engine never initialised stays uninitialised).
  core::Status init(const EngineConfig& config) noexcept;

  // One sensor frame: screen, window bookkeeping, the extractors of the window's chains; at
  // the end of a window its features go to their chains; pending predictions advance by the
  // budget. Bad frames are dropped and flagged in report.status (health_report.hpp); they
  // change no conditioning, feature, detector or filter state, only counters and the checks'
  // memory. Returns kInvalidArgument (validity bit clear, stuck channel), kNotFinite,
  // kOutOfRange (time backwards, usage, range, jump) for a dropped frame. A window that lost
  // its credibility (re-anchored or stuck channel, time gap, too many dropped or missing
  // samples) is tainted: it yields no feature (kHealthBitTainted); the next clean one works
  // normally. A frame flagged core::kFrameWindowEnd ends its window after it is used.
  core::Status step(const core::SensorFrame& frame, HealthReport& report) noexcept;

  // Ends the window in progress now (as kFrameWindowEnd on its last frame would have), then
  // advances pending predictions. kOk also when no window was open.
  core::Status end_window(HealthReport& report) noexcept;

  // A feature computed elsewhere (another extractor, a replay) for chain `chain`, at usage time
  // usage_h. oil_temp_k: for the temperature compensation (NaN: none applied to this feature).
  // supply_pa: for the supply compensation (NaN: none applied).
  core::Status feed_feature(std::uint32_t chain, double usage_h, double feature,
                            HealthReport& report,
                            double oil_temp_k = std::numeric_limits<double>::quiet_NaN(),
                            double supply_pa = std::numeric_limits<double>::quiet_NaN()) noexcept;
  // The same for chain 0.
  core::Status step_feature(double usage_h, double feature, HealthReport& report,
                            double oil_temp_k = std::numeric_limits<double>::quiet_NaN(),
                            double supply_pa = std::numeric_limits<double>::quiet_NaN()) noexcept {
    return feed_feature(0, usage_h, feature, report, oil_temp_k, supply_pa);
  }

  // Advances pending predictions without new data (e.g. in idle cycles).
  core::Status continue_prediction(HealthReport& report) noexcept;

  bool initialized() const noexcept { return initialized_; }
  const EngineConfig& config() const noexcept { return config_; }
  // Particle-steps of prediction per call in use: prediction_budget, or less under a cycle
  // budget (EngineConfig::call_cycle_budget).
  std::uint32_t prediction_budget_in_use() const noexcept { return budget_in_use_; }
  const HealthReport& last_report() const noexcept { return report_; }
  std::uint32_t chain_count() const noexcept { return config_.chain_count; }
  const Chain& chain(std::uint32_t k = 0) const noexcept { return chains_[k]; }
  const Filter& filter(std::uint32_t k = 0) const noexcept { return chains_[k].filter(); }
  const detect::Detector& detector(std::uint32_t k = 0) const noexcept {
    return chains_[k].detector();
  }
  // The shared predictor, and the chain whose prediction it holds (kNoChain before any): its
  // pmf and RUL summary are that chain's last completed prediction once done().
  const Predictor& predictor() const noexcept { return predictor_; }
  std::uint32_t predictor_chain() const noexcept { return predicting_; }

 private:
  void begin_report() noexcept;
  void finish_report(std::uint32_t bits, core::ChannelMask channels, HealthReport& out) noexcept;
  void count_rejection(std::uint32_t bits) noexcept;
  // The chains in use, a constant for the one-chain engine (init() refuses any other count), so
  // its per-frame loops over the chains compile to straight code.
  std::uint32_t chains_in_use() const noexcept { return kChainCapacity == 1 ? 1u : config_.chain_count; }
  bool consumes(std::uint32_t k, core::Phase phase) const noexcept {
    return config_.chains[k].window_phase == phase;
  }
  void open_window(const core::SensorFrame& f) noexcept;
  void close_window() noexcept;
  void after_feature(std::uint32_t k) noexcept;
  void advance_predictions() noexcept;

  EngineConfig config_{};
  std::uint32_t budget_in_use_ = 0;
  bool filter_updated_ = false;  // a chain's filter updated in this call (cycle budget: no slice)
  bool initialized_ = false;
  FrameScreen screen_{};
  Segmenter segmenter_{};
  int supply_index_ = -1;       ///< list index of the supply channel in the screen, or -1
  int temperature_index_ = -1;  ///< list index of the temperature channel in the screen
  FeatureSlot features_[kChainCapacity];
  Chain chains_[kChainCapacity];
  Predictor predictor_{};
  bool predictions_queued_ = false;      ///< a prediction runs or a chain asked for one
  std::uint32_t predicting_ = kNoChain;  ///< chain of the predictor's current/last prediction
  std::uint32_t next_chain_ = 0;         ///< round robin: the first chain looked at next
  HealthReport report_{};
};

using PhmEngine = PhmEngineT<1>;
using MultiChainEngine = PhmEngineT<kMaxChains>;
// One chain on the shape-estimating growth model (prognosis/shape_growth_model.hpp).
using PhmShapeEngine = PhmEngineT<1, prognosis::ShapeGrowthModel>;
// One chain on a filter's clogging ratio (prognosis/clog_growth_model.hpp; growth_form
// kClogging): seed 001's helicopter filter prognosis.
using PhmClogEngine = PhmEngineT<1, prognosis::ClogGrowthModel>;
extern template class PhmEngineT<1>;
extern template class PhmEngineT<kMaxChains>;
extern template class PhmEngineT<1, prognosis::ShapeGrowthModel>;
extern template class PhmEngineT<1, prognosis::ClogGrowthModel>;

}  // namespace ehsa::engine
