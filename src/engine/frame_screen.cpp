#include "ehsa/engine/frame_screen.hpp"

#include <cmath>

#include "ehsa/engine/health_report.hpp"

namespace ehsa::engine {

using core::Status;

Status FrameScreen::validate(const FrameChecks& k) noexcept {
  if (k.channel_count == 0 || k.channel_count > kMaxScreenedChannels)
    return k.channel_count == 0 ? Status::kInvalidArgument : Status::kCapacityExceeded;
  core::ChannelMask seen = 0;
  bool any_required = false;
  for (std::uint32_t i = 0; i < k.channel_count; ++i) {
    const ScreenedChannel& c = k.channels[i];
    if (c.channel >= core::kMaxChannels || (seen & core::channel_bit(c.channel)) ||
        !valid_limits(c.limits) ||
        (c.role != ChannelRole::kRequired && c.role != ChannelRole::kAuxiliary))
      return Status::kInvalidArgument;
    seen |= core::channel_bit(c.channel);
    any_required = any_required || c.role == ChannelRole::kRequired;
  }
  if (!any_required || !std::isfinite(k.usage_min_h) || k.reanchor_after == 0 ||
      !(k.bit_max_gap_s > 0.0) || !(k.bit_max_bad_share >= 0.0 && k.bit_max_bad_share <= 1.0))
    return Status::kInvalidArgument;
  return Status::kOk;
}

Status FrameScreen::configure(const FrameChecks& checks, double sample_hz,
                              double max_time_gap_factor) noexcept {
  if (!(std::isfinite(sample_hz) && sample_hz > 0.0) ||
      !(std::isfinite(max_time_gap_factor) && max_time_gap_factor > 1.0))
    return Status::kInvalidArgument;
  const Status s = validate(checks);
  if (s != Status::kOk) return s;
  checks_ = checks;
  sample_hz_ = sample_hz;
  max_time_gap_factor_ = max_time_gap_factor;
  required_ = 0;
  for (std::uint32_t i = 0; i < checks.channel_count; ++i) {
    monitors_[i].configure(checks.channels[i].limits, checks.reanchor_after);
    if (checks.channels[i].role == ChannelRole::kRequired)
      required_ |= core::channel_bit(checks.channels[i].channel);
  }
  reset();
  return Status::kOk;
}

void FrameScreen::reset() noexcept {
  for (std::uint32_t i = 0; i < checks_.channel_count; ++i) {
    monitors_[i].start(0.0, 0);
    have_aux_[i] = false;
  }
  last_time_us_ = 0;
  delivered_us_ = 0;
  have_time_ = false;
  last_usage_h_ = 0.0;
  have_usage_ = false;
  usage_rejections_ = 0;
}

int FrameScreen::index_of(std::uint8_t channel) const noexcept {
  for (std::uint32_t i = 0; i < checks_.channel_count; ++i)
    if (checks_.channels[i].channel == channel) return static_cast<int>(i);
  return -1;
}

ScreenVerdict FrameScreen::screen(const core::SensorFrame& f, bool continues_window) noexcept {
  ScreenVerdict v;
  const std::uint32_t n = checks_.channel_count;
  const auto is_required = [&](std::uint32_t i) {
    return checks_.channels[i].role == ChannelRole::kRequired;
  };
  const auto drop = [&](std::uint32_t bits, Status s) {
    v.bits |= bits;
    v.status = s;
    // A frame that arrived, even unusable, is not a missing sample: remember its time for the
    // gap measurement (unless its clock is the problem).
    if (!(bits & kHealthFrameTimeBackwards) && (!have_time_ || f.time_us > last_time_us_) &&
        f.time_us > delivered_us_)
      delivered_us_ = f.time_us;
    return v;
  };
  if ((f.valid & required_) != required_) {
    v.channels |= required_ & ~f.valid;
    return drop(kHealthFrameInvalid, Status::kInvalidArgument);
  }
  bool finite = std::isfinite(f.usage_h);
  for (std::uint32_t i = 0; i < n; ++i)
    if (is_required(i) && !std::isfinite(f.value[checks_.channels[i].channel])) finite = false;
  if (!finite) return drop(kHealthFrameNonFinite, Status::kNotFinite);
  if (have_time_ && f.time_us <= last_time_us_)
    return drop(kHealthFrameTimeBackwards, Status::kOutOfRange);
  if (f.usage_h < checks_.usage_min_h) return drop(kHealthFrameUsageInvalid, Status::kOutOfRange);
  if (have_usage_ && f.usage_h < last_usage_h_) {
    // A single corrupted (too large) usage value must not lock every later frame out.
    if (usage_rejections_ < checks_.reanchor_after) {
      ++usage_rejections_;
      return drop(kHealthFrameUsageInvalid, Status::kOutOfRange);
    }
    v.reanchored = true;
    v.bits |= kHealthFrameReanchored;
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint8_t c = checks_.channels[i].channel;
    if (is_required(i) && !monitors_[i].in_range(f.value[c])) v.channels |= core::channel_bit(c);
  }
  if (v.channels != 0) return drop(kHealthFrameOutOfRange, Status::kOutOfRange);
  if (continues_window) {
    const Status s = judge_window(f, v);
    if (s != Status::kOk) return drop(0, s);
  }
  // Accepted. Gap: the time without any frame delivered (dropped ones included: they are
  // counted as dropped, not missing).
  if (have_time_) {
    const std::uint64_t since_us =
        delivered_us_ > last_time_us_ && delivered_us_ < f.time_us ? delivered_us_
                                                                    : last_time_us_;
    v.dt_s = static_cast<double>(f.time_us - since_us) * 1e-6;
    if (v.dt_s * sample_hz_ > max_time_gap_factor_) v.bits |= kHealthFrameTimeGap;
  }
  last_time_us_ = f.time_us;
  delivered_us_ = f.time_us;
  have_time_ = true;
  last_usage_h_ = f.usage_h;
  have_usage_ = true;
  usage_rejections_ = 0;
  return v;
}

Status FrameScreen::judge_window(const core::SensorFrame& f, ScreenVerdict& v) noexcept {
  std::uint32_t drop_bits = 0;
  core::ChannelMask drop_channels = 0, anchor_channels = 0;
  const std::uint32_t n = checks_.channel_count;
  // Every required channel is judged (no early exit), so each one's run length and jump count
  // see every frame of the window.
  for (std::uint32_t i = 0; i < n; ++i) {
    if (checks_.channels[i].role != ChannelRole::kRequired) continue;
    const std::uint8_t c = checks_.channels[i].channel;
    switch (monitors_[i].judge(f.value[c], f.time_us)) {
      case ChannelVerdict::kOk: break;
      case ChannelVerdict::kStuck:
        drop_bits |= kHealthFrameStuck;
        drop_channels |= core::channel_bit(c);
        break;
      case ChannelVerdict::kJump:
        drop_bits |= kHealthFrameJump;
        drop_channels |= core::channel_bit(c);
        break;
      case ChannelVerdict::kReanchored:
        anchor_channels |= core::channel_bit(c);
        break;
    }
  }
  if (drop_bits != 0) {
    v.bits |= drop_bits;
    v.channels |= drop_channels;
    return (drop_bits & kHealthFrameStuck) ? Status::kInvalidArgument : Status::kOutOfRange;
  }
  if (anchor_channels != 0) {
    v.reanchored = true;
    v.bits |= kHealthFrameReanchored;
    v.channels |= anchor_channels;
  }
  for (std::uint32_t i = 0; i < n; ++i)
    if (checks_.channels[i].role == ChannelRole::kRequired)
      monitors_[i].accept(f.value[checks_.channels[i].channel]);
  return Status::kOk;
}

void FrameScreen::start_window(const core::SensorFrame& f) noexcept {
  for (std::uint32_t i = 0; i < checks_.channel_count; ++i) {
    if (checks_.channels[i].role == ChannelRole::kRequired)
      monitors_[i].start(f.value[checks_.channels[i].channel], f.time_us);
    have_aux_[i] = false;
  }
}

// An auxiliary value only serves a window mean: a doubtful one leaves it, the frame stays. Its
// jump check runs against the window's last accepted value.
bool FrameScreen::judge_auxiliary(std::uint32_t index, const core::SensorFrame& f,
                                  std::uint32_t& bits, core::ChannelMask& channels) noexcept {
  const std::uint8_t c = checks_.channels[index].channel;
  if (!(f.valid & core::channel_bit(c))) return false;  // the source has none
  ChannelMonitor& m = monitors_[index];
  const double x = f.value[c];
  bool ok = std::isfinite(x) && m.in_range(x);
  if (ok && !have_aux_[index]) {
    m.start(x, f.time_us);
    have_aux_[index] = true;
  } else if (ok) {
    const ChannelVerdict verdict = m.judge(x, f.time_us);
    ok = verdict == ChannelVerdict::kOk || verdict == ChannelVerdict::kReanchored;
    if (ok) m.accept(x);
  }
  if (!ok) {
    bits |= kHealthOilTempRejected;
    channels |= core::channel_bit(c);
  }
  return ok;
}

}  // namespace ehsa::engine
