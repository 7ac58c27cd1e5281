#include "ehsa/engine/segmenter.hpp"

#include <cmath>

namespace ehsa::engine {

void Segmenter::configure(std::uint8_t phases, double sample_hz, double max_gap_s,
                          double max_bad_share, bool need_temperature,
                          bool need_supply) noexcept {
  phases_ = static_cast<std::uint8_t>(phases & ~phase_bit(core::Phase::kIdle));
  sample_hz_ = sample_hz;
  max_gap_s_ = max_gap_s;
  max_bad_share_ = max_bad_share;
  need_temperature_ = need_temperature;
  need_supply_ = need_supply;
  reset();
}

void Segmenter::reset() noexcept {
  in_window_ = false;
  phase_ = core::Phase::kIdle;
  id_ = 0;
  rejected_ = missing_ = 0.0;
  taint_ = 0;
  temp_sum_k_ = 0.0;
  temp_n_ = 0;
  supply_sum_pa_ = 0.0;
  supply_n_ = 0;
  summary_ = WindowSummary{};
}

void Segmenter::begin(const core::SensorFrame& first) noexcept {
  in_window_ = true;
  phase_ = first.phase;
  id_ = first.window_id;
  rejected_ = missing_ = 0.0;
  taint_ = 0;
  temp_sum_k_ = 0.0;
  temp_n_ = 0;
  supply_sum_pa_ = 0.0;
  supply_n_ = 0;
  summary_ = WindowSummary{};
  summary_.phase = first.phase;
  summary_.window_id = first.window_id;
  summary_.usage_h = first.usage_h;
}

void Segmenter::note_dropped(bool stuck) noexcept {
  if (!in_window_) return;
  rejected_ += 1.0;  // a drop inside a window counts against its share of good samples
  if (stuck) taint_ |= kTaintStuck;
}

const WindowSummary& Segmenter::end() noexcept {
  in_window_ = false;
  const double bad = rejected_ + missing_;
  if (bad > max_bad_share_ * (bad + static_cast<double>(summary_.samples)))
    taint_ |= kTaintBadShare;
  // With the compensation on, an uncompensated indicator is not comparable with the others.
  if (need_temperature_ && temp_n_ == 0) taint_ |= kTaintNoTemperature;
  if (need_supply_ && supply_n_ == 0) taint_ |= kTaintNoSupply;
  summary_.taint = taint_;
  summary_.temperature_k = temp_n_ > 0 ? temp_sum_k_ / static_cast<double>(temp_n_)
                                       : std::numeric_limits<double>::quiet_NaN();
  summary_.supply_pa = supply_n_ > 0 ? supply_sum_pa_ / static_cast<double>(supply_n_)
                                     : std::numeric_limits<double>::quiet_NaN();
  return summary_;
}

}  // namespace ehsa::engine
