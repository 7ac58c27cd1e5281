#include "ehsa/link/frames.hpp"

#include <cmath>
#include <cstring>

#include "ehsa/link/crc32.hpp"

namespace ehsa::link {

namespace {

// Little-endian writer/reader over a fixed buffer whose size the caller has checked: shifts,
// not memcpy of multi-byte values, so the host's byte order never enters the format.
class Writer {
 public:
  explicit Writer(std::uint8_t* p) noexcept : p_(p) {}
  void u8(std::uint8_t v) noexcept { p_[n_++] = v; }
  void u16(std::uint16_t v) noexcept {
    for (int i = 0; i < 2; ++i) p_[n_++] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  void u32(std::uint32_t v) noexcept {
    for (int i = 0; i < 4; ++i) p_[n_++] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  void u64(std::uint64_t v) noexcept {
    for (int i = 0; i < 8; ++i) p_[n_++] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  // The bit pattern of the double (memcpy between equally sized scalars is the defined way to
  // type-pun in C++17); its bytes then go out little-endian like any u64.
  void f64(double v) noexcept {
    std::uint64_t bits = 0;
    static_assert(sizeof bits == sizeof v, "binary64 expected");
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void bytes(const std::uint8_t* b, std::size_t k) noexcept {
    for (std::size_t i = 0; i < k; ++i) p_[n_++] = b[i];
  }
  std::size_t size() const noexcept { return n_; }
  const std::uint8_t* data() const noexcept { return p_; }

 private:
  std::uint8_t* p_;
  std::size_t n_ = 0;
};

class Reader {
 public:
  explicit Reader(const std::uint8_t* p) noexcept : p_(p) {}
  std::uint8_t u8() noexcept { return p_[n_++]; }
  std::uint16_t u16() noexcept {
    std::uint16_t v = 0;
    for (int i = 0; i < 2; ++i) v = static_cast<std::uint16_t>(v | (p_[n_++] << (8 * i)));
    return v;
  }
  std::uint32_t u32() noexcept {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(p_[n_++]) << (8 * i);
    return v;
  }
  std::uint64_t u64() noexcept {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(p_[n_++]) << (8 * i);
    return v;
  }
  double f64() noexcept {
    const std::uint64_t bits = u64();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  void skip(std::size_t k) noexcept { n_ += k; }
  std::size_t offset() const noexcept { return n_; }

 private:
  const std::uint8_t* p_;
  std::size_t n_ = 0;
};

bool magic_is(const std::uint8_t* b, const std::uint8_t (&m)[kMagicSize]) noexcept {
  for (std::size_t i = 0; i < kMagicSize; ++i) {
    if (b[i] != m[i]) return false;
  }
  return true;
}

void write_header(Writer& w, const std::uint8_t (&magic)[kMagicSize], std::size_t payload,
                  std::uint32_t sequence, std::uint64_t time_us) noexcept {
  w.bytes(magic, kMagicSize);
  w.u16(kLinkVersion);
  w.u16(static_cast<std::uint16_t>(payload));
  w.u32(sequence);
  w.u64(time_us);
}

void write_crc(Writer& w) noexcept { w.u32(crc32(w.data(), w.size())); }

// The payload lengths a frame type and version can have.
bool payload_possible(bool sensor, std::uint16_t version, std::size_t payload) noexcept {
  if (sensor && version == kLinkVersionEhsaV1) return payload == kSensorPayloadSizeV1;
  if (version != kLinkVersion) return false;
  if (sensor) {
    return payload >= kSensorFixedPayload && (payload - kSensorFixedPayload) % 8 == 0 &&
           (payload - kSensorFixedPayload) / 8 <= core::kMaxChannels;
  }
  return payload >= kReportFixedPayload &&
         (payload - kReportFixedPayload) % kReportChainSize == 0 &&
         (payload - kReportFixedPayload) / kReportChainSize <= engine::kMaxChains;
}

// Shared envelope checks; on kOk the reader stands at the start of the payload with the
// version, payload length, sequence number and time read.
DecodeStatus check_envelope(const std::uint8_t* bytes, std::size_t length,
                            const std::uint8_t (&magic)[kMagicSize], bool sensor, Reader& r,
                            std::uint16_t& version, std::size_t& payload,
                            std::uint32_t& sequence, std::uint64_t& time_us) noexcept {
  if (bytes == nullptr || length < kMagicSize) return DecodeStatus::kTruncated;
  if (!magic_is(bytes, magic)) return DecodeStatus::kBadMagic;
  if (length < kHeaderSize) return DecodeStatus::kTruncated;
  r.skip(kMagicSize);
  version = r.u16();
  if (version != kLinkVersion && !(sensor && version == kLinkVersionEhsaV1))
    return DecodeStatus::kBadVersion;
  payload = r.u16();
  if (!payload_possible(sensor, version, payload)) return DecodeStatus::kBadLength;
  const std::size_t frame_size = kHeaderSize + payload + kCrcSize;
  if (length < frame_size) return DecodeStatus::kTruncated;
  if (length > frame_size) return DecodeStatus::kOversized;
  const std::size_t body = frame_size - kCrcSize;
  Reader crc_reader(bytes + body);
  if (crc_reader.u32() != crc32(bytes, body)) return DecodeStatus::kBadCrc;
  sequence = r.u32();
  time_us = r.u64();
  return DecodeStatus::kOk;
}

bool known_phase(std::uint8_t phase) noexcept {
  return phase <= static_cast<std::uint8_t>(core::Phase::kFlight);
}

}  // namespace

FrameType classify(const std::uint8_t* bytes, std::size_t length) noexcept {
  if (bytes == nullptr || length < kMagicSize) return FrameType::kUnknown;
  if (magic_is(bytes, kSensorMagic)) return FrameType::kSensor;
  if (magic_is(bytes, kReportMagic)) return FrameType::kReport;
  return FrameType::kUnknown;
}

std::size_t encode(const core::SensorFrame& f, std::uint32_t sequence, std::uint8_t* out,
                   std::size_t capacity) noexcept {
  if (f.channel_count > core::kMaxChannels) return 0;
  const std::size_t size = kSensorFrameSize(f.channel_count);
  if (out == nullptr || capacity < size) return 0;
  Writer w(out);
  write_header(w, kSensorMagic, kSensorFixedPayload + 8u * f.channel_count, sequence, f.time_us);
  w.f64(f.usage_h);
  w.u64(f.valid);
  w.u16(f.window_id);
  w.u8(static_cast<std::uint8_t>(f.phase));
  w.u8(f.flags);
  w.u16(f.channel_count);
  w.u16(0);
  for (std::size_t c = 0; c < f.channel_count; ++c) w.f64(f.value[c]);
  write_crc(w);
  return w.size();
}

std::size_t encode_v1(const core::EhsaSample& f, std::uint32_t sequence, std::uint8_t* out,
                      std::size_t capacity) noexcept {
  if (out == nullptr || capacity < kSensorFrameSizeV1) return 0;
  Writer w(out);
  w.bytes(kSensorMagic, kMagicSize);
  w.u16(kLinkVersionEhsaV1);
  w.u16(static_cast<std::uint16_t>(kSensorPayloadSizeV1));
  w.u32(sequence);
  w.u64(f.time_us);
  w.f64(f.pos_cmd_m);
  w.f64(f.pos_m);
  w.f64(f.spool_m);
  w.f64(f.current_a);
  w.f64(f.dp_pa);
  w.f64(f.p1_pa);
  w.f64(f.p2_pa);
  w.f64(f.oil_temp_k);
  w.f64(f.supply_pa);
  w.f64(f.usage_h);
  w.u32(f.valid);
  w.u16(f.bit_id);
  w.u8(static_cast<std::uint8_t>(f.phase));
  w.u8(0);
  write_crc(w);
  return w.size();
}

namespace {
DecodeStatus decode_sensor_v1(Reader& r, std::uint64_t time_us, core::SensorFrame& out) noexcept {
  core::EhsaSample f;
  f.time_us = time_us;
  f.pos_cmd_m = r.f64();
  f.pos_m = r.f64();
  f.spool_m = r.f64();
  f.current_a = r.f64();
  f.dp_pa = r.f64();
  f.p1_pa = r.f64();
  f.p2_pa = r.f64();
  f.oil_temp_k = r.f64();
  f.supply_pa = r.f64();
  f.usage_h = r.f64();
  f.valid = r.u32();
  f.bit_id = r.u16();
  const std::uint8_t phase = r.u8();
  const std::uint8_t reserved = r.u8();
  if (!(std::isfinite(f.usage_h) && f.usage_h >= 0.0)) return DecodeStatus::kInvalidValue;
  if ((static_cast<core::ChannelMask>(f.valid) & ~core::kEhsaAllChannels) != 0u)
    return DecodeStatus::kInvalidValue;
  if (!known_phase(phase)) return DecodeStatus::kInvalidValue;
  if (reserved != 0u) return DecodeStatus::kInvalidValue;
  f.phase = static_cast<core::Phase>(phase);
  core::pack(f, out);
  return DecodeStatus::kOk;
}

DecodeStatus decode_sensor_v2(Reader& r, std::uint64_t time_us, std::size_t payload,
                              core::SensorFrame& out) noexcept {
  core::SensorFrame f;
  f.time_us = time_us;
  f.usage_h = r.f64();
  f.valid = r.u64();
  f.window_id = r.u16();
  const std::uint8_t phase = r.u8();
  f.flags = r.u8();
  f.channel_count = r.u16();
  const std::uint16_t reserved = r.u16();
  if (f.channel_count != (payload - kSensorFixedPayload) / 8) return DecodeStatus::kBadLength;
  for (std::size_t c = 0; c < f.channel_count; ++c) f.value[c] = r.f64();
  if (!(std::isfinite(f.usage_h) && f.usage_h >= 0.0)) return DecodeStatus::kInvalidValue;
  const core::ChannelMask used =
      f.channel_count >= 64 ? ~core::ChannelMask{0}
                            : (core::ChannelMask{1} << f.channel_count) - 1u;
  if ((f.valid & ~used) != 0u) return DecodeStatus::kInvalidValue;
  if (!known_phase(phase)) return DecodeStatus::kInvalidValue;
  if ((f.flags & ~core::kFrameWindowEnd) != 0u || reserved != 0u)
    return DecodeStatus::kInvalidValue;
  f.phase = static_cast<core::Phase>(phase);
  out = f;
  return DecodeStatus::kOk;
}
}  // namespace

DecodeStatus decode(const std::uint8_t* bytes, std::size_t length, SensorMessage& out) noexcept {
  Reader r(bytes);
  std::uint16_t version = 0;
  std::size_t payload = 0;
  std::uint32_t sequence = 0;
  std::uint64_t time_us = 0;
  DecodeStatus s =
      check_envelope(bytes, length, kSensorMagic, true, r, version, payload, sequence, time_us);
  if (s != DecodeStatus::kOk) return s;
  core::SensorFrame f;
  s = version == kLinkVersionEhsaV1 ? decode_sensor_v1(r, time_us, f)
                                    : decode_sensor_v2(r, time_us, payload, f);
  if (s != DecodeStatus::kOk) return s;
  out.sequence = sequence;
  out.version = version;
  out.frame = f;
  return DecodeStatus::kOk;
}

namespace {
constexpr std::uint8_t kFlagFeatureNew = 1u << 0;
constexpr std::uint8_t kFlagAlarm = 1u << 1;
constexpr std::uint8_t kFlagPrognosisActive = 1u << 2;
constexpr std::uint8_t kFlagRulValid = 1u << 3;
constexpr std::uint8_t kFlagsKnown =
    kFlagFeatureNew | kFlagAlarm | kFlagPrognosisActive | kFlagRulValid;
}  // namespace

std::size_t encode(const engine::HealthReport& h, std::uint32_t sequence, std::uint8_t* out,
                   std::size_t capacity) noexcept {
  if (h.chain_count > engine::kMaxChains) return 0;
  const std::size_t size = kReportFrameSize(h.chain_count);
  if (out == nullptr || capacity < size) return 0;
  Writer w(out);
  write_header(w, kReportMagic, kReportFixedPayload + kReportChainSize * h.chain_count, sequence,
               h.time_us);
  w.f64(h.usage_h);
  w.u32(h.status);
  w.u32(h.frames_rejected);
  w.u32(h.bit_taint);
  w.u32(h.bits_tainted);
  w.u64(h.channels);
  w.u8(static_cast<std::uint8_t>(h.chain_count));
  w.u8(0);
  w.u16(0);
  for (std::uint32_t k = 0; k < h.chain_count; ++k) {
    const engine::ChainReport& c = h.chains[k];
    w.u32(c.status);
    w.u16(c.window_id);
    std::uint8_t flags = 0;
    if (c.feature_new) flags |= kFlagFeatureNew;
    if (c.alarm) flags |= kFlagAlarm;
    if (c.prognosis_active) flags |= kFlagPrognosisActive;
    if (c.rul_valid) flags |= kFlagRulValid;
    w.u8(flags);
    w.u8(static_cast<std::uint8_t>(c.detector_state));
    w.u32(c.feature_count);
    w.f64(c.feature);
    w.f64(c.indicator);
    w.f64(c.confidence);
    w.f64(c.alarm_usage_h);
    w.f64(c.fault_mean);
    w.f64(c.fault_lower);
    w.f64(c.fault_upper);
    w.f64(c.growth_rate_mean);
    w.f64(c.rul_mean_h);
    w.f64(c.rul_median_h);
    w.f64(c.rul_lower_h);
    w.f64(c.rul_upper_h);
    w.f64(c.rul_beyond_horizon);
    w.f64(c.rul_reference_usage_h);
  }
  write_crc(w);
  return w.size();
}

DecodeStatus decode(const std::uint8_t* bytes, std::size_t length, ReportMessage& out) noexcept {
  Reader r(bytes);
  std::uint16_t version = 0;
  std::size_t payload = 0;
  std::uint32_t sequence = 0;
  std::uint64_t time_us = 0;
  const DecodeStatus s =
      check_envelope(bytes, length, kReportMagic, false, r, version, payload, sequence, time_us);
  if (s != DecodeStatus::kOk) return s;
  engine::HealthReport h;
  h.time_us = time_us;
  h.usage_h = r.f64();
  h.status = r.u32();
  h.frames_rejected = r.u32();
  h.bit_taint = r.u32();
  h.bits_tainted = r.u32();
  h.channels = r.u64();
  h.chain_count = r.u8();
  const std::uint8_t reserved8 = r.u8();
  const std::uint16_t reserved16 = r.u16();
  if (h.chain_count != (payload - kReportFixedPayload) / kReportChainSize)
    return DecodeStatus::kBadLength;
  if (!std::isfinite(h.usage_h) || reserved8 != 0u || reserved16 != 0u)
    return DecodeStatus::kInvalidValue;
  for (std::uint32_t k = 0; k < h.chain_count; ++k) {
    engine::ChainReport& c = h.chains[k];
    c.status = r.u32();
    c.window_id = r.u16();
    const std::uint8_t flags = r.u8();
    const std::uint8_t state = r.u8();
    c.feature_count = r.u32();
    c.feature = r.f64();
    c.indicator = r.f64();
    c.confidence = r.f64();
    c.alarm_usage_h = r.f64();
    c.fault_mean = r.f64();
    c.fault_lower = r.f64();
    c.fault_upper = r.f64();
    c.growth_rate_mean = r.f64();
    c.rul_mean_h = r.f64();
    c.rul_median_h = r.f64();
    c.rul_lower_h = r.f64();
    c.rul_upper_h = r.f64();
    c.rul_beyond_horizon = r.f64();
    c.rul_reference_usage_h = r.f64();
    if ((flags & ~kFlagsKnown) != 0u) return DecodeStatus::kInvalidValue;
    if (state > static_cast<std::uint8_t>(detect::DetectorState::kAlarm))
      return DecodeStatus::kInvalidValue;
    c.feature_new = (flags & kFlagFeatureNew) != 0u;
    c.alarm = (flags & kFlagAlarm) != 0u;
    c.prognosis_active = (flags & kFlagPrognosisActive) != 0u;
    c.rul_valid = (flags & kFlagRulValid) != 0u;
    c.detector_state = static_cast<detect::DetectorState>(state);
  }
  out.sequence = sequence;
  out.report = h;
  return DecodeStatus::kOk;
}

}  // namespace ehsa::link
