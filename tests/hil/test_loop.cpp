// The HIL loop pieces that do not need a second process: report digest, health line, and the
// local loop's reproducibility.
#include "ehsa/hil/loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "ehsa/hil/settings.hpp"
#include "ehsa/link/crc32.hpp"
#include "ehsa/link/frames.hpp"

namespace {

using ehsa::engine::HealthReport;
using ehsa::hil::ReportDigest;

TEST(ReportDigestTest, IsTheCrcOfTheFramesWithoutTheirOwnCrcs) {
  HealthReport a, b;
  a.time_us = 1;
  a.chain_count = b.chain_count = 1;
  b.time_us = 2;
  b.chains[0].feature = 3.5;
  // Independent computation: concatenate the encodings minus the 4 CRC bytes, CRC once.
  std::vector<std::uint8_t> all;
  for (auto [r, seq] : {std::pair<HealthReport, std::uint32_t>{a, 0}, {b, 1}}) {
    std::uint8_t f[ehsa::link::kReportFrameSize(1)];
    ASSERT_EQ(ehsa::link::encode(r, seq, f, sizeof f), sizeof f);
    all.insert(all.end(), f, f + sizeof f - ehsa::link::kCrcSize);
  }
  ReportDigest d;
  d.add(a, 0);
  d.add(b, 1);
  EXPECT_EQ(d.value(), ehsa::link::crc32(all.data(), all.size()));
}

TEST(ReportDigestTest, ChangesWithOneBitOfOneReportAndWithTheSequence) {
  HealthReport r;
  r.chain_count = 1;
  r.chains[0].rul_mean_h = 100.0;
  ReportDigest base, other_value, other_seq;
  base.add(r, 5);
  other_seq.add(r, 6);
  r.chains[0].rul_mean_h = std::nextafter(100.0, 200.0);  // one ulp
  other_value.add(r, 5);
  EXPECT_NE(base.value(), other_value.value());
  EXPECT_NE(base.value(), other_seq.value());
}

TEST(HealthLineTest, ShowsRulIntervalInfinityAndTruth) {
  HealthReport r;
  r.usage_h = 250.0;
  r.chains[0].feature = 2.5e12;
  r.chains[0].rul_valid = true;
  r.chains[0].rul_median_h = 40.0;
  r.chains[0].rul_lower_h = 10.0;
  r.chains[0].rul_upper_h = INFINITY;
  ehsa::hil::FlightPlan truth;
  truth.index = 49;
  truth.k1_m3_s_pa = 1e-13;
  truth.true_rul_h = 23.5;
  const std::string with = ehsa::hil::health_line(r, &truth);
  EXPECT_EQ(with.rfind("flight   50 usage    250.0 h", 0), 0u) << with;
  EXPECT_NE(with.find("RUL 40.0 h [10.0, inf]"), std::string::npos) << with;
  EXPECT_NE(with.find("| truth k1 1.000e-13 m^3/(s Pa) RUL 23.5 h"), std::string::npos) << with;
  r.chains[0].rul_valid = false;
  const std::string without = ehsa::hil::health_line(r, nullptr);
  EXPECT_EQ(without.rfind("usage ", 0), 0u) << without;
  EXPECT_NE(without.find("RUL -"), std::string::npos) << without;
  EXPECT_EQ(without.find("truth"), std::string::npos) << without;
}

ehsa::hil::RunResult local_run(std::uint64_t seed, std::uint64_t* expected_frames = nullptr) {
  ehsa::hil::LifeConfig life = ehsa::hil::load_life_config({});
  life.k1_healthy_m3_s_pa = ehsa::plant::EhsaParams{}.leakage.k1_m3_s_pa;
  life.k1_failure_m3_s_pa = 1e-13;
  life.flights = 3;
  life.healthy_flights = 2;
  life.seed = seed;
  ehsa::hil::LifeSource src(ehsa::plant::EhsaParams{}, life);
  if (expected_frames != nullptr) *expected_frames = src.total_frames();
  auto engine = std::make_unique<ehsa::engine::PhmEngine>();
  // Any positive threshold: the test is about reproducibility, not detection.
  ehsa::engine::FailureThreshold failure;  // crisp, in feature units
  failure.mean = failure.lower = failure.upper = 1e12;
  const ehsa::core::Status s =
      engine->init(ehsa::hil::hil_engine_config(life, failure, 0.0, seed));
  EXPECT_EQ(s, ehsa::core::Status::kOk) << ehsa::core::to_string(s);
  ehsa::hil::RunConfig rc;
  rc.print_health = false;
  return ehsa::hil::run(rc, &src, engine.get());
}

TEST(LocalLoopTest, GivesBitIdenticalReportsForTheSameSeed) {
  std::uint64_t frames = 0;
  const auto a = local_run(5, &frames), b = local_run(5), c = local_run(6);
  EXPECT_EQ(a.frames, frames);
  EXPECT_EQ(a.reports, a.frames);
  EXPECT_EQ(a.features, 3u);  // one pressure-gain feature per BIT
  EXPECT_EQ(a.report_digest, b.report_digest);
  EXPECT_NE(a.report_digest, c.report_digest);
  EXPECT_EQ(a.stats.iterations(), a.frames);
  EXPECT_EQ(a.pacer.deadline_misses(), 0u);  // as fast as possible: nothing can be missed
}

// The summary's timing block: jitter and deadline misses only when this side paces the loop.
std::string summary_text(ehsa::hil::Mode mode, bool realtime) {
  ehsa::hil::RunConfig rc;
  rc.mode = mode;
  rc.realtime = realtime;
  ehsa::hil::RunResult r;
  char* buf = nullptr;
  std::size_t len = 0;
  std::FILE* f = open_memstream(&buf, &len);
  if (f == nullptr) return {};
  ehsa::hil::print_summary(f, rc, r, nullptr);
  std::fclose(f);
  std::string text(buf, len);
  std::free(buf);
  return text;
}

TEST(SummaryTest, PrintsJitterAndDeadlineMissesOnlyWhenPaced) {
  using ehsa::hil::Mode;
  for (Mode m : {Mode::kLocal, Mode::kRig}) {
    const std::string fast = summary_text(m, false);
    EXPECT_NE(fast.find("loop period"), std::string::npos) << fast;
    EXPECT_EQ(fast.find("\n  jitter "), std::string::npos) << fast;
    EXPECT_EQ(fast.find("\n  deadline misses "), std::string::npos) << fast;
    const std::string paced = summary_text(m, true);
    EXPECT_NE(paced.find("\n  jitter "), std::string::npos) << paced;
    EXPECT_NE(paced.find("\n  deadline misses "), std::string::npos) << paced;
  }
  for (bool realtime : {false, true}) {
    const std::string ext = summary_text(Mode::kExternal, realtime);
    EXPECT_EQ(ext.find("\n  jitter "), std::string::npos) << ext;
    EXPECT_EQ(ext.find("\n  deadline misses "), std::string::npos) << ext;
  }
}

}  // namespace
