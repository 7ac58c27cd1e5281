// libFuzzer target: the link frame decoder (include/ehsa/link/frames.hpp) on arbitrary bytes.
// Beyond "no crash, no UB" (ASan + UBSan), it checks the decoder's documented contract:
//  - `out` is written only when the result is kOk (a sentinel message must survive a reject);
//  - a frame is either decoded completely or rejected: a decoded frame re-encodes to exactly
//    the input bytes (every field is serialised explicitly, reserved bytes must be 0, reals
//    cross bit-exact), so decode is the inverse of encode on everything it accepts: encode()
//    for version 2, encode_v1() of the unpacked EHSA sample for a version-1 sensor frame;
//  - the accepted size is the one the decoded counts give (kSensorFrameSize(channel_count),
//    kSensorFrameSizeV1, kReportFrameSize(chain_count));
//  - classify() agrees with the magic the decoder accepted.
// Random mutations almost never keep the CRC valid, so an input of a possible frame size (a
// header and a CRC, at most kMaxFrameSize) is also decoded a second time with its CRC
// recomputed: that copy reaches the field checks (counts against the length, clock, enums,
// flags, validity bits, reserved bytes) behind the CRC.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fuzz_check.hpp"
#include "ehsa/link/crc32.hpp"
#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/link/frames.hpp"

namespace {

namespace link = ehsa::link;

// Compares field by field: memcmp of the structs would read padding.
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void fill_sentinel(link::SensorMessage& m) {
  m.sequence = 0xA5A5A5A5u;
  m.version = 0x7777;
  m.frame.time_us = 0x0123456789ABCDEFull;
  m.frame.usage_h = 777.0;
  m.frame.valid = 0x5A5A5A5A5A5A5A5Aull;
  m.frame.window_id = 0xBEEF;
  m.frame.channel_count = 0x2468;
  m.frame.flags = 0xCC;
  for (std::size_t c = 0; c < ehsa::core::kMaxChannels; ++c)
    m.frame.value[c] = -12345.0 - static_cast<double>(c);
}

bool is_sentinel(const link::SensorMessage& m) {
  bool values = true;
  for (std::size_t c = 0; c < ehsa::core::kMaxChannels; ++c)
    values = values && same(m.frame.value[c], -12345.0 - static_cast<double>(c));
  return values && m.sequence == 0xA5A5A5A5u && m.version == 0x7777 &&
         m.frame.time_us == 0x0123456789ABCDEFull && same(m.frame.usage_h, 777.0) &&
         m.frame.valid == 0x5A5A5A5A5A5A5A5Aull && m.frame.window_id == 0xBEEF &&
         m.frame.channel_count == 0x2468 && m.frame.flags == 0xCC;
}

void fill_sentinel(link::ReportMessage& m) {
  m.sequence = 0xA5A5A5A5u;
  m.report.time_us = 0x0123456789ABCDEFull;
  m.report.usage_h = -777.0;
  m.report.chain_count = 0x99;
  for (std::size_t k = 0; k < ehsa::engine::kMaxChains; ++k) {
    m.report.chains[k].rul_mean_h = -4321.0 - static_cast<double>(k);
    m.report.chains[k].feature_count = 0x5A5Au + static_cast<std::uint32_t>(k);
  }
}

bool is_sentinel(const link::ReportMessage& m) {
  bool chains = true;
  for (std::size_t k = 0; k < ehsa::engine::kMaxChains; ++k) {
    chains = chains && same(m.report.chains[k].rul_mean_h, -4321.0 - static_cast<double>(k)) &&
             m.report.chains[k].feature_count == 0x5A5Au + static_cast<std::uint32_t>(k);
  }
  return chains && m.sequence == 0xA5A5A5A5u && m.report.time_us == 0x0123456789ABCDEFull &&
         same(m.report.usage_h, -777.0) && m.report.chain_count == 0x99;
}

// The frame size the decoded message's counts give, and its re-encoding.
std::size_t frame_size(const link::SensorMessage& m) {
  return m.version == link::kLinkVersionEhsaV1 ? link::kSensorFrameSizeV1
                                               : link::kSensorFrameSize(m.frame.channel_count);
}
std::size_t frame_size(const link::ReportMessage& m) {
  return link::kReportFrameSize(m.report.chain_count);
}
std::size_t reencode(const link::SensorMessage& m, std::uint8_t* out, std::size_t capacity) {
  if (m.version == link::kLinkVersionEhsaV1)
    return link::encode_v1(ehsa::core::unpack_ehsa(m.frame), m.sequence, out, capacity);
  EHSA_FUZZ_CHECK(m.version == link::kLinkVersion);
  return link::encode(m.frame, m.sequence, out, capacity);
}
std::size_t reencode(const link::ReportMessage& m, std::uint8_t* out, std::size_t capacity) {
  return link::encode(m.report, m.sequence, out, capacity);
}

template <typename Message>
void check(const std::uint8_t* data, std::size_t size, link::FrameType type) {
  Message m;
  fill_sentinel(m);
  const link::DecodeStatus s = link::decode(data, size, m);
  if (s != link::DecodeStatus::kOk) {
    EHSA_FUZZ_CHECK(is_sentinel(m));  // rejected, yet `out` was written
    EHSA_FUZZ_CHECK(static_cast<std::size_t>(s) < link::kDecodeStatusCount);
    return;
  }
  EHSA_FUZZ_CHECK(size == frame_size(m));
  EHSA_FUZZ_CHECK(size <= link::kMaxFrameSize);
  EHSA_FUZZ_CHECK(link::classify(data, size) == type);
  std::uint8_t again[link::kMaxFrameSize + 1];
  const std::size_t n = reencode(m, again, sizeof again);
  EHSA_FUZZ_CHECK(n == size && std::memcmp(again, data, size) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)link::classify(data, size);
  check<link::SensorMessage>(data, size, link::FrameType::kSensor);
  check<link::ReportMessage>(data, size, link::FrameType::kReport);
  if (size >= link::kHeaderSize + link::kCrcSize && size <= link::kMaxFrameSize) {
    std::uint8_t fixed[link::kMaxFrameSize];
    std::memcpy(fixed, data, size);
    const std::uint32_t crc = link::crc32(fixed, size - link::kCrcSize);
    for (std::size_t k = 0; k < link::kCrcSize; ++k) {
      fixed[size - link::kCrcSize + k] = static_cast<std::uint8_t>(crc >> (8 * k));  // LE
    }
    check<link::SensorMessage>(fixed, size, link::FrameType::kSensor);
    check<link::ReportMessage>(fixed, size, link::FrameType::kReport);
  }
  return 0;
}
