#pragma once
// Wire format between a rig (or the plant that plays it) and the PHM engine: one UDP datagram
// carries exactly one frame. Two frame types, fixed sizes, every field serialised explicitly
// little-endian, byte by byte (never a memcpy of a struct: padding and host byte order are not
// part of the contract). Reals are IEEE-754 binary64 bit patterns, sent as the u64 of their
// bits, so every value (including -0.0, denormals, infinities and NaN payloads) crosses the
// wire bit-exact. Allocation-free, no exceptions: part of ehsa::core.
//
// Common header (20 bytes)
//   off size type  field
//     0    4 char  magic: "EHSF" (sensor frame, rig -> PHM) or "EHSR" (report frame, PHM -> rig)
//     4    2 u16   version: kLinkVersion (1)
//     6    2 u16   payload length in bytes: kSensorPayloadSize (88) or kReportPayloadSize (136)
//     8    4 u32   sequence number: sensor frames count up from 0 per run (wrapping at 2^32);
//                  a report carries the sequence number of the sensor frame it answers
//    12    8 u64   time_us: SensorFrame::time_us / HealthReport::time_us (us)
// Sensor payload (88 bytes, offsets from the start of the frame)
//    20    8 f64   pos_cmd_m       28  8 f64  pos_m         36  8 f64  spool_m
//    44    8 f64   current_a       52  8 f64  dp_pa         60  8 f64  p1_pa
//    68    8 f64   p2_pa           76  8 f64  oil_temp_k    84  8 f64  supply_pa
//    92    8 f64   usage_h: must be finite and >= 0 (the prognosis clock)
//   100    4 u32   valid: channel bits, only bits below kChannelCount may be set
//   104    2 u16   bit_id
//   106    1 u8    phase: 0 idle, 1 BIT, 2 flight
//   107    1 u8    reserved, 0
//   108    4 u32   CRC-32 (crc32.hpp) of bytes 0..107
//   = 112 bytes (kSensorFrameSize). Channel values may be NaN/Inf: a failed sensor is data the
//   engine must see (it flags and drops the frame itself); only the clock must be finite.
// Report payload (136 bytes)
//    20    8 f64   usage_h (finite)
//    28    4 u32   status (engine::HealthBits)
//    32    4 u32   frames_rejected
//    36    4 u32   feature_count
//    40    1 u8    flags: bit 0 feature_new, 1 alarm, 2 prognosis_active, 3 rul_valid; others 0
//    41    1 u8    detector_state (detect::DetectorState, 0..3)
//    42    2 u16   reserved, 0
//    44    8 f64   feature          52  8 f64  indicator        60  8 f64  confidence
//    68    8 f64   alarm_usage_h    76  8 f64  fault_mean       84  8 f64  fault_lower
//    92    8 f64   fault_upper     100  8 f64  growth_rate_mean 108  8 f64  rul_mean_h
//   116    8 f64   rul_median_h    124  8 f64  rul_lower_h      132  8 f64  rul_upper_h
//   140    8 f64   rul_beyond_horizon                           148  8 f64  rul_reference_usage_h
//   156    4 u32   CRC-32 of bytes 0..155
//   = 160 bytes (kReportFrameSize). Report reals other than usage_h may be +-inf (RUL beyond
//   the horizon) or NaN: they are the engine's output, passed on as they are.
//
// Decoding checks, in this order: magic (if at least 4 bytes), size (truncated / oversized),
// version, payload length, CRC, field values. A frame is either decoded completely or `out` is
// left untouched.
#include <cstddef>
#include <cstdint>

#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/engine/health_report.hpp"

namespace ehsa::link {

constexpr std::uint16_t kLinkVersion = 1;
constexpr std::size_t kMagicSize = 4;
constexpr std::uint8_t kSensorMagic[kMagicSize] = {'E', 'H', 'S', 'F'};
constexpr std::uint8_t kReportMagic[kMagicSize] = {'E', 'H', 'S', 'R'};
constexpr std::size_t kHeaderSize = 20;
constexpr std::size_t kCrcSize = 4;
constexpr std::size_t kSensorPayloadSize = 88;
constexpr std::size_t kReportPayloadSize = 136;
constexpr std::size_t kSensorFrameSize = kHeaderSize + kSensorPayloadSize + kCrcSize;  // 112
constexpr std::size_t kReportFrameSize = kHeaderSize + kReportPayloadSize + kCrcSize;  // 160
// Largest frame of this version: a receive buffer one byte larger detects oversized datagrams.
constexpr std::size_t kMaxFrameSize = kReportFrameSize;

enum class FrameType : std::uint8_t { kUnknown = 0, kSensor = 1, kReport = 2 };

enum class [[nodiscard]] DecodeStatus : std::uint8_t {
  kOk = 0,
  kTruncated,     ///< fewer bytes than the frame type's size (or than a magic)
  kOversized,     ///< more bytes than the frame type's size
  kBadMagic,      ///< not the expected frame type
  kBadVersion,    ///< version field != kLinkVersion
  kBadLength,     ///< payload length field does not match the frame type
  kBadCrc,        ///< CRC-32 mismatch
  kInvalidValue,  ///< CRC-valid but a field outside its domain (clock NaN, enum, flags...)
  kCount
};
constexpr std::size_t kDecodeStatusCount = static_cast<std::size_t>(DecodeStatus::kCount);

constexpr const char* to_string(DecodeStatus s) noexcept {
  switch (s) {
    case DecodeStatus::kOk: return "ok";
    case DecodeStatus::kTruncated: return "truncated";
    case DecodeStatus::kOversized: return "oversized";
    case DecodeStatus::kBadMagic: return "bad_magic";
    case DecodeStatus::kBadVersion: return "bad_version";
    case DecodeStatus::kBadLength: return "bad_length";
    case DecodeStatus::kBadCrc: return "bad_crc";
    case DecodeStatus::kInvalidValue: return "invalid_value";
    case DecodeStatus::kCount: break;
  }
  return "unknown";
}

struct SensorMessage {
  std::uint32_t sequence = 0;
  core::SensorFrame frame{};  ///< frame.time_us is the header's time_us
};

struct ReportMessage {
  std::uint32_t sequence = 0;   ///< sequence number of the sensor frame this report answers
  engine::HealthReport report{};  ///< report.time_us is the header's time_us
};

// Frame type from the magic alone (kUnknown for fewer than 4 bytes or another magic).
FrameType classify(const std::uint8_t* bytes, std::size_t length) noexcept;

// Encoders: write exactly k*FrameSize bytes and return that count, or return 0 (nothing
// written) when capacity is too small or out is null.
std::size_t encode(const core::SensorFrame& frame, std::uint32_t sequence, std::uint8_t* out,
                   std::size_t capacity) noexcept;
std::size_t encode(const engine::HealthReport& report, std::uint32_t sequence, std::uint8_t* out,
                   std::size_t capacity) noexcept;

// Decoders: `out` is written only when the result is kOk.
DecodeStatus decode(const std::uint8_t* bytes, std::size_t length, SensorMessage& out) noexcept;
DecodeStatus decode(const std::uint8_t* bytes, std::size_t length, ReportMessage& out) noexcept;

}  // namespace ehsa::link
