// Minimal bare-metal image for a Cortex-M7 (cmake/toolchains/cortex-m7.cmake): the PHM engine
// in the reference configuration (N = 1000 particles, eval::synthetic_engine_config(7)) and seed
// 001's filter-clogging engine (PhmClogEngine, N = 500, eval::synthetic_clog_engine_config()),
// each in static storage, driven by engine step loops:
//   1. six BIT runs of 2001 frames through PhmEngine::step (conditioning, pressure gain),
//   2. re-init, then the whole synthetic feature history (history seed 3, up to its end of
//      life) through step_feature with each pending RUL prediction run to completion (PF
//      update plus prediction slices);
//   3. the clogging engine on the synthetic filter life of ehsa/eval/synthetic_clog.hpp: 119
//      flight windows of 2000 frames through step() and end_window() (F_fo1, detector, the
//      filter on c and its rate), each window's prediction run to completion;
//   4. the history of 2. again with resampling after every update (the filter's worst case),
//      for the cost figures only.
// Every engine call is counted in instructions (cycle_counter.h: SysTick under qemu's
// -icount shift=0, calibrated on a loop of known length) and the "cost" lines report, per kind
// of call, the largest and mean counts, the longest call against the configuration's cycle
// budget (call_budget.hpp), the cost model's coefficients as measured here against the values
// the configuration assumes, and how many calls the longest prediction took; the "cost clog"
// lines the same per-kind counts and the longest call of the clogging engine (whose
// configuration has no cycle budget).
// Every line of tests/golden/determinism_{frames,engine_h3_f7,clog}.txt (recorded on x86-64
// with glibc) is printed through semihosting in exactly that format: the frame reports, per
// feature the history point ("in") and the report ("out"), and per clogging window its line
// ("clog", the fields of eval::synthetic_clog_fields()), so .ci/embedded compares the whole
// vectors, line for line, the target's bits with the host's (newlib's libm instead of glibc's).
// No heap, no stdio, no exceptions: the link map is checked for malloc/free/new/delete and the
// unwinder by .ci/embedded.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/engine/phm_engine.hpp"
// The clogging scenario (configuration, frames, driver and line fields), allocation-free.
#include "ehsa/eval/synthetic_clog.hpp"
// Only the header's configuration and closed forms (synthetic_engine_config,
// SyntheticHistoryConfig, synthetic_eol_h); its std::vector generator is not used here.
#include "ehsa/eval/synthetic_history.hpp"
#include "cycle_counter.h"
#include "semihosting.h"

namespace {

using ehsa::engine::HealthReport;
using ehsa::engine::PhmClogEngine;
using ehsa::engine::PhmEngine;

// A trivially destructible engine needs no atexit registration (nothing of the C library's
// exit machinery is linked); this is what lets it live in .bss.
static_assert(std::is_trivially_destructible_v<PhmEngine>, "engine must not need atexit");
static_assert(std::is_trivially_destructible_v<PhmClogEngine>, "engine must not need atexit");
PhmEngine g_engine;
PhmClogEngine g_clog_engine;

// Line buffer and formatting without stdio (newlib's printf family may allocate). A line that
// does not fit (with its '\n' and '\0') is cut and fails the run (g_line_cut) rather than
// silently differ from the golden file.
char g_line[1024];
std::size_t g_len = 0;
bool g_line_cut = false;

void put_char(char c) {
  if (g_len + 2 < sizeof g_line) g_line[g_len++] = c;
  else g_line_cut = true;
}
void put(const char* s) {
  while (*s != '\0') put_char(*s++);
}
void put_u(std::uint64_t v) {
  char buf[24];
  int n = 0;
  do {
    buf[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  while (n > 0) put_char(buf[--n]);
}
void put_hex(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  for (int k = 15; k >= 0; --k) {
    const unsigned d = static_cast<unsigned>((b >> (4 * k)) & 0xFu);
    put_char(static_cast<char>(d < 10 ? '0' + d : 'a' + d - 10));
  }
}
void field_u(const char* name, std::uint64_t v) {
  put(" ");
  put(name);
  put("=");
  put_u(v);
}
void field_r(const char* name, double x) {
  put(" ");
  put(name);
  put("=");
  put_hex(x);
}
void flush() {
  g_line[g_len++] = '\n';
  g_line[g_len] = '\0';
  ehsa_semihost_write0(g_line);
  g_len = 0;
}

// Same fields, order and names as report_fields() in tests/engine/test_determinism_vectors.cpp.
void put_report(const HealthReport& r) {
  field_u("time_us", r.time_us);
  field_r("usage_h", r.usage_h);
  field_u("status", r.status);
  field_u("frames_rejected", r.frames_rejected);
  field_u("feature_new", r.chains[0].feature_new ? 1 : 0);
  field_r("feature", r.chains[0].feature);
  field_r("indicator", r.chains[0].indicator);
  field_u("feature_count", r.chains[0].feature_count);
  field_u("detector_state", static_cast<std::uint64_t>(r.chains[0].detector_state));
  field_r("confidence", r.chains[0].confidence);
  field_u("alarm", r.chains[0].alarm ? 1 : 0);
  field_r("alarm_usage_h", r.chains[0].alarm_usage_h);
  field_u("prognosis_active", r.chains[0].prognosis_active ? 1 : 0);
  field_r("fault_mean", r.chains[0].fault_mean);
  field_r("fault_lower", r.chains[0].fault_lower);
  field_r("fault_upper", r.chains[0].fault_upper);
  field_r("growth_rate_mean", r.chains[0].growth_rate_mean);
  field_u("rul_valid", r.chains[0].rul_valid ? 1 : 0);
  field_r("rul_mean_h", r.chains[0].rul_mean_h);
  field_r("rul_median_h", r.chains[0].rul_median_h);
  field_r("rul_lower_h", r.chains[0].rul_lower_h);
  field_r("rul_upper_h", r.chains[0].rul_upper_h);
  field_r("rul_beyond_horizon", r.chains[0].rul_beyond_horizon);
  field_r("rul_reference_usage_h", r.chains[0].rul_reference_usage_h);
}

// Instruction counts of engine calls. SysTick ticks are converted with the calibrated
// instructions per tick (40 under qemu's 25 MHz CPU clock at -icount shift=0).
std::uint64_t g_insns_per_tick = 0;
bool g_vectors = true;  // false: the cost-only pass prints no vector lines

struct CallCost {
  std::uint64_t calls = 0, max_insns = 0, sum_insns = 0;
  void add(std::uint64_t insns) {
    ++calls;
    sum_insns += insns;
    if (insns > max_insns) max_insns = insns;
  }
};
CallCost g_cost_step, g_cost_feature, g_cost_continue;
// Coefficients of the cost model (call_budget.hpp), measured. Fixed: the largest call that did
// no filter update and no prediction. Per step: the largest full slice (a call that only
// predicted, budget particle-steps) less the measured fixed cost, per particle-step. Per
// particle: the largest updating call less the measured fixed and slice costs, per particle
// (computed at the end from the logged updating calls).
std::uint64_t g_fixed_max = 0;
double g_per_step_max = 0.0;
constexpr std::size_t kUpdateLog = 1024;
std::uint64_t g_update_insns[kUpdateLog];
std::uint32_t g_update_steps[kUpdateLog];
std::size_t g_updates_logged = 0;
std::uint64_t g_calls_this_prediction = 0, g_calls_per_prediction_max = 0;

template <class F>
ehsa::core::Status timed(CallCost& cost, HealthReport& r, F&& call) {
  const std::uint32_t t0 = ehsa_cycles_now();
  const ehsa::core::Status s = call();
  const std::uint64_t insns = ehsa_cycles_elapsed(t0, ehsa_cycles_now()) * g_insns_per_tick;
  cost.add(insns);
  const std::uint32_t budget = g_engine.prediction_budget_in_use();
  const bool updated = r.chains[0].feature_new && r.chains[0].prognosis_active;
  if (!updated && r.prediction_steps == 0 && insns > g_fixed_max) g_fixed_max = insns;
  if (!updated && r.prediction_steps == budget) {
    const double per_step = (static_cast<double>(insns) - static_cast<double>(g_fixed_max)) / budget;
    if (per_step > g_per_step_max) g_per_step_max = per_step;
  }
  if (updated) {
    if (g_updates_logged < kUpdateLog) {
      g_update_insns[g_updates_logged] = insns;
      g_update_steps[g_updates_logged++] = r.prediction_steps;
    }
    g_calls_this_prediction = 0;
  }
  if (r.prediction_steps > 0) ++g_calls_this_prediction;
  if (g_calls_this_prediction > g_calls_per_prediction_max)
    g_calls_per_prediction_max = g_calls_this_prediction;
  return s;
}

// The BIT runs of frame_lines() in test_determinism_vectors.cpp.
bool run_frames(HealthReport& r) {
  if (g_engine.init(ehsa::eval::synthetic_engine_config(7)) != ehsa::core::Status::kOk) return false;
  ehsa::core::Rng rng(11, 2);
  std::uint64_t time_us = 0;
  std::size_t k = 0;
  for (std::uint16_t bit = 1; bit <= 6; ++bit) {
    const double gain_pa_m = 2.0e11 * (1.0 - 0.02 * bit);
    const int n = 2000;
    for (int i = 0; i <= n; ++i, ++k) {
      ehsa::core::SensorFrame f = ehsa::core::pack(ehsa::core::EhsaSample{});
      f.time_us = (time_us += 1000);
      f.usage_h = 2.0 * bit;
      f.value[ehsa::core::kChPos] = 0.01;
      if (i < n) {
        const double phase = static_cast<double>(i) / n;
        const double tri = phase < 0.5 ? 4 * phase - 1 : 3 - 4 * phase;
        f.phase = ehsa::core::Phase::kBit;
        f.window_id = bit;
        f.value[ehsa::core::kChSpool] = 40e-6 * tri;
        f.value[ehsa::core::kChDp] = gain_pa_m * f.value[ehsa::core::kChSpool] + 2e4 * rng.normal();
      }
      const auto s = timed(g_cost_step, r, [&] { return g_engine.step(f, r); });
      if (i % 250 == 0 || i == n) {
        put("frame ");
        put_u(k);
        field_u("step_status", static_cast<std::uint64_t>(s));
        put_report(r);
        flush();
      }
    }
  }
  return true;
}

// The feature history of make_synthetic_history() (same arithmetic, one point at a time), run
// as engine_lines(3, 7) runs it.
bool run_features(HealthReport& r, bool resample_every_update) {
  ehsa::engine::EngineConfig config = ehsa::eval::synthetic_engine_config(7);
  if (resample_every_update) config.chains[0].filter.policy = ehsa::prognosis::ResamplingPolicy::kEveryStep;
  if (g_engine.init(config) != ehsa::core::Status::kOk) return false;
  ehsa::eval::SyntheticHistoryConfig c;
  c.seed = 3;
  ehsa::core::Rng rng(c.seed, 0x5e11);
  const double onset_h = c.healthy_flights * c.hours_per_flight;
  const double eol_h = ehsa::eval::synthetic_eol_h(c);
  int predictions = 0;
  for (int k = 1;; ++k) {
    const double t = k * c.hours_per_flight;
    if (t >= eol_h) break;
    const double d =
        t <= onset_h ? 0.0 : c.initial_indicator * std::exp(c.growth_per_h * (t - onset_h));
    const double feature =
        c.healthy_feature * (1.0 - d) * (1.0 + c.noise_relative_sd * rng.normal());
    if (g_vectors) {
      put("in ");
      put_u(static_cast<std::uint64_t>(k - 1));
      field_r("usage_h", t);
      field_r("feature", feature);
      field_r("true_indicator", d);
      flush();
    }
    const auto s = timed(g_cost_feature, r, [&] { return g_engine.step_feature(t, feature, r); });
    for (int i = 0; i < 10000 && (r.status & ehsa::engine::kHealthPredictionPending); ++i) {
      (void)timed(g_cost_continue, r, [&] { return g_engine.continue_prediction(r); });
    }
    if (r.chains[0].rul_valid && r.chains[0].rul_reference_usage_h == t) ++predictions;
    if (g_vectors) {
      put("out ");
      put_u(static_cast<std::uint64_t>(k - 1));
      field_u("step_status", static_cast<std::uint64_t>(s));
      put_report(r);
      flush();
    }
  }
  return predictions > 0;  // the vectors must cover prognosis
}

// The clogging engine on the synthetic filter life, as clog_lines() in
// test_determinism_vectors.cpp runs it (same driver, same fields), every call timed.
CallCost g_clog_cost[3];  // by eval::SyntheticClogCall
std::uint64_t g_clog_update_max = 0;  // the longest end_window() that updated the filter

bool run_clog() {
  HealthReport r;  // a fresh report, as the test's
  struct Sink {
    void field_u(const char* name, std::uint64_t v) const { ::field_u(name, v); }
    void field_r(const char* name, double x) const { ::field_r(name, x); }
  };
  const auto run = ehsa::eval::run_synthetic_clog(
      g_clog_engine, ehsa::eval::SyntheticClogConfig{}, r,
      [&](ehsa::eval::SyntheticClogCall kind, auto&& call) {
        const std::uint32_t t0 = ehsa_cycles_now();
        const ehsa::core::Status s = call();
        const std::uint64_t insns = ehsa_cycles_elapsed(t0, ehsa_cycles_now()) * g_insns_per_tick;
        g_clog_cost[static_cast<int>(kind)].add(insns);
        if (kind == ehsa::eval::SyntheticClogCall::kEndWindow && r.chains[0].feature_new &&
            r.chains[0].prognosis_active && insns > g_clog_update_max)
          g_clog_update_max = insns;
        return s;
      },
      [&](std::uint32_t k, const ehsa::eval::SyntheticClogWindow& w,
          const ehsa::eval::SyntheticClogStep& st, const PhmClogEngine& e, const HealthReport& rep) {
        put("clog ");
        put_u(k);
        Sink sink;
        ehsa::eval::synthetic_clog_fields(w, st, e, rep, sink);
        flush();
      });
  // The vectors must cover detection and prognosis (the test checks the same run in detail).
  return run.initialized && run.frames_refused == 0 && run.first_alarm_window >= 0 &&
         run.filter_updates > 0 && run.predictions > 0;
}

void print_cost(const char* kind, const CallCost& c, const char* tag = "cost call kind=") {
  put(tag);
  put(kind);
  field_u("calls", c.calls);
  field_u("max_insns", c.max_insns);
  field_u("mean_insns", c.calls ? c.sum_insns / c.calls : 0);
  flush();
}

void print_costs() {
  const ehsa::engine::EngineConfig& c = g_engine.config();
  const ehsa::engine::CallCostModel& m = c.call_cost;
  put("cost calibration");
  field_u("insns_per_tick", g_insns_per_tick);
  flush();
  print_cost("step", g_cost_step);
  print_cost("step_feature", g_cost_feature);
  print_cost("continue_prediction", g_cost_continue);
  std::uint64_t longest = g_cost_step.max_insns;
  if (g_cost_feature.max_insns > longest) longest = g_cost_feature.max_insns;
  if (g_cost_continue.max_insns > longest) longest = g_cost_continue.max_insns;
  put("cost longest");
  field_u("insns", longest);
  field_u("call_cycle_budget", c.call_cycle_budget);
  field_u("prediction_budget_in_use", g_engine.prediction_budget_in_use());
  flush();
  double update_per_particle = 0.0;
  for (std::size_t i = 0; i < g_updates_logged; ++i) {
    const double u = (static_cast<double>(g_update_insns[i]) - static_cast<double>(g_fixed_max) -
                      g_per_step_max * g_update_steps[i]) /
                     c.chains[0].filter.particle_count;
    if (u > update_per_particle) update_per_particle = u;
  }
  put("cost model");
  field_u("fixed_measured", g_fixed_max);
  field_u("fixed_configured", m.fixed_cycles);
  field_u("update_per_particle_measured", static_cast<std::uint64_t>(update_per_particle + 0.999));
  field_u("update_per_particle_configured", m.update_cycles_per_particle);
  field_u("per_step_measured", static_cast<std::uint64_t>(g_per_step_max + 0.999));
  field_u("per_step_configured", m.prediction_cycles_per_step);
  flush();
  put("cost prediction");
  field_u("calls_max", g_calls_per_prediction_max);
  field_u("calls_bound", ehsa::engine::prediction_calls(c.chains[0].filter.particle_count,
                                                        c.chains[0].horizon_steps,
                                                        g_engine.prediction_budget_in_use()));
  field_u("frame_us", static_cast<std::uint64_t>(1e6 / c.sample_hz + 0.5));
  flush();
}

void print_clog_costs() {
  print_cost("step", g_clog_cost[0], "cost clog kind=");
  print_cost("end_window", g_clog_cost[1], "cost clog kind=");
  print_cost("continue_prediction", g_clog_cost[2], "cost clog kind=");
  std::uint64_t longest = 0;
  for (const CallCost& c : g_clog_cost)
    if (c.max_insns > longest) longest = c.max_insns;
  const ehsa::engine::EngineConfig& c = g_clog_engine.config();
  put("cost clog_longest");
  field_u("insns", longest);
  field_u("updating_end_window_insns", g_clog_update_max);
  field_u("call_cycle_budget", c.call_cycle_budget);
  field_u("prediction_budget_in_use", g_clog_engine.prediction_budget_in_use());
  field_u("particles", c.chains[0].filter.particle_count);
  field_u("engine_bytes", sizeof(PhmClogEngine));
  flush();
}

}  // namespace

int main() {
  HealthReport r{};
  ehsa_semihost_write0("ehsa-baremetal: start\n");
  ehsa_cycles_start();
  // Calibration: a loop of 2 x 10^6 instructions (subs + bne per turn).
  const std::uint32_t ticks = ehsa_cycles_loop(1000000u);
  if (ticks == 0) return 1;
  g_insns_per_tick = (2000000u + ticks / 2) / ticks;
  if (!run_frames(r)) return 1;
  if (!run_features(r, false)) return 1;
  if (!run_clog()) return 1;
  g_vectors = false;
  if (!run_features(r, true)) return 1;
  print_costs();
  print_clog_costs();
  if (g_line_cut) {
    ehsa_semihost_write0("ehsa-baremetal: a line did not fit its buffer\n");
    return 1;
  }
  ehsa_semihost_write0("ehsa-baremetal: done\n");
  return 0;
}
