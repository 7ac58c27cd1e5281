// Writes the seed corpora of the fuzz targets (tests/fuzz/corpus/<target>/): valid frames from
// the real encoder (so the fuzzer starts past the CRC: version-2 sensor frames of 9, 0 and 64
// channels, one version-1 EHSA sensor frame, reports of 1 and 4 chains), and engine programs that run BIT
// sequences and feature histories far enough to reach detection and prognosis. The committed
// corpora were produced by
//   ./build/h6-fuzz/fuzz_make_seeds tests/fuzz/corpus
// (the config loader's seeds are hand-written YAML: config/ehsa_reference.yaml and variants).
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/link/frames.hpp"

namespace {

void write(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    std::perror(path.c_str());
    return;
  }
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}

ehsa::core::EhsaSample ehsa_sample(std::uint32_t seq, double dp, ehsa::core::Phase phase) {
  ehsa::core::EhsaSample s;
  s.time_us = 1000u * seq;
  s.dp_pa = dp;
  s.spool_m = dp / 2e11;
  s.phase = phase;
  s.bit_id = 3;
  s.usage_h = 12.5;
  return s;
}

// Version 2, the EHSA's nine channels (window end flag on request).
std::vector<std::uint8_t> sensor(std::uint32_t seq, double dp, ehsa::core::Phase phase,
                                 bool window_end = false) {
  ehsa::core::SensorFrame f = ehsa::core::pack(ehsa_sample(seq, dp, phase));
  if (window_end) f.flags = ehsa::core::kFrameWindowEnd;
  std::vector<std::uint8_t> b(ehsa::link::kSensorFrameSize(f.channel_count));
  b.resize(ehsa::link::encode(f, seq, b.data(), b.size()));
  return b;
}

// Version 2 with `channels` channels (every other one valid).
std::vector<std::uint8_t> sensor_wide(std::uint32_t seq, std::uint16_t channels) {
  ehsa::core::SensorFrame f;
  f.time_us = 1000u * seq;
  f.usage_h = 250.0;
  f.phase = ehsa::core::Phase::kFlight;
  f.window_id = 9;
  f.channel_count = channels;
  for (std::size_t c = 0; c < channels; ++c) {
    f.value[c] = 1.0e5 * static_cast<double>(c) - 3.0;
    if (c % 2 == 0) f.valid |= ehsa::core::channel_bit(c);
  }
  std::vector<std::uint8_t> b(ehsa::link::kSensorFrameSize(channels));
  b.resize(ehsa::link::encode(f, seq, b.data(), b.size()));
  return b;
}

// Version 1 (the reference EHSA's nine named fields).
std::vector<std::uint8_t> sensor_v1(std::uint32_t seq, double dp, ehsa::core::Phase phase) {
  std::vector<std::uint8_t> b(ehsa::link::kSensorFrameSizeV1);
  b.resize(ehsa::link::encode_v1(ehsa_sample(seq, dp, phase), seq, b.data(), b.size()));
  return b;
}

std::vector<std::uint8_t> report(bool rul, std::uint32_t chains) {
  ehsa::engine::HealthReport r;
  r.time_us = 123456;
  r.usage_h = 400.0;
  r.chain_count = chains;
  for (std::uint32_t k = 0; k < chains; ++k) {
    ehsa::engine::ChainReport& c = r.chains[k];
    c.window_id = static_cast<std::uint16_t>(3 + k);
    c.feature_new = true;
    c.feature = 1.9e11 + static_cast<double>(k);
    c.feature_count = 200 + k;
    c.detector_state = ehsa::detect::DetectorState::kAlarm;
    c.alarm = true;
    c.prognosis_active = rul;
    c.rul_valid = rul;
    c.rul_median_h = rul ? 210.0 : std::numeric_limits<double>::infinity();
    c.rul_upper_h = std::numeric_limits<double>::infinity();
  }
  std::vector<std::uint8_t> b(ehsa::link::kReportFrameSize(chains));
  b.resize(ehsa::link::encode(r, 77, b.data(), b.size()));
  return b;
}

void put16(std::vector<std::uint8_t>& p, int v) {
  p.push_back(static_cast<std::uint8_t>(v & 0xff));
  p.push_back(static_cast<std::uint8_t>((v >> 8) & 0xff));
}

// Engine program (see fuzz_engine_step.cpp): `bits` BIT runs of `samples` frames with a spool
// triangle, each followed by an idle frame, then `features` features falling by one step each.
std::vector<std::uint8_t> program(int config, int bits, int samples, int features) {
  std::vector<std::uint8_t> p;
  p.push_back(static_cast<std::uint8_t>(config));
  for (int b = 0; b < bits; ++b) {
    for (int i = 0; i < samples; ++i) {
      p.push_back(0);                                        // op 0: BIT-like frame
      p.push_back(0);                                        // time step 1000 us
      p.push_back(static_cast<std::uint8_t>(1 | (b << 4)));  // kBit, bit id b
      const int tri = (i < samples / 2) ? -30000 + 120000 * i / samples
                                        : 90000 - 120000 * i / samples;
      put16(p, tri);
      put16(p, (i * 37) % 200 - 100);  // small dP noise
    }
    p.push_back(0);  // idle frame ends the BIT run
    p.push_back(0);
    p.push_back(static_cast<std::uint8_t>(b << 4));
    put16(p, 0);
    put16(p, 0);
  }
  for (int k = 0; k < features; ++k) {
    p.push_back(2);                                          // op 2: feature
    // usage += 2 h; healthy for the 20-feature baseline (+ the window), then falling.
    p.push_back(static_cast<std::uint8_t>(8 + (k < 25 ? (k % 3) : (k - 22))));
    p.push_back(3);                                          // op 3: continue prediction
  }
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = argc > 1 ? argv[1] : "tests/fuzz/corpus";
  const std::string dec = root + "/fuzz_frame_decoder/";
  write(dec + "sensor_bit", sensor(5, 4e6, ehsa::core::Phase::kBit));
  write(dec + "sensor_bit_window_end", sensor(6, 4e6, ehsa::core::Phase::kBit, true));
  write(dec + "sensor_flight", sensor(90000, -1e5, ehsa::core::Phase::kFlight));
  write(dec + "sensor_no_channels", sensor_wide(7, 0));
  write(dec + "sensor_64_channels", sensor_wide(8, 64));
  write(dec + "sensor_v1_bit", sensor_v1(5, 4e6, ehsa::core::Phase::kBit));
  write(dec + "report_rul", report(true, 1));
  write(dec + "report_no_rul", report(false, 1));
  write(dec + "report_four_chains", report(true, 4));
  auto truncated = sensor(1, 1.0, ehsa::core::Phase::kIdle);
  truncated.resize(50);
  write(dec + "sensor_truncated", truncated);
  const std::string eng = root + "/fuzz_engine_step/";
  write(eng + "small_bits_then_features", program(1, 4, 40, 30));
  write(eng + "small_features_only", program(1, 0, 0, 60));
  write(eng + "reference_one_bit", program(0, 1, 400, 5));
  return 0;
}
