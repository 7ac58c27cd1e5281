// libFuzzer target: the link frame decoder (include/ehsa/link/frames.hpp) on arbitrary bytes.
// Beyond "no crash, no UB" (ASan + UBSan), it checks the decoder's documented contract:
//  - `out` is written only when the result is kOk (a sentinel message must survive a reject);
//  - a frame is either decoded completely or rejected: a decoded frame re-encodes to exactly
//    the input bytes (every field is serialised explicitly, reserved bytes must be 0, reals
//    cross bit-exact), so decode is the inverse of encode on everything it accepts;
//  - classify() agrees with the magic the decoder accepted.
// Random mutations almost never keep the CRC valid, so an input of exactly a frame's size is
// also decoded a second time with its CRC recomputed: that copy reaches the field checks
// (version, length, clock, enums, flags, reserved bytes) behind the CRC.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "fuzz_check.hpp"
#include "ehsa/link/crc32.hpp"
#include "ehsa/link/frames.hpp"

namespace {

namespace link = ehsa::link;

// Compares field by field: memcmp of the structs would read padding.
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void fill_sentinel(link::SensorMessage& m) {
  m.sequence = 0xA5A5A5A5u;
  m.frame.time_us = 0x0123456789ABCDEFull;
  m.frame.dp_pa = -12345.0;
  m.frame.usage_h = 777.0;
  m.frame.valid = 0x5A5Au;
  m.frame.bit_id = 0xBEEF;
}

bool is_sentinel(const link::SensorMessage& m) {
  return m.sequence == 0xA5A5A5A5u && m.frame.time_us == 0x0123456789ABCDEFull &&
         same(m.frame.dp_pa, -12345.0) && same(m.frame.usage_h, 777.0) &&
         m.frame.valid == 0x5A5Au && m.frame.bit_id == 0xBEEF;
}

void fill_sentinel(link::ReportMessage& m) {
  m.sequence = 0xA5A5A5A5u;
  m.report.time_us = 0x0123456789ABCDEFull;
  m.report.rul_mean_h = -4321.0;
  m.report.feature_count = 0x5A5Au;
}

bool is_sentinel(const link::ReportMessage& m) {
  return m.sequence == 0xA5A5A5A5u && m.report.time_us == 0x0123456789ABCDEFull &&
         same(m.report.rul_mean_h, -4321.0) && m.report.feature_count == 0x5A5Au;
}

template <typename Message>
void check(const std::uint8_t* data, std::size_t size, link::FrameType type,
           std::size_t frame_size) {
  Message m;
  fill_sentinel(m);
  const link::DecodeStatus s = link::decode(data, size, m);
  if (s != link::DecodeStatus::kOk) {
    EHSA_FUZZ_CHECK(is_sentinel(m));  // rejected, yet `out` was written
    EHSA_FUZZ_CHECK(static_cast<std::size_t>(s) < link::kDecodeStatusCount);
    return;
  }
  EHSA_FUZZ_CHECK(size == frame_size);
  EHSA_FUZZ_CHECK(link::classify(data, size) == type);
  std::uint8_t again[link::kMaxFrameSize + 1];
  const std::size_t n = [&] {
    if constexpr (std::is_same_v<Message, link::SensorMessage>) {
      return link::encode(m.frame, m.sequence, again, sizeof again);
    } else {
      return link::encode(m.report, m.sequence, again, sizeof again);
    }
  }();
  EHSA_FUZZ_CHECK(n == size && std::memcmp(again, data, size) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)link::classify(data, size);
  check<link::SensorMessage>(data, size, link::FrameType::kSensor, link::kSensorFrameSize);
  check<link::ReportMessage>(data, size, link::FrameType::kReport, link::kReportFrameSize);
  if (size == link::kSensorFrameSize || size == link::kReportFrameSize) {
    std::uint8_t fixed[link::kMaxFrameSize];
    std::memcpy(fixed, data, size);
    const std::uint32_t crc = link::crc32(fixed, size - link::kCrcSize);
    for (std::size_t k = 0; k < link::kCrcSize; ++k) {
      fixed[size - link::kCrcSize + k] = static_cast<std::uint8_t>(crc >> (8 * k));  // LE
    }
    check<link::SensorMessage>(fixed, size, link::FrameType::kSensor, link::kSensorFrameSize);
    check<link::ReportMessage>(fixed, size, link::FrameType::kReport, link::kReportFrameSize);
  }
  return 0;
}
