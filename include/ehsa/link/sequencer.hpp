#pragma once
// Receive-side sequencer: decides, for every decoded frame, whether it may reach the engine.
// UDP can lose, duplicate and reorder datagrams; a rig can restart or replay. The engine must
// see a strictly increasing stream, so everything not newer than the newest accepted frame is
// dropped and counted by class:
//   kNew        next sequence number (newest + 1), or the first frame: accepted
//   kGap        newer, with n > 0 sequence numbers skipped (lost or still in flight): accepted,
//               lost_frames += n (a late arrival of one of them is then kOutOfOrder)
//   kDuplicate  a sequence number already accepted (the newest, or one of the 64 before it)
//   kOutOfOrder older than the newest accepted and never seen
//   kStale      newer sequence number but time_us not after the newest accepted time_us
//               (sender clock going backwards or a replay), or a frame older than max_age_us:
//               its age is (rx_us - time_us) minus a reference offset: the smallest offset
//               of accepted frames, creeping up by max_age_us / 1024 per frame so that clock
//               drift and a lasting latency change are followed (1024 frames later), i.e. how
//               much later than the recent fastest frame it was delivered (needs a receive
//               time; max_age_us == 0 turns the age test off)
// Sequence numbers compare in serial-number arithmetic (RFC 1982): a - b as int32, so the
// wrap at 2^32 is transparent. Fixed size, no allocation, no clock (the caller passes rx_us).
#include <cstddef>
#include <cstdint>

namespace ehsa::link {

enum class SequenceClass : std::uint8_t {
  kNew = 0,
  kGap,
  kDuplicate,
  kOutOfOrder,
  kStale,
  kCount
};
constexpr std::size_t kSequenceClassCount = static_cast<std::size_t>(SequenceClass::kCount);

constexpr bool accepted(SequenceClass c) noexcept {
  return c == SequenceClass::kNew || c == SequenceClass::kGap;
}

constexpr const char* to_string(SequenceClass c) noexcept {
  switch (c) {
    case SequenceClass::kNew: return "new";
    case SequenceClass::kGap: return "gap";
    case SequenceClass::kDuplicate: return "duplicate";
    case SequenceClass::kOutOfOrder: return "out_of_order";
    case SequenceClass::kStale: return "stale";
    case SequenceClass::kCount: break;
  }
  return "unknown";
}

struct SequencerConfig {
  std::uint64_t max_age_us = 0;  ///< late-delivery limit (us); 0 = no age test
};

struct SequencerCounters {
  std::uint64_t per_class[kSequenceClassCount] = {};  ///< frames per SequenceClass
  std::uint64_t lost_frames = 0;  ///< sequence numbers skipped by kGap frames
  std::uint64_t accepted() const noexcept {
    return per_class[static_cast<std::size_t>(SequenceClass::kNew)] +
           per_class[static_cast<std::size_t>(SequenceClass::kGap)];
  }
  std::uint64_t dropped() const noexcept {
    return per_class[static_cast<std::size_t>(SequenceClass::kDuplicate)] +
           per_class[static_cast<std::size_t>(SequenceClass::kOutOfOrder)] +
           per_class[static_cast<std::size_t>(SequenceClass::kStale)];
  }
};

class Sequencer {
 public:
  Sequencer() noexcept = default;
  explicit Sequencer(const SequencerConfig& config) noexcept : config_(config) {}

  // Classifies one frame and, when accepted, makes it the newest. rx_us: receive time on the
  // caller's monotonic clock (us); only used by the age test.
  SequenceClass classify(std::uint32_t sequence, std::uint64_t time_us,
                         std::uint64_t rx_us = 0) noexcept;

  void reset() noexcept;
  const SequencerCounters& counters() const noexcept { return counters_; }
  const SequencerConfig& config() const noexcept { return config_; }
  bool started() const noexcept { return started_; }
  std::uint32_t newest_sequence() const noexcept { return newest_seq_; }
  std::uint64_t newest_time_us() const noexcept { return newest_time_us_; }

 private:
  SequenceClass count(SequenceClass c) noexcept;

  SequencerConfig config_{};
  SequencerCounters counters_{};
  bool started_ = false;
  std::uint32_t newest_seq_ = 0;
  std::uint64_t newest_time_us_ = 0;
  // Bit i set: sequence newest_seq_ - i was accepted (bit 0 is the newest itself).
  std::uint64_t seen_ = 0;
  bool have_offset_ = false;
  std::int64_t min_offset_us_ = 0;  // smallest rx_us - time_us seen
};

}  // namespace ehsa::link
