// Writes the seed corpora of the fuzz targets (tests/fuzz/corpus/<target>/): valid frames from
// the real encoder (so the fuzzer starts past the CRC), and engine programs that run BIT
// sequences and feature histories far enough to reach detection and prognosis. The committed
// corpora were produced by
//   ./build/h6-fuzz/fuzz_make_seeds tests/fuzz/corpus
// (the config loader's seeds are hand-written YAML: config/ehsa_reference.yaml and variants).
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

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

std::vector<std::uint8_t> sensor(std::uint32_t seq, double dp, ehsa::core::Phase phase) {
  ehsa::core::SensorFrame f;
  f.time_us = 1000u * seq;
  f.dp_pa = dp;
  f.spool_m = dp / 2e11;
  f.phase = phase;
  f.bit_id = 3;
  f.usage_h = 12.5;
  std::vector<std::uint8_t> b(ehsa::link::kSensorFrameSize);
  (void)ehsa::link::encode(f, seq, b.data(), b.size());
  return b;
}

std::vector<std::uint8_t> report(bool rul) {
  ehsa::engine::HealthReport r;
  r.time_us = 123456;
  r.usage_h = 400.0;
  r.feature_new = true;
  r.feature = 1.9e11;
  r.feature_count = 200;
  r.detector_state = ehsa::detect::DetectorState::kAlarm;
  r.alarm = true;
  r.prognosis_active = rul;
  r.rul_valid = rul;
  r.rul_median_h = rul ? 210.0 : std::numeric_limits<double>::infinity();
  r.rul_upper_h = std::numeric_limits<double>::infinity();
  std::vector<std::uint8_t> b(ehsa::link::kReportFrameSize);
  (void)ehsa::link::encode(r, 77, b.data(), b.size());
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
  write(dec + "sensor_flight", sensor(90000, -1e5, ehsa::core::Phase::kFlight));
  write(dec + "report_rul", report(true));
  write(dec + "report_no_rul", report(false));
  auto truncated = sensor(1, 1.0, ehsa::core::Phase::kIdle);
  truncated.resize(50);
  write(dec + "sensor_truncated", truncated);
  const std::string eng = root + "/fuzz_engine_step/";
  write(eng + "small_bits_then_features", program(1, 4, 40, 30));
  write(eng + "small_features_only", program(1, 0, 0, 60));
  write(eng + "reference_one_bit", program(0, 1, 400, 5));
  return 0;
}
