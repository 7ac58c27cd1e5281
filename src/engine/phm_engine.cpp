#include "ehsa/engine/phm_engine.hpp"

#include <cmath>
#include <limits>

namespace ehsa::engine {

using core::Status;

EngineConfig default_engine_config() noexcept {
  EngineConfig c;
  // The default BIT feature is the spool opening per unit pressure (1/K_p, m/Pa), which rises
  // with internal leakage.
  c.chains[0].detector.direction = detect::Direction::kRising;
  return c;
}

namespace {

// Ranges a pressure-gain chain's channels must lie within (channel unit): its conditioning
// filters run without checks of their own (PressureGainExtractor::add()), so a value the screen
// passes, and every filter output of such values, must be finite. 1e100 leaves the filters'
// gains and 1/dt factors (<= 1e6) a wide margin below overflow; real ranges are below 1e9.
constexpr double kScreenedBound = 1.0e100;

bool screened_and_bounded(const FrameChecks& checks, std::uint8_t channel) noexcept {
  const ScreenedChannel* s = find_channel(checks, channel);
  return s != nullptr && s->role == ChannelRole::kRequired &&
         std::fabs(s->limits.min) <= kScreenedBound && std::fabs(s->limits.max) <= kScreenedBound;
}

// A chain's extractor reads only channels the frame screen checks on every frame (the channel
// mean sums its channel unchecked too).
bool features_input_screened(const FrameChecks& checks, const ChainConfig& cc) noexcept {
  switch (cc.feature_kind) {
    case features::FeatureKind::kPressureGain: {
      const features::PressureGainExtractorConfig& p = cc.pressure_gain;
      return screened_and_bounded(checks, p.pos_channel) &&
             screened_and_bounded(checks, p.spool_channel) &&
             screened_and_bounded(checks, p.dp_channel);
    }
    case features::FeatureKind::kChannelMean:
      return screened_and_bounded(checks, cc.channel_mean.channel);
    case features::FeatureKind::kFilterResistance: {
      const features::FilterResistanceConfig& f = cc.filter_resistance;
      if (!screened_and_bounded(checks, f.dp_channel) || !screened_and_bounded(checks, f.temp_channel))
        return false;
      if (f.flow_source == features::FlowSource::kFlowChannel)
        return screened_and_bounded(checks, f.flow_channel);
      for (std::uint32_t i = 0; i < f.rod_count && i < features::kMaxFlowRods; ++i)
        if (!screened_and_bounded(checks, f.rod_channel[i])) return false;
      return true;
    }
  }
  return false;
}

}  // namespace

template <std::size_t N, typename Model>
Status PhmEngineT<N, Model>::init(const EngineConfig& c) noexcept {
  if (c.chain_count == 0) return Status::kInvalidArgument;
  if (c.chain_count > N) return Status::kCapacityExceeded;
  if (c.prediction_budget == 0) return Status::kInvalidArgument;
  std::uint32_t budget = c.prediction_budget;
  if (c.call_cycle_budget > 0) {
    std::uint64_t particles = 0;
    for (std::uint32_t k = 0; k < c.chain_count; ++k) particles += c.chains[k].filter.particle_count;
    const std::uint32_t derived = derive_prediction_budget(c.call_cycle_budget, c.call_cost, particles);
    if (derived == 0) return Status::kInvalidArgument;  // the updates alone do not fit
    budget = derived < budget ? derived : budget;
  }
  Status s = FrameScreen::validate(c.checks);
  if (s != Status::kOk) return s;
  int temperature_index = -1;
  if (c.temperature_channel != kNoChannel) {
    const ScreenedChannel* t = find_channel(c.checks, c.temperature_channel);
    if (t == nullptr || t->role != ChannelRole::kAuxiliary) return Status::kInvalidArgument;
    temperature_index = static_cast<int>(t - c.checks.channels);
  }
  int supply_index = -1;
  if (c.supply_channel != kNoChannel) {
    const ScreenedChannel* p = find_channel(c.checks, c.supply_channel);
    if (p == nullptr || p->role != ChannelRole::kAuxiliary || c.supply_channel == c.temperature_channel)
      return Status::kInvalidArgument;
    supply_index = static_cast<int>(p - c.checks.channels);
  }
  // Every part is validated before any is changed: a refused configuration leaves the engine
  // as it was.
  FeatureSlot probe;
  for (std::uint32_t k = 0; k < c.chain_count; ++k) {
    const ChainConfig& cc = c.chains[k];
    s = probe.configure(cc.feature_kind, cc.pressure_gain, cc.channel_mean, cc.filter_resistance, c.sample_hz);
    if (s != Status::kOk) return s;
    s = Chain::validate(cc);
    if (s != Status::kOk) return s;
    if (!features_input_screened(c.checks, cc)) return Status::kInvalidArgument;
  }
  // What FrameScreen::configure() checks beyond the list (validated above).
  if (!(std::isfinite(c.sample_hz) && c.sample_hz > 0.0) ||
      !(std::isfinite(c.max_time_gap_factor) && c.max_time_gap_factor > 1.0))
    return Status::kInvalidArgument;

  // Validated above: nothing below can refuse.
  config_ = c;
  budget_in_use_ = budget;
  (void)screen_.configure(c.checks, c.sample_hz, c.max_time_gap_factor);
  std::uint8_t phases = 0;
  bool need_temperature = false;
  bool need_supply = false;
  for (std::uint32_t k = 0; k < c.chain_count; ++k) {
    const ChainConfig& cc = c.chains[k];
    (void)features_[k].configure(cc.feature_kind, cc.pressure_gain, cc.channel_mean, cc.filter_resistance, c.sample_hz);
    (void)chains_[k].configure(cc);
    phases = static_cast<std::uint8_t>(phases | phase_bit(cc.window_phase));
    need_temperature = need_temperature || chains_[k].needs_temperature();
    need_supply = need_supply || chains_[k].needs_supply();
  }
  temperature_index_ = temperature_index;
  supply_index_ = supply_index;
  segmenter_.configure(phases, c.sample_hz, c.checks.bit_max_gap_s, c.checks.bit_max_bad_share,
                       need_temperature, need_supply);
  predictor_.cancel();
  predictions_queued_ = false;
  filter_updated_ = false;
  predicting_ = kNoChain;
  next_chain_ = 0;
  report_ = HealthReport{};
  report_.chain_count = c.chain_count;
  for (std::uint32_t k = 0; k < c.chain_count; ++k)
    report_.chains[k].detector_state = chains_[k].detector().state();
  initialized_ = true;
  return Status::kOk;
}

template <std::size_t N, typename Model>
void PhmEngineT<N, Model>::begin_report() noexcept {
  report_.status = 0;
  report_.channels = 0;
  report_.prediction_steps = 0;
  filter_updated_ = false;
  for (std::uint32_t k = 0; k < chains_in_use(); ++k) {
    report_.chains[k].status = 0;
    report_.chains[k].feature_new = false;
  }
}

template <std::size_t N, typename Model>
void PhmEngineT<N, Model>::finish_report(std::uint32_t bits, core::ChannelMask channels,
                                  HealthReport& out) noexcept {
  report_.status |= bits;
  for (std::uint32_t k = 0; k < chains_in_use(); ++k)
    report_.status |= report_.chains[k].status;
  report_.channels = channels;
  copy_report(report_, out, chains_in_use());
}

template <std::size_t N, typename Model>
void PhmEngineT<N, Model>::count_rejection(std::uint32_t bits) noexcept {
  ++report_.frames_rejected;
  // One cause per frame: the first check that failed (FrameScreen's order); stuck wins over a
  // jump on another channel of the same frame.
  if (bits & kHealthFrameInvalid) ++report_.rejected_invalid;
  else if (bits & kHealthFrameNonFinite) ++report_.rejected_non_finite;
  else if (bits & kHealthFrameTimeBackwards) ++report_.rejected_time;
  else if (bits & kHealthFrameUsageInvalid) ++report_.rejected_usage;
  else if (bits & kHealthFrameOutOfRange) ++report_.rejected_range;
  else if (bits & kHealthFrameStuck) ++report_.rejected_stuck;
  else ++report_.rejected_jump;
}

template <std::size_t N, typename Model>
Status PhmEngineT<N, Model>::step(const core::SensorFrame& frame, HealthReport& report) noexcept {
  if (!initialized_) return Status::kNotInitialized;
  begin_report();
  const bool continues = segmenter_.continues(frame);
  const ScreenVerdict v = screen_.screen(frame, continues);
  if (v.status != Status::kOk) {
    count_rejection(v.bits);
    if (segmenter_.in_window()) {
      segmenter_.note_dropped((v.bits & kHealthFrameStuck) != 0);
      report_.bit_taint = segmenter_.taint();
    }
    report_.status = v.bits;
    report_.channels = v.channels;
    copy_report(report_, report, chains_in_use());
    return v.status;
  }
  std::uint32_t bits = v.bits;
  core::ChannelMask channels = v.channels;
  if (continues) segmenter_.note_continued(v.dt_s, v.reanchored);
  report_.time_us = frame.time_us;
  report_.usage_h = frame.usage_h;

  // A window that ends here publishes its causes (close_window()), even if the next one begins
  // on the same frame; otherwise the report shows the window in progress, or the last one.
  const bool ended = segmenter_.in_window() && !continues;
  if (ended) close_window();
  if (!segmenter_.in_window() && segmenter_.opens(frame)) open_window(frame);
  if (segmenter_.in_window() && !ended) report_.bit_taint = segmenter_.taint();

  if (segmenter_.in_window()) {
    segmenter_.note_used();
    for (std::uint32_t a = 0; a < screen_.auxiliary_count(); ++a) {
      const std::uint32_t i = screen_.auxiliary_index(a);
      const bool ok = screen_.judge_auxiliary(i, frame, bits, channels);
      if (ok && static_cast<int>(i) == temperature_index_)
        segmenter_.add_temperature(frame.value[config_.checks.channels[i].channel]);
      else if (ok && static_cast<int>(i) == supply_index_)
        segmenter_.add_supply(frame.value[config_.checks.channels[i].channel]);
    }
    const core::Phase phase = segmenter_.current().phase;
    for (std::uint32_t c = 0; c < chains_in_use(); ++c)
      if (consumes(c, phase)) features_[c].add(frame);
    if (frame.flags & core::kFrameWindowEnd) close_window();
  }
  advance_predictions();
  finish_report(bits, channels, report);
  return Status::kOk;
}

template <std::size_t N, typename Model>
Status PhmEngineT<N, Model>::end_window(HealthReport& report) noexcept {
  if (!initialized_) return Status::kNotInitialized;
  begin_report();
  if (segmenter_.in_window()) close_window();
  advance_predictions();
  finish_report(0, 0, report);
  return Status::kOk;
}

template <std::size_t N, typename Model>
void PhmEngineT<N, Model>::open_window(const core::SensorFrame& f) noexcept {
  segmenter_.begin(f);
  screen_.start_window(f);
  for (std::uint32_t c = 0; c < chains_in_use(); ++c)
    if (consumes(c, f.phase)) features_[c].begin(f);
}

template <std::size_t N, typename Model>
void PhmEngineT<N, Model>::close_window() noexcept {
  const WindowSummary& w = segmenter_.end();
  report_.bit_taint = w.taint;
  if (w.taint != 0) {
    report_.status |= kHealthBitTainted;
    ++report_.bits_tainted;
    for (std::uint32_t c = 0; c < chains_in_use(); ++c)
      if (consumes(c, w.phase)) chains_[c].on_no_feature(kHealthBitTainted, report_.chains[c]);
    return;
  }
  for (std::uint32_t c = 0; c < chains_in_use(); ++c) {
    if (!consumes(c, w.phase)) continue;
    const features::FeatureResult r = features_[c].finish();
    if (r.status != Status::kOk) {
      chains_[c].on_no_feature(kHealthBitIncomplete, report_.chains[c]);
      continue;
    }
    if (chains_[c].on_sensor_zero(r.dp_zero_valid, r.dp_zero_pa, report_.chains[c])) continue;
    (void)chains_[c].on_feature(w.usage_h, r.value, w.temperature_k, w.supply_pa, w.window_id,
                                report_.chains[c]);
    after_feature(c);
  }
}

template <std::size_t N, typename Model>
void PhmEngineT<N, Model>::after_feature(std::uint32_t k) noexcept {
  if (report_.chains[k].feature_new) report_.usage_h = chains_[k].last_feature_usage_h();
  predictions_queued_ = predictions_queued_ || chains_[k].prediction_wanted();
  filter_updated_ = filter_updated_ || chains_[k].prediction_wanted();
  // A new request supersedes the chain's running prediction (its filter has moved on).
  if (chains_[k].prediction_wanted() && predicting_ == k && predictor_.active())
    predictor_.cancel();
}

template <std::size_t N, typename Model>
Status PhmEngineT<N, Model>::feed_feature(std::uint32_t chain, double usage_h, double feature,
                                   HealthReport& report, double oil_temp_k,
                                   double supply_pa) noexcept {
  if (!initialized_) return Status::kNotInitialized;
  if (chain >= chains_in_use()) return Status::kInvalidArgument;
  begin_report();
  const Status s = chains_[chain].on_feature(usage_h, feature, oil_temp_k, supply_pa, 0,
                                             report_.chains[chain]);
  after_feature(chain);
  advance_predictions();
  finish_report(0, 0, report);
  return s;
}

template <std::size_t N, typename Model>
Status PhmEngineT<N, Model>::continue_prediction(HealthReport& report) noexcept {
  if (!initialized_) return Status::kNotInitialized;
  begin_report();
  advance_predictions();
  finish_report(0, 0, report);
  return Status::kOk;
}

template <std::size_t N, typename Model>
void PhmEngineT<N, Model>::advance_predictions() noexcept {
  if (!predictions_queued_) return;  // nothing running, nothing asked for: the common frame
  const std::uint32_t n = chains_in_use();
  // Under a cycle budget the call that updated a filter has spent its cycles on the update.
  std::size_t budget = config_.call_cycle_budget > 0 && filter_updated_ ? 0 : budget_in_use_;
  while (budget > 0) {
    if (!predictor_.active()) {
      std::uint32_t next = kNoChain;
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t c = (next_chain_ + i) % n;
        if (chains_[c].prediction_wanted()) {
          next = c;
          break;
        }
      }
      if (next == kNoChain) break;
      predicting_ = next;
      next_chain_ = (next + 1) % n;
      if (chains_[next].start_prediction(predictor_) != Status::kOk) continue;
    }
    std::size_t used = 0;
    const Status s = predictor_.continue_prediction(budget, &used);
    budget = used < budget ? budget - used : 0;
    report_.prediction_steps += static_cast<std::uint32_t>(used);
    if (s == Status::kBudgetExhausted) break;
    chains_[predicting_].complete_prediction(predictor_, s, report_.chains[predicting_]);
  }
  bool queued = predictor_.active();
  if (queued) report_.chains[predicting_].status |= kHealthPredictionPending;
  for (std::uint32_t c = 0; c < n; ++c) {
    if (!chains_[c].prediction_wanted()) continue;
    report_.chains[c].status |= kHealthPredictionPending;
    queued = true;
  }
  predictions_queued_ = queued;
}

template class PhmEngineT<1>;
template class PhmEngineT<kMaxChains>;
template class PhmEngineT<1, prognosis::ShapeGrowthModel>;
template class PhmEngineT<1, prognosis::ClogGrowthModel>;

}  // namespace ehsa::engine
