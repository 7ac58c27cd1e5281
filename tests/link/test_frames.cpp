// Wire format of include/ehsa/link/frames.hpp: documented byte layout, bit-exact round trips,
// and rejection of every malformed input (truncation at every length, every single-bit and
// single-byte corruption, wrong version/length, invalid values, 10^5 random buffers).
#include "ehsa/link/frames.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "alloc_counter.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/link/crc32.hpp"

namespace {

using namespace ehsa::link;
using ehsa::core::SensorFrame;
using ehsa::engine::HealthReport;

std::uint64_t bits_of(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
double from_bits(std::uint64_t b) {
  double v = 0.0;
  std::memcpy(&v, &b, sizeof v);
  return v;
}
// Little-endian reads written independently of the codec, to check the documented offsets.
std::uint64_t le(const std::uint8_t* p, int n) {
  std::uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
void put_le(std::uint8_t* p, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
// Recomputes the trailing CRC after a deliberate edit, so a test reaches the checks after it.
void fix_crc(std::uint8_t* p, std::size_t size) {
  put_le(p + size - 4, crc32(p, size - 4), 4);
}

SensorFrame sample_frame() {
  SensorFrame f;
  f.time_us = 0x0102030405060708ULL;
  f.pos_cmd_m = 0.001;
  f.pos_m = -0.0;
  f.spool_m = 4.9e-324;  // smallest denormal
  f.current_a = 1e-3;
  f.dp_pa = -1.5e6;
  f.p1_pa = std::numeric_limits<double>::infinity();
  f.p2_pa = from_bits(0x7FF8000000ABCDEFULL);  // quiet NaN with a payload
  f.oil_temp_k = 313.15;
  f.supply_pa = 20.7e6;
  f.usage_h = 1234.5;
  f.valid = ehsa::core::kAllChannels & ~ehsa::core::channel_bit(ehsa::core::kChP2);
  f.phase = ehsa::core::Phase::kBit;
  f.bit_id = 0xBEEF;
  return f;
}

HealthReport sample_report() {
  HealthReport h;
  h.time_us = 987654321ULL;
  h.usage_h = 410.25;
  h.status = 0x1FF;
  h.frames_rejected = 7;
  h.feature_count = 123;
  h.feature_new = true;
  h.alarm = true;
  h.prognosis_active = false;
  h.rul_valid = true;
  h.detector_state = ehsa::detect::DetectorState::kAlarm;
  h.feature = 1.9e11;
  h.indicator = -0.0;
  h.confidence = 0.975;
  h.alarm_usage_h = 400.0;
  h.fault_mean = 0.1;
  h.fault_lower = 2.2250738585072009e-308;  // largest denormal
  h.fault_upper = 0.2;
  h.growth_rate_mean = 1e-3;
  h.rul_mean_h = 300.0;
  h.rul_median_h = std::numeric_limits<double>::infinity();
  h.rul_lower_h = 100.0;
  h.rul_upper_h = std::numeric_limits<double>::infinity();
  h.rul_beyond_horizon = 0.4;
  h.rul_reference_usage_h = from_bits(0xFFF0000000000001ULL);  // signalling NaN pattern
  return h;
}

void expect_frames_bit_equal(const SensorFrame& a, const SensorFrame& b) {
  EXPECT_EQ(a.time_us, b.time_us);
  EXPECT_EQ(bits_of(a.pos_cmd_m), bits_of(b.pos_cmd_m));
  EXPECT_EQ(bits_of(a.pos_m), bits_of(b.pos_m));
  EXPECT_EQ(bits_of(a.spool_m), bits_of(b.spool_m));
  EXPECT_EQ(bits_of(a.current_a), bits_of(b.current_a));
  EXPECT_EQ(bits_of(a.dp_pa), bits_of(b.dp_pa));
  EXPECT_EQ(bits_of(a.p1_pa), bits_of(b.p1_pa));
  EXPECT_EQ(bits_of(a.p2_pa), bits_of(b.p2_pa));
  EXPECT_EQ(bits_of(a.oil_temp_k), bits_of(b.oil_temp_k));
  EXPECT_EQ(bits_of(a.supply_pa), bits_of(b.supply_pa));
  EXPECT_EQ(bits_of(a.usage_h), bits_of(b.usage_h));
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.bit_id, b.bit_id);
}

void expect_reports_bit_equal(const HealthReport& a, const HealthReport& b) {
  EXPECT_EQ(a.time_us, b.time_us);
  EXPECT_EQ(bits_of(a.usage_h), bits_of(b.usage_h));
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.frames_rejected, b.frames_rejected);
  EXPECT_EQ(a.feature_count, b.feature_count);
  EXPECT_EQ(a.feature_new, b.feature_new);
  EXPECT_EQ(a.alarm, b.alarm);
  EXPECT_EQ(a.prognosis_active, b.prognosis_active);
  EXPECT_EQ(a.rul_valid, b.rul_valid);
  EXPECT_EQ(a.detector_state, b.detector_state);
  const double HealthReport::*reals[] = {
      &HealthReport::feature,       &HealthReport::indicator,     &HealthReport::confidence,
      &HealthReport::alarm_usage_h, &HealthReport::fault_mean,    &HealthReport::fault_lower,
      &HealthReport::fault_upper,   &HealthReport::growth_rate_mean, &HealthReport::rul_mean_h,
      &HealthReport::rul_median_h,  &HealthReport::rul_lower_h,   &HealthReport::rul_upper_h,
      &HealthReport::rul_beyond_horizon, &HealthReport::rul_reference_usage_h};
  for (auto m : reals) EXPECT_EQ(bits_of(a.*m), bits_of(b.*m));
}

class SensorFrameCodecTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(encode(sample_frame(), 0xA1B2C3D4u, buf_.data(), buf_.size()), kSensorFrameSize);
  }
  // A decode that must fail: checks the reason and that `out` kept its sentinel content.
  DecodeStatus rejected(const std::uint8_t* p, std::size_t n) {
    SensorMessage out;
    out.sequence = 777;
    out.frame.time_us = 555;
    const DecodeStatus s = decode(p, n, out);
    EXPECT_NE(s, DecodeStatus::kOk);
    EXPECT_EQ(out.sequence, 777u);
    EXPECT_EQ(out.frame.time_us, 555u);
    return s;
  }
  std::array<std::uint8_t, kSensorFrameSize + 8> buf_{};
};

TEST_F(SensorFrameCodecTest, LaysOutTheHeaderAndFieldsAsDocumented) {
  const std::uint8_t* p = buf_.data();
  EXPECT_EQ(std::memcmp(p, "EHSF", 4), 0);
  EXPECT_EQ(le(p + 4, 2), kLinkVersion);
  EXPECT_EQ(le(p + 6, 2), kSensorPayloadSize);
  EXPECT_EQ(le(p + 8, 4), 0xA1B2C3D4u);
  EXPECT_EQ(le(p + 12, 8), 0x0102030405060708ULL);
  const SensorFrame f = sample_frame();
  EXPECT_EQ(le(p + 20, 8), bits_of(f.pos_cmd_m));
  EXPECT_EQ(le(p + 52, 8), bits_of(f.dp_pa));
  EXPECT_EQ(le(p + 92, 8), bits_of(f.usage_h));
  EXPECT_EQ(le(p + 100, 4), f.valid);
  EXPECT_EQ(le(p + 104, 2), 0xBEEFu);
  EXPECT_EQ(p[106], 1u);  // Phase::kBit
  EXPECT_EQ(p[107], 0u);
  EXPECT_EQ(le(p + 108, 4), crc32(p, 108));
  EXPECT_EQ(kSensorFrameSize, 112u);
}

TEST_F(SensorFrameCodecTest, RoundTripsBitExactIncludingNanPayloadNegativeZeroAndDenormals) {
  SensorMessage m;
  ASSERT_EQ(decode(buf_.data(), kSensorFrameSize, m), DecodeStatus::kOk);
  EXPECT_EQ(m.sequence, 0xA1B2C3D4u);
  expect_frames_bit_equal(m.frame, sample_frame());
}

TEST_F(SensorFrameCodecTest, RoundTripsRandomBitPatternsInEveryChannel) {
  ehsa::core::Rng rng(11);
  for (int t = 0; t < 2000; ++t) {
    SensorFrame f;
    f.time_us = rng.next_u64();
    double* ch[] = {&f.pos_cmd_m, &f.pos_m, &f.spool_m, &f.current_a, &f.dp_pa,
                    &f.p1_pa,     &f.p2_pa, &f.oil_temp_k, &f.supply_pa};
    for (double* c : ch) *c = from_bits(rng.next_u64());  // any pattern, NaNs included
    f.usage_h = rng.uniform(0.0, 1e5);
    f.valid = static_cast<std::uint32_t>(rng.below(ehsa::core::kAllChannels + 1u));
    f.phase = static_cast<ehsa::core::Phase>(rng.below(3));
    f.bit_id = static_cast<std::uint16_t>(rng.next_u64());
    const auto seq = static_cast<std::uint32_t>(rng.next_u64());
    std::uint8_t b[kSensorFrameSize];
    ASSERT_EQ(encode(f, seq, b, sizeof b), kSensorFrameSize);
    SensorMessage m;
    ASSERT_EQ(decode(b, sizeof b, m), DecodeStatus::kOk);
    ASSERT_EQ(m.sequence, seq);
    expect_frames_bit_equal(m.frame, f);
  }
}

TEST_F(SensorFrameCodecTest, EncodeRefusesASmallBufferAndWritesNothing) {
  std::uint8_t small[kSensorFrameSize - 1];
  std::memset(small, 0x5A, sizeof small);
  EXPECT_EQ(encode(sample_frame(), 1, small, sizeof small), 0u);
  for (std::uint8_t c : small) ASSERT_EQ(c, 0x5A);
  EXPECT_EQ(encode(sample_frame(), 1, nullptr, 1000), 0u);
}

TEST_F(SensorFrameCodecTest, RejectsTruncationAtEveryLength) {
  for (std::size_t n = 0; n < kSensorFrameSize; ++n) {
    EXPECT_EQ(rejected(buf_.data(), n), DecodeStatus::kTruncated) << "length " << n;
  }
  EXPECT_EQ(rejected(nullptr, kSensorFrameSize), DecodeStatus::kTruncated);
}

TEST_F(SensorFrameCodecTest, RejectsOversizedDatagrams) {
  for (std::size_t n = kSensorFrameSize + 1; n <= buf_.size(); ++n) {
    EXPECT_EQ(rejected(buf_.data(), n), DecodeStatus::kOversized) << "length " << n;
  }
}

TEST_F(SensorFrameCodecTest, RejectsEverySingleBitAndByteCorruption) {
  // CRC-32 detects every error burst of up to 32 bits, so any flip in the body is caught by
  // the CRC if an earlier check (magic, version, length) has not caught it already.
  for (std::size_t i = 0; i < kSensorFrameSize; ++i) {
    for (int mask : {0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80, 0xFF}) {
      std::uint8_t b[kSensorFrameSize];
      std::memcpy(b, buf_.data(), sizeof b);
      b[i] = static_cast<std::uint8_t>(b[i] ^ mask);
      const DecodeStatus s = rejected(b, sizeof b);
      const DecodeStatus expected = i < 4   ? DecodeStatus::kBadMagic
                                    : i < 6 ? DecodeStatus::kBadVersion
                                    : i < 8 ? DecodeStatus::kBadLength
                                            : DecodeStatus::kBadCrc;
      EXPECT_EQ(s, expected) << "byte " << i << " mask " << mask;
    }
  }
}

TEST_F(SensorFrameCodecTest, RejectsAnotherVersionEvenWithAValidCrc) {
  for (std::uint16_t v : {std::uint16_t{0}, std::uint16_t{2}, std::uint16_t{0xFFFF}}) {
    std::uint8_t b[kSensorFrameSize];
    std::memcpy(b, buf_.data(), sizeof b);
    put_le(b + 4, v, 2);
    fix_crc(b, sizeof b);
    EXPECT_EQ(rejected(b, sizeof b), DecodeStatus::kBadVersion) << v;
  }
}

TEST_F(SensorFrameCodecTest, RejectsAWrongPayloadLengthEvenWithAValidCrc) {
  std::uint8_t b[kSensorFrameSize];
  std::memcpy(b, buf_.data(), sizeof b);
  put_le(b + 6, kReportPayloadSize, 2);
  fix_crc(b, sizeof b);
  EXPECT_EQ(rejected(b, sizeof b), DecodeStatus::kBadLength);
}

TEST_F(SensorFrameCodecTest, RejectsAReportFrameAsBadMagic) {
  std::uint8_t r[kReportFrameSize];
  ASSERT_EQ(encode(sample_report(), 3, r, sizeof r), kReportFrameSize);
  EXPECT_EQ(rejected(r, sizeof r), DecodeStatus::kBadMagic);
  EXPECT_EQ(classify(r, sizeof r), FrameType::kReport);
  EXPECT_EQ(classify(buf_.data(), kSensorFrameSize), FrameType::kSensor);
  EXPECT_EQ(classify(buf_.data(), 3), FrameType::kUnknown);
}

TEST_F(SensorFrameCodecTest, RejectsInvalidFieldValuesBehindAValidCrc) {
  struct Edit {
    std::size_t offset;
    std::uint64_t value;
    int bytes;
  };
  const Edit edits[] = {
      {92, bits_of(std::numeric_limits<double>::quiet_NaN()), 8},  // usage clock NaN
      {92, bits_of(std::numeric_limits<double>::infinity()), 8},   // usage clock inf
      {92, bits_of(-1.0), 8},                                       // usage clock negative
      {100, 1u << ehsa::core::kChannelCount, 4},                    // unknown channel bit
      {106, 3, 1},                                                  // phase beyond kFlight
      {107, 1, 1},                                                  // reserved byte
  };
  for (const Edit& e : edits) {
    std::uint8_t b[kSensorFrameSize];
    std::memcpy(b, buf_.data(), sizeof b);
    put_le(b + e.offset, e.value, e.bytes);
    fix_crc(b, sizeof b);
    EXPECT_EQ(rejected(b, sizeof b), DecodeStatus::kInvalidValue) << "offset " << e.offset;
  }
}

TEST_F(SensorFrameCodecTest, EncodeAndDecodeAllocateNothing) {
  SensorMessage m;
  std::uint8_t b[kSensorFrameSize];
  ehsa::test::AllocScope scope;
  std::size_t n = 0;
  DecodeStatus s = DecodeStatus::kBadCrc;
  for (int i = 0; i < 100; ++i) {
    n += encode(sample_frame(), static_cast<std::uint32_t>(i), b, sizeof b);
    s = decode(b, sizeof b, m);
  }
  const auto stats = scope.stop();
  EXPECT_EQ(stats.allocations, 0u);
  EXPECT_EQ(n, 100 * kSensorFrameSize);
  EXPECT_EQ(s, DecodeStatus::kOk);
}

class ReportFrameCodecTest : public ::testing::Test {};

TEST_F(ReportFrameCodecTest, LaysOutTheHeaderAndFieldsAsDocumented) {
  std::uint8_t p[kReportFrameSize];
  const HealthReport h = sample_report();
  ASSERT_EQ(encode(h, 42, p, sizeof p), kReportFrameSize);
  EXPECT_EQ(std::memcmp(p, "EHSR", 4), 0);
  EXPECT_EQ(le(p + 6, 2), kReportPayloadSize);
  EXPECT_EQ(le(p + 8, 4), 42u);
  EXPECT_EQ(le(p + 12, 8), h.time_us);
  EXPECT_EQ(le(p + 20, 8), bits_of(h.usage_h));
  EXPECT_EQ(le(p + 28, 4), h.status);
  EXPECT_EQ(le(p + 36, 4), h.feature_count);
  EXPECT_EQ(p[40], 0x0Bu);  // feature_new | alarm | rul_valid
  EXPECT_EQ(p[41], 3u);     // kAlarm
  EXPECT_EQ(le(p + 44, 8), bits_of(h.feature));
  EXPECT_EQ(le(p + 148, 8), bits_of(h.rul_reference_usage_h));
  EXPECT_EQ(le(p + 156, 4), crc32(p, 156));
  EXPECT_EQ(kReportFrameSize, 160u);
}

TEST_F(ReportFrameCodecTest, RoundTripsBitExactIncludingInfinitiesAndNan) {
  std::uint8_t p[kReportFrameSize];
  ASSERT_EQ(encode(sample_report(), 42, p, sizeof p), kReportFrameSize);
  ReportMessage m;
  ASSERT_EQ(decode(p, sizeof p, m), DecodeStatus::kOk);
  EXPECT_EQ(m.sequence, 42u);
  expect_reports_bit_equal(m.report, sample_report());
}

TEST_F(ReportFrameCodecTest, RejectsTruncationCorruptionAndInvalidValues) {
  std::uint8_t p[kReportFrameSize];
  ASSERT_EQ(encode(sample_report(), 42, p, sizeof p), kReportFrameSize);
  ReportMessage out;
  out.sequence = 9;
  for (std::size_t n = 0; n < kReportFrameSize; ++n) {
    EXPECT_EQ(decode(p, n, out), DecodeStatus::kTruncated) << n;
  }
  std::uint8_t big[kReportFrameSize + 1] = {};
  std::memcpy(big, p, sizeof p);
  EXPECT_EQ(decode(big, sizeof big, out), DecodeStatus::kOversized);
  for (std::size_t i = 0; i < kReportFrameSize; ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      std::uint8_t b[kReportFrameSize];
      std::memcpy(b, p, sizeof b);
      b[i] = static_cast<std::uint8_t>(b[i] ^ (1 << bit));
      EXPECT_NE(decode(b, sizeof b, out), DecodeStatus::kOk) << i << ":" << bit;
    }
  }
  const std::pair<std::size_t, std::uint64_t> edits[] = {
      {40, 0x10},  // unknown flag bit
      {41, 4},     // detector state beyond kAlarm
      {42, 1},     // reserved
  };
  for (const auto& [off, v] : edits) {
    std::uint8_t b[kReportFrameSize];
    std::memcpy(b, p, sizeof b);
    b[off] = static_cast<std::uint8_t>(v);
    fix_crc(b, sizeof b);
    EXPECT_EQ(decode(b, sizeof b, out), DecodeStatus::kInvalidValue) << off;
  }
  std::uint8_t b[kReportFrameSize];
  std::memcpy(b, p, sizeof b);
  put_le(b + 20, bits_of(std::numeric_limits<double>::quiet_NaN()), 8);
  fix_crc(b, sizeof b);
  EXPECT_EQ(decode(b, sizeof b, out), DecodeStatus::kInvalidValue);
  EXPECT_EQ(out.sequence, 9u);  // untouched by every failure above
}

// 10^5 seeded random buffers. Half start with a valid header so the later checks (CRC, values)
// are reached; a quarter also carry a correct CRC over random content, which must then either
// decode and re-encode to the very same bytes or be refused as an invalid value.
TEST(FrameFuzzTest, RandomBuffersAreRejectedOrDecodedConsistently) {
  ehsa::core::Rng rng(123456789);
  std::uint8_t b[kMaxFrameSize + 40];
  std::size_t decoded = 0, crc_valid_cases = 0;
  for (int t = 0; t < 100000; ++t) {
    const std::uint64_t mode = rng.below(4);
    const bool sensor = rng.below(2) == 0;
    const std::size_t size = sensor ? kSensorFrameSize : kReportFrameSize;
    std::size_t n = mode == 0 ? rng.below(sizeof b + 1) : size;
    for (std::size_t i = 0; i < sizeof b; ++i) b[i] = static_cast<std::uint8_t>(rng.next_u64());
    if (mode >= 2) {
      std::memcpy(b, sensor ? kSensorMagic : kReportMagic, 4);
      put_le(b + 4, kLinkVersion, 2);
      put_le(b + 6, sensor ? kSensorPayloadSize : kReportPayloadSize, 2);
    }
    if (mode == 3 && rng.below(2) == 0) {
      // Random reals everywhere, but the constrained fields inside their domain.
      if (sensor) {
        put_le(b + 92, bits_of(rng.uniform(0.0, 1e6)), 8);
        b[100] = static_cast<std::uint8_t>(b[100] & 0xFF);
        b[101] = static_cast<std::uint8_t>(b[101] & 0x01);
        b[102] = b[103] = 0;
        b[106] = static_cast<std::uint8_t>(rng.below(3));
        b[107] = 0;
      } else {
        put_le(b + 20, bits_of(rng.uniform(-1e6, 1e6)), 8);
        b[40] = static_cast<std::uint8_t>(b[40] & 0x0F);
        b[41] = static_cast<std::uint8_t>(rng.below(4));
        b[42] = b[43] = 0;
      }
    }
    if (mode == 3) {
      fix_crc(b, size);
      ++crc_valid_cases;
    }
    SensorMessage sm;
    ReportMessage rm;
    const DecodeStatus ss = decode(b, n, sm);
    const DecodeStatus rs = decode(b, n, rm);
    if (mode != 3) {
      // A random 32-bit CRC matching has probability 2^-32 per buffer: over 10^5 buffers the
      // chance of one is 2e-5, and the seed is fixed, so this is deterministic.
      ASSERT_NE(ss, DecodeStatus::kOk) << t;
      ASSERT_NE(rs, DecodeStatus::kOk) << t;
      continue;
    }
    const DecodeStatus s = sensor ? ss : rs;
    ASSERT_NE(sensor ? rs : ss, DecodeStatus::kOk);  // the other type: bad magic
    ASSERT_TRUE(s == DecodeStatus::kOk || s == DecodeStatus::kInvalidValue) << to_string(s);
    if (s != DecodeStatus::kOk) continue;
    ++decoded;
    std::uint8_t again[kMaxFrameSize];
    const std::size_t k = sensor ? encode(sm.frame, sm.sequence, again, sizeof again)
                                 : encode(rm.report, rm.sequence, again, sizeof again);
    ASSERT_EQ(k, size);
    ASSERT_EQ(std::memcmp(again, b, size), 0) << "decode/encode not an identity, case " << t;
  }
  // Fully random content is almost always refused by the value checks (the channel mask alone
  // passes with probability 2^-23); the in-domain half must decode: both paths must have run.
  EXPECT_GT(crc_valid_cases, 20000u);
  EXPECT_GT(decoded, 0u);
}

}  // namespace
