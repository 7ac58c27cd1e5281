// Cross-platform determinism vectors (issue: onboard readiness, "the determinism test vectors
// recorded on x86-64 match on aarch64"). The engine is driven through the synthetic history of
// ehsa/eval/synthetic_history.hpp with eval::synthetic_engine_config(seed), exactly as
// test_engine.cpp drives it (step_feature, then the pending prediction run to completion), and
// every HealthReport field after each feature is compared with the file recorded on x86-64:
// reals as the hex of their IEEE-754 bits, so the comparison is bit-for-bit, not a tolerance.
// A few raw Rng outputs (u64, uniform, normal) are pinned too: if they differ, the engine
// cannot match either, and the first failing line says which layer broke.
//
// Why bit-identical is the claim (and not a tolerance): the core is built with
// -ffp-contract=off (no FMA contraction on aarch64, where GCC would contract by default),
// no -ffast-math, +,-,*,/ and sqrt are correctly rounded by IEEE-754 on both targets, and the
// only transcendental functions (exp, log in Rng::normal, the growth model and the history)
// come from glibc, whose exp/log are the same correctly-rounded-in-practice C code on x86-64
// and aarch64 (sysdeps/ieee754/dbl-64/e_exp.c, e_log.c; no x87, no target-specific asm).
//
// Re-recording (deliberate; review the diff, then commit it):
//   EHSA_DETERMINISM_RECORD=1 ./build/<dir>/tests/engine/test_determinism_vectors
// writes tests/golden/determinism_*.txt instead of comparing.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "engine_fixtures.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/eval/synthetic_clog.hpp"
#include "ehsa/eval/synthetic_history.hpp"

namespace {

using ehsa::core::Rng;
using ehsa::engine::HealthReport;
using ehsa::engine::PhmEngine;

std::string golden_path(const char* name) {
  return std::string(EHSA_SOURCE_DIR) + "/tests/golden/" + name;
}

bool recording() {
  const char* v = std::getenv("EHSA_DETERMINISM_RECORD");
  return v != nullptr && v[0] != '\0' && v[0] != '0';
}

std::uint64_t bits_of(double x) {
  std::uint64_t u = 0;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

// One named value of a vector line: integers in decimal, reals as 16 hex digits of their bits.
struct Field {
  std::string name;
  std::string text;
};

Field real(const char* name, double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, bits_of(x));
  return {name, buf};
}
Field integer(const char* name, std::uint64_t x) { return {name, std::to_string(x)}; }

std::vector<Field> report_fields(const HealthReport& r) {
  return {integer("time_us", r.time_us),
          real("usage_h", r.usage_h),
          integer("status", r.status),
          integer("frames_rejected", r.frames_rejected),
          integer("feature_new", r.chains[0].feature_new ? 1 : 0),
          real("feature", r.chains[0].feature),
          real("indicator", r.chains[0].indicator),
          integer("feature_count", r.chains[0].feature_count),
          integer("detector_state", static_cast<std::uint64_t>(r.chains[0].detector_state)),
          real("confidence", r.chains[0].confidence),
          integer("alarm", r.chains[0].alarm ? 1 : 0),
          real("alarm_usage_h", r.chains[0].alarm_usage_h),
          integer("prognosis_active", r.chains[0].prognosis_active ? 1 : 0),
          real("fault_mean", r.chains[0].fault_mean),
          real("fault_lower", r.chains[0].fault_lower),
          real("fault_upper", r.chains[0].fault_upper),
          real("growth_rate_mean", r.chains[0].growth_rate_mean),
          integer("rul_valid", r.chains[0].rul_valid ? 1 : 0),
          real("rul_mean_h", r.chains[0].rul_mean_h),
          real("rul_median_h", r.chains[0].rul_median_h),
          real("rul_lower_h", r.chains[0].rul_lower_h),
          real("rul_upper_h", r.chains[0].rul_upper_h),
          real("rul_beyond_horizon", r.chains[0].rul_beyond_horizon),
          real("rul_reference_usage_h", r.chains[0].rul_reference_usage_h)};
}

std::string join(const std::string& tag, const std::vector<Field>& fields) {
  std::string line = tag;
  for (const auto& f : fields) line += " " + f.name + "=" + f.text;
  return line;
}

// Lines of the engine run: per feature, the history point (input) then the report (output).
std::vector<std::string> engine_lines(std::uint64_t history_seed, std::uint64_t filter_seed) {
  ehsa::eval::SyntheticHistoryConfig hc;
  hc.seed = history_seed;
  const auto history = ehsa::eval::make_synthetic_history(hc);
  auto engine = std::make_unique<PhmEngine>();  // large object: on the heap in tests
  std::vector<std::string> lines;
  if (engine->init(ehsa::eval::synthetic_engine_config(filter_seed)) != ehsa::core::Status::kOk) {
    ADD_FAILURE() << "init failed";
    return lines;
  }
  HealthReport r;
  for (std::size_t k = 0; k < history.size(); ++k) {
    const auto& p = history[k];
    const auto s = engine->step_feature(p.usage_h, p.feature, r);
    ehsa::test::finish_prediction(*engine, r);
    const std::string idx = std::to_string(k);
    lines.push_back(join("in " + idx, {real("usage_h", p.usage_h), real("feature", p.feature),
                                       real("true_indicator", p.true_indicator)}));
    // The step's Status first, then every report field (no vector::insert: GCC 12 reports a
    // false -Wnull-dereference in its inlined reallocation).
    lines.push_back(join("out " + idx + " step_status=" + std::to_string(static_cast<int>(s)),
                         report_fields(r)));
  }
  return lines;
}

// Lines of a frame-driven run: BIT runs through step() (conditioning low-pass, derivatives,
// the pressure-gain regression), the same triangle spool sweep as test_engine.cpp's
// append_bit with Rng noise on dP; the report every 250th frame and at the end of each run.
std::vector<std::string> frame_lines() {
  auto engine = std::make_unique<PhmEngine>();
  std::vector<std::string> lines;
  if (engine->init(ehsa::eval::synthetic_engine_config(7)) != ehsa::core::Status::kOk) {
    ADD_FAILURE() << "init failed";
    return lines;
  }
  Rng rng(11, 2);
  HealthReport r;
  std::uint64_t time_us = 0;
  std::size_t k = 0;
  for (std::uint16_t bit = 1; bit <= 6; ++bit) {
    const double gain_pa_m = 2.0e11 * (1.0 - 0.02 * bit);
    const int n = 2000;
    for (int i = 0; i <= n; ++i, ++k) {
      ehsa::core::SensorFrame f = ehsa::test::ehsa_frame();
      f.time_us = (time_us += 1000);
      f.usage_h = 2.0 * bit;
      f.value[ehsa::core::kChPos] = 0.01;
      if (i < n) {  // the last frame is idle: the BIT ends when the phase leaves kBit
        const double phase = static_cast<double>(i) / n;
        const double tri = phase < 0.5 ? 4 * phase - 1 : 3 - 4 * phase;
        f.phase = ehsa::core::Phase::kBit;
        f.window_id = bit;
        f.value[ehsa::core::kChSpool] = 40e-6 * tri;
        f.value[ehsa::core::kChDp] = gain_pa_m * f.value[ehsa::core::kChSpool] + 2e4 * rng.normal();
      }
      const auto s = engine->step(f, r);
      if (i % 250 == 0 || i == n) {
        lines.push_back(join("frame " + std::to_string(k) +
                                 " step_status=" + std::to_string(static_cast<int>(s)),
                             report_fields(r)));
      }
    }
  }
  return lines;
}

// Lines of the clogging engine's run (ehsa/eval/synthetic_clog.hpp, shared with the Cortex-M7
// image): one per window, its inputs, calls, report and the filter's posterior of c.
struct ClogLines {
  std::vector<std::string> lines;
  ehsa::eval::SyntheticClogRun run;
  double last_true_clog = 0.0, last_clog_mean = 0.0;
  double mid_true_rul_h = 0.0, mid_rul_median_h = 0.0;  ///< at the first window from c = 0.5
};
ClogLines clog_lines() {
  ClogLines out;
  const ehsa::eval::SyntheticClogConfig config;
  const double eol_h = config.baseline_windows * config.baseline_step_h +
                       config.failure_clog * config.life_h;
  auto engine = std::make_unique<ehsa::engine::PhmClogEngine>();
  HealthReport r;
  struct Sink {
    std::vector<Field> fields;
    void field_u(const char* name, std::uint64_t v) { fields.push_back(integer(name, v)); }
    void field_r(const char* name, double x) { fields.push_back(real(name, x)); }
  };
  out.run = ehsa::eval::run_synthetic_clog(
      *engine, config, r, [](ehsa::eval::SyntheticClogCall, auto&& call) { return call(); },
      [&](std::uint32_t k, const ehsa::eval::SyntheticClogWindow& w,
          const ehsa::eval::SyntheticClogStep& st, const ehsa::engine::PhmClogEngine& e,
          const HealthReport& rep) {
        Sink sink;
        ehsa::eval::synthetic_clog_fields(w, st, e, rep, sink);
        out.lines.push_back(join("clog " + std::to_string(k), sink.fields));
        out.last_true_clog = w.clog;
        out.last_clog_mean = e.filter().mean(ehsa::prognosis::ClogGrowthModel::kC);
        if (out.mid_true_rul_h == 0.0 && w.clog >= 0.5 && rep.chains[0].rul_valid) {
          out.mid_true_rul_h = eol_h - w.usage_h;
          out.mid_rul_median_h = rep.chains[0].rul_median_h;
        }
      });
  return out;
}

std::vector<std::string> rng_lines() {
  std::vector<std::string> lines;
  const std::uint64_t seeds[][2] = {{1, 0}, {7, 0x5e11}, {0xdeadbeefULL, 3}};
  for (const auto& sd : seeds) {
    Rng r(sd[0], sd[1]);
    for (int i = 0; i < 8; ++i) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%016" PRIx64, r.next_u64());
      const double u = r.uniform(), uo = r.uniform_open(), n = r.normal(), n2 = r.normal();
      lines.push_back(join("rng " + std::to_string(sd[0]) + "/" + std::to_string(sd[1]) + "/" +
                               std::to_string(i),
                           {{"u64", buf}, real("uniform", u), real("uniform_open", uo),
                            real("normal", n), real("normal_spare", n2),
                            integer("below_1000", r.below(1000))}));
    }
  }
  return lines;
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    lines.push_back(line);
  }
  return lines;
}

void write_lines(const std::string& path, const std::string& header,
                 const std::vector<std::string>& lines) {
  std::ofstream out(path);
  out << header;
  for (const auto& l : lines) out << l << '\n';
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

// For a mismatching line: the first differing field and, for reals, the distance in ulps, so a
// failure under qemu tells whether it is one rounding (1 ulp) or a different computation.
std::string explain(const std::string& want, const std::string& got) {
  std::istringstream a(want), b(got);
  std::string fa, fb;
  while (a >> fa && b >> fb) {
    if (fa == fb) continue;
    const auto eq = fa.find('=');
    std::string msg = "first difference: expected " + fa + ", got " + fb;
    if (eq != std::string::npos && fa.size() == eq + 17 && fb.size() == fa.size()) {
      const std::uint64_t x = std::strtoull(fa.c_str() + eq + 1, nullptr, 16);
      const std::uint64_t y = std::strtoull(fb.c_str() + eq + 1, nullptr, 16);
      msg += " (" + std::to_string(x > y ? x - y : y - x) + " ulp apart if same sign)";
    }
    return msg;
  }
  return "lines differ in length";
}

void compare_or_record(const char* name, const std::string& header,
                       const std::vector<std::string>& got) {
  const std::string path = golden_path(name);
  if (recording()) {
    write_lines(path, header, got);
    std::printf("recorded %zu lines to %s\n", got.size(), path.c_str());
    return;
  }
  const auto want = read_lines(path);
  ASSERT_FALSE(want.empty()) << "missing or empty golden file " << path;
  ASSERT_EQ(want.size(), got.size()) << path;
  for (std::size_t i = 0; i < want.size(); ++i) {
    ASSERT_EQ(want[i], got[i]) << path << " line " << i << ": " << explain(want[i], got[i]);
  }
}

const char* kHeader =
    "# Recorded on x86-64 (Debian 12, GCC 12, glibc 2.36, -O2 -ffp-contract=off) by\n"
    "# tests/engine/test_determinism_vectors.cpp; reals are the hex of their IEEE-754 bits.\n";

}  // namespace

TEST(DeterminismVectorsTest, RngOutputsMatchTheRecordedBits) {
  compare_or_record("determinism_rng.txt", kHeader, rng_lines());
}

// History seed 3 with filter seed 7 is the reference run of test_engine.cpp: it detects the
// fault and runs ~ 200 RUL predictions, so the particle filter, the resampling, the growth
// model's exp and the RUL summary are all in the recorded bits.
TEST(DeterminismVectorsTest, EngineReportsOnTheSyntheticHistoryMatchTheRecordedBits) {
  const auto lines = engine_lines(3, 7);
  bool any_rul = false;
  for (const auto& l : lines) any_rul = any_rul || l.find(" rul_valid=1") != std::string::npos;
  EXPECT_TRUE(any_rul) << "the run never produced a RUL: the vectors would not cover prognosis";
  compare_or_record("determinism_engine_h3_f7.txt", kHeader, lines);
}

// The frame path: everything before the feature (filters, derivatives, regression) in bits.
TEST(DeterminismVectorsTest, EngineReportsOnBitFramesMatchTheRecordedBits) {
  const auto lines = frame_lines();
  std::size_t features = 0;
  for (const auto& l : lines) features += l.find(" feature_new=1") != std::string::npos;
  EXPECT_EQ(features, 6u) << "every BIT run must complete a feature, or the vectors miss it";
  compare_or_record("determinism_frames.txt", kHeader, lines);
}

// Seed 001's filter-clogging engine (PhmClogEngine) on a synthetic filter life of flight-window
// frames (ehsa/eval/synthetic_clog.hpp): the F_fo1 extractor with its viscosity reference, the
// detector to its alarm, the filter's updates on the h(c) likelihood, the RUL predictions to
// c = 0.9. The Cortex-M7 image prints the same lines (.ci/embedded compares them).
TEST(DeterminismVectorsTest, ClogEngineReportsOnFilterFramesMatchTheRecordedBits) {
  const ClogLines c = clog_lines();
  ASSERT_TRUE(c.run.initialized) << "the clog engine refused the scenario's configuration";
  EXPECT_EQ(c.run.frames_refused, 0u);
  EXPECT_EQ(c.run.windows, 119u);  // 30 baseline windows, 89 flights to c = 0.89
  EXPECT_EQ(c.run.features, c.run.windows) << "every window must give its feature";
  // The alarm after the 30 clean windows, before c = 0.1 (flight 10); it starts the filter, every
  // later window updates it, and every one of these windows completes its own prediction, so
  // the vectors cover the prior, the updates and the RUL.
  ASSERT_GE(c.run.first_alarm_window, 30);
  EXPECT_LT(c.run.first_alarm_window, 40);
  const std::uint32_t from_alarm = c.run.windows - static_cast<std::uint32_t>(c.run.first_alarm_window);
  EXPECT_EQ(c.run.filter_updates, from_alarm - 1u);
  EXPECT_EQ(c.run.predictions, from_alarm);
  // The chain's results make sense: c tracked to the end, the RUL at c = 0.5 within 20 %.
  EXPECT_NEAR(c.last_clog_mean, c.last_true_clog, 0.025);
  ASSERT_GT(c.mid_true_rul_h, 0.0);
  EXPECT_NEAR(c.mid_rul_median_h / c.mid_true_rul_h, 1.0, 0.2);
  compare_or_record("determinism_clog.txt", kHeader, c.lines);
}
