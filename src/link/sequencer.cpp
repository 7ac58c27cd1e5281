#include "ehsa/link/sequencer.hpp"

namespace ehsa::link {

namespace {
constexpr std::uint32_t kHistoryBits = 64;  // width of Sequencer::seen_
}

void Sequencer::reset() noexcept {
  counters_ = SequencerCounters{};
  started_ = false;
  newest_seq_ = 0;
  newest_time_us_ = 0;
  seen_ = 0;
  have_offset_ = false;
  min_offset_us_ = 0;
}

SequenceClass Sequencer::count(SequenceClass c) noexcept {
  ++counters_.per_class[static_cast<std::size_t>(c)];
  return c;
}

SequenceClass Sequencer::classify(std::uint32_t sequence, std::uint64_t time_us,
                                  std::uint64_t rx_us) noexcept {
  // rx_us - time_us as a signed offset: the two clocks have unrelated origins, only its
  // changes matter (two's-complement wrap of the u64 difference gives the signed value).
  const auto offset_us = static_cast<std::int64_t>(rx_us - time_us);
  if (config_.max_age_us > 0 && have_offset_) {
    // The reference creeps up by max_age / 1024 per frame, so it follows a slow clock drift
    // between sender and receiver (50 ppm = 50 us/s) and, after about 1024 frames, a lasting
    // latency step; a short backlog stays stale because the creep is slow.
    const std::uint64_t leak = config_.max_age_us / 1024u;
    min_offset_us_ += static_cast<std::int64_t>(leak > 0 ? leak : 1u);
    const std::int64_t late_us = offset_us - min_offset_us_;
    if (late_us > 0 && static_cast<std::uint64_t>(late_us) > config_.max_age_us) {
      // Sequence checks still come first below: a duplicate stays a duplicate.
      const auto d = static_cast<std::int32_t>(sequence - newest_seq_);
      if (started_ && d > 0) return count(SequenceClass::kStale);
    }
  }
  if (!started_) {
    started_ = true;
    newest_seq_ = sequence;
    newest_time_us_ = time_us;
    seen_ = 1;
    have_offset_ = true;
    min_offset_us_ = offset_us;
    return count(SequenceClass::kNew);
  }
  const auto diff = static_cast<std::int32_t>(sequence - newest_seq_);
  if (diff <= 0) {
    const auto back = static_cast<std::uint32_t>(-static_cast<std::int64_t>(diff));
    if (back < kHistoryBits && ((seen_ >> back) & 1u) != 0u) {
      return count(SequenceClass::kDuplicate);
    }
    return count(SequenceClass::kOutOfOrder);
  }
  if (time_us <= newest_time_us_) return count(SequenceClass::kStale);
  const auto ahead = static_cast<std::uint32_t>(diff);
  seen_ = ahead >= kHistoryBits ? 1u : ((seen_ << ahead) | 1u);
  newest_seq_ = sequence;
  newest_time_us_ = time_us;
  if (!have_offset_ || offset_us < min_offset_us_) {
    min_offset_us_ = offset_us;
    have_offset_ = true;
  }
  if (ahead > 1) {
    counters_.lost_frames += ahead - 1;
    return count(SequenceClass::kGap);
  }
  return count(SequenceClass::kNew);
}

}  // namespace ehsa::link
