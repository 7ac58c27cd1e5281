#pragma once
// Wire format between a rig (or the plant that plays it) and the PHM engine: one UDP datagram
// carries exactly one frame. Two frame types whose sizes follow from their counts (channels,
// chains); every field serialised explicitly little-endian, byte by byte (never a memcpy of a
// struct: padding and host byte order are not part of the contract). Reals are IEEE-754 binary64 bit patterns, sent as the u64 of their
// bits, so every value (including -0.0, denormals, infinities and NaN payloads) crosses the
// wire bit-exact. Allocation-free, no exceptions: part of ehsa::core.
//
// Common header (20 bytes)
//   off size type  field
//     0    4 char  magic: "EHSF" (sensor frame, rig -> PHM) or "EHSR" (report frame, PHM -> rig)
//     4    2 u16   version: kLinkVersion (2); a sensor frame of version 1 is still accepted
//                  (the reference EHSA's fixed nine channels, below), a report must be 2
//     6    2 u16   payload length in bytes (the frame is header + payload + 4 CRC bytes)
//     8    4 u32   sequence number: sensor frames count up from 0 per run (wrapping at 2^32);
//                  a report carries the sequence number of the sensor frame it answers
//    12    8 u64   time_us: SensorFrame::time_us / HealthReport::time_us (us)
// Sensor payload, version 2 (24 + 8 n bytes, n = channel_count <= 64; offsets in the frame)
//    20    8 f64   usage_h: must be finite and >= 0 (the prognosis clock)
//    28    8 u64   valid: channel bits, only bits below channel_count may be set
//    36    2 u16   window_id
//    38    1 u8    phase: 0 idle, 1 BIT, 2 flight
//    39    1 u8    flags: core::FrameFlags (bit 0 window end), others 0
//    40    2 u16   channel_count n (payload length = 24 + 8 n)
//    42    2 u16   reserved, 0
//    44  8 n f64   value[0 .. n-1]
//   then   4 u32   CRC-32 (crc32.hpp) of every byte before it
//   = 48 + 8 n bytes (kSensorFrameSize(n); 120 for the EHSA's 9 channels, 560 at most). Channel
//   values may be NaN/Inf: a failed sensor is data the engine must see (it flags and drops the
//   frame itself); only the clock must be finite.
// Sensor payload, version 1 (88 bytes: the reference EHSA, core/ehsa_channels.hpp)
//    20    8 f64   pos_cmd_m       28  8 f64  pos_m         36  8 f64  spool_m
//    44    8 f64   current_a       52  8 f64  dp_pa         60  8 f64  p1_pa
//    68    8 f64   p2_pa           76  8 f64  oil_temp_k    84  8 f64  supply_pa
//    92    8 f64   usage_h        100  4 u32  valid (bits below 9)
//   104    2 u16   bit_id         106  1 u8   phase          107  1 u8  reserved, 0
//   108    4 u32   CRC-32 of bytes 0..107   = 112 bytes. Decoded into the EHSA's channel layout.
// Report payload, version 2 (36 + 124 c bytes, c = chain_count <= kMaxChains)
//    20    8 f64   usage_h (finite)
//    28    4 u32   status (engine::HealthBits)
//    32    4 u32   frames_rejected
//    36    4 u32   bit_taint        40  4 u32  bits_tainted
//    44    8 u64   channels
//    52    1 u8    chain_count c    53  3      reserved, 0
//   then per chain (124 bytes):
//     +0   4 u32   status           +4  2 u16  window_id
//     +6   1 u8    flags: bit 0 feature_new, 1 alarm, 2 prognosis_active, 3 rul_valid
//     +7   1 u8    detector_state (detect::DetectorState, 0..3)
//     +8   4 u32   feature_count   +12  8 f64  feature  +20 indicator  +28 confidence
//    +36 alarm_usage_h  +44 fault_mean  +52 fault_lower  +60 fault_upper
//    +68 growth_rate_mean  +76 rul_mean_h  +84 rul_median_h  +92 rul_lower_h
//   +100 rul_upper_h  +108 rul_beyond_horizon  +116 rul_reference_usage_h   (all f64)
//   then   4 u32   CRC-32   = 60 + 124 c bytes (kReportFrameSize(c)). Report reals other than
//   usage_h may be +-inf (RUL beyond the horizon) or NaN: the engine's output, passed on.
//
// Decoding checks, in this order: magic (if at least 4 bytes), a whole header (truncated),
// version, payload length (possible for the type and version), size against the header's
// length (truncated / oversized), CRC, field values (counts agreeing with the length, bits,
// enums, reserved bytes). A frame is either decoded completely or `out` is left untouched.
#include <cstddef>
#include <cstdint>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/engine/capacity.hpp"
#include "ehsa/engine/health_report.hpp"

namespace ehsa::link {

constexpr std::uint16_t kLinkVersion = 2;
constexpr std::uint16_t kLinkVersionEhsaV1 = 1;  ///< sensor frames only, decoded as the EHSA's
constexpr std::size_t kMagicSize = 4;
constexpr std::uint8_t kSensorMagic[kMagicSize] = {'E', 'H', 'S', 'F'};
constexpr std::uint8_t kReportMagic[kMagicSize] = {'E', 'H', 'S', 'R'};
constexpr std::size_t kHeaderSize = 20;
constexpr std::size_t kCrcSize = 4;
constexpr std::size_t kSensorFixedPayload = 24;   ///< version 2, before the channel values
constexpr std::size_t kReportFixedPayload = 36;   ///< version 2, before the chain entries
constexpr std::size_t kReportChainSize = 124;     ///< version 2, one chain entry
constexpr std::size_t kSensorPayloadSizeV1 = 88;
constexpr std::size_t kSensorFrameSizeV1 = kHeaderSize + kSensorPayloadSizeV1 + kCrcSize;  // 112
constexpr std::size_t kSensorFrameSize(std::size_t channels) noexcept {
  return kHeaderSize + kSensorFixedPayload + 8 * channels + kCrcSize;
}
constexpr std::size_t kReportFrameSize(std::size_t chains) noexcept {
  return kHeaderSize + kReportFixedPayload + kReportChainSize * chains + kCrcSize;
}
// Largest frame: a receive buffer one byte larger detects oversized datagrams.
constexpr std::size_t kMaxFrameSize =
    kSensorFrameSize(core::kMaxChannels) > kReportFrameSize(engine::kMaxChains)
        ? kSensorFrameSize(core::kMaxChannels)
        : kReportFrameSize(engine::kMaxChains);

enum class FrameType : std::uint8_t { kUnknown = 0, kSensor = 1, kReport = 2 };

enum class [[nodiscard]] DecodeStatus : std::uint8_t {
  kOk = 0,
  kTruncated,     ///< fewer bytes than the frame type's size (or than a magic)
  kOversized,     ///< more bytes than the frame type's size
  kBadMagic,      ///< not the expected frame type
  kBadVersion,    ///< version not kLinkVersion (nor kLinkVersionEhsaV1 for a sensor frame)
  kBadLength,     ///< payload length impossible for the frame type and version, or a channel
                  ///< or chain count that disagrees with it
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
  std::uint16_t version = kLinkVersion;  ///< the frame's version (1: EHSA layout)
  core::SensorFrame frame{};  ///< frame.time_us is the header's time_us
};

struct ReportMessage {
  std::uint32_t sequence = 0;   ///< sequence number of the sensor frame this report answers
  engine::HealthReport report{};  ///< report.time_us is the header's time_us
};

// Frame type from the magic alone (kUnknown for fewer than 4 bytes or another magic).
FrameType classify(const std::uint8_t* bytes, std::size_t length) noexcept;

// Encoders (version 2): write exactly the frame's size and return it, or return 0 (nothing
// written) when capacity is too small, out is null, or a count exceeds its capacity.
std::size_t encode(const core::SensorFrame& frame, std::uint32_t sequence, std::uint8_t* out,
                   std::size_t capacity) noexcept;
// A version-1 sensor frame of the EHSA's channels (for rigs and tests of the old format). The
// version-1 layout has no flags: sample.flags (a window-end marker) is not sent.
std::size_t encode_v1(const core::EhsaSample& sample, std::uint32_t sequence, std::uint8_t* out,
                      std::size_t capacity) noexcept;
std::size_t encode(const engine::HealthReport& report, std::uint32_t sequence, std::uint8_t* out,
                   std::size_t capacity) noexcept;

// Decoders: `out` is written only when the result is kOk.
DecodeStatus decode(const std::uint8_t* bytes, std::size_t length, SensorMessage& out) noexcept;
DecodeStatus decode(const std::uint8_t* bytes, std::size_t length, ReportMessage& out) noexcept;

}  // namespace ehsa::link
