// Cost of the wire format (ehsa::link) per frame: what a 1 kHz link adds to each engine step
// on either side. Encode and decode of both frame types, the CRC-32 alone (bytes/second), and
// the receive-side sequencer.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/engine/health_report.hpp"
#include "ehsa/link/crc32.hpp"
#include "ehsa/link/frames.hpp"
#include "ehsa/link/sequencer.hpp"

namespace {

// The reference EHSA's nine channels (a version-2 frame of 120 bytes).
ehsa::core::SensorFrame bench_frame() {
  ehsa::core::EhsaSample f;
  f.time_us = 123456789;
  f.pos_m = 1e-3;
  f.spool_m = 2e-6;
  f.dp_pa = 3.1e6;
  f.usage_h = 250.0;
  f.phase = ehsa::core::Phase::kBit;
  return ehsa::core::pack(f);
}

void BM_LinkEncodeSensorFrame(benchmark::State& state) {
  ehsa::core::SensorFrame f = bench_frame();
  std::uint8_t buf[ehsa::link::kSensorFrameSize(ehsa::core::kEhsaChannelCount)];
  std::uint32_t seq = 0;
  for (auto _ : state) {
    f.time_us += 1000;
    benchmark::DoNotOptimize(ehsa::link::encode(f, seq++, buf, sizeof buf));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LinkEncodeSensorFrame);

void BM_LinkDecodeSensorFrame(benchmark::State& state) {
  std::uint8_t buf[ehsa::link::kSensorFrameSize(ehsa::core::kEhsaChannelCount)];
  (void)ehsa::link::encode(bench_frame(), 1, buf, sizeof buf);
  ehsa::link::SensorMessage m;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ehsa::link::decode(buf, sizeof buf, m));
    benchmark::DoNotOptimize(m);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LinkDecodeSensorFrame);

// A corrupted frame costs the same CRC pass as a good one: the flood case.
void BM_LinkRejectBadCrcSensorFrame(benchmark::State& state) {
  std::uint8_t buf[ehsa::link::kSensorFrameSize(ehsa::core::kEhsaChannelCount)];
  (void)ehsa::link::encode(bench_frame(), 1, buf, sizeof buf);
  buf[50] ^= 1u;
  ehsa::link::SensorMessage m;
  for (auto _ : state) benchmark::DoNotOptimize(ehsa::link::decode(buf, sizeof buf, m));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LinkRejectBadCrcSensorFrame);

void BM_LinkReportFrameRoundTrip(benchmark::State& state) {
  ehsa::engine::HealthReport r;
  r.time_us = 5;
  r.usage_h = 100.0;
  r.chain_count = 1;
  r.chains[0].feature_new = true;
  std::uint8_t buf[ehsa::link::kReportFrameSize(1)];
  ehsa::link::ReportMessage m;
  std::uint32_t seq = 0;
  for (auto _ : state) {
    (void)ehsa::link::encode(r, seq++, buf, sizeof buf);
    benchmark::DoNotOptimize(ehsa::link::decode(buf, sizeof buf, m));
    benchmark::DoNotOptimize(m);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LinkReportFrameRoundTrip);

void BM_LinkCrc32(benchmark::State& state) {
  std::vector<std::uint8_t> data(static_cast<std::size_t>(state.range(0)));
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 131u);
  for (auto _ : state) benchmark::DoNotOptimize(ehsa::link::crc32(data.data(), data.size()));
  state.SetBytesProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_LinkCrc32)->Arg(108)->Arg(156)->Arg(4096);

void BM_LinkSequencerClassify(benchmark::State& state) {
  ehsa::link::Sequencer s(ehsa::link::SequencerConfig{100000});
  std::uint32_t seq = 0;
  std::uint64_t t_us = 0;
  for (auto _ : state) {
    ++seq;
    t_us += 1000;
    benchmark::DoNotOptimize(s.classify(seq, t_us, t_us + 50));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LinkSequencerClassify);

}  // namespace
