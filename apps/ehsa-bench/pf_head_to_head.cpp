// ehsa-pf-h2h: our particle filter and predictor on a measurement file, for the head-to-head
// with ProgPy (tools/bench/progpy_head_to_head.py, issue 15). The model is the issue's
// workload: x <- x exp(a dt), a a random walk, z = x + N(0, sigma), failure at x >= 1, with
// the benchmarks' numbers (synthetic_workload.hpp). Every measurement is one update;
// after the ones at the --rul-at times a 512-step prediction runs (dt of the file). Prints one
// JSON object: CPU seconds of all updates and of each prediction (the best of --repeat runs,
// the same seed every run), and the RUL mean and median at each --rul-at time.
//
// usage: ehsa-pf-h2h --measurements FILE --particles N [--policy every|ess]
//                    [--scheme residual|systematic] [--seed S] [--repeat R] [--rul-at T,T,...]
// FILE: lines "t z" (time, measurement), t increasing by a constant dt; '#' starts a comment.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ehsa/prognosis/growth_model.hpp"
#include "ehsa/prognosis/particle_filter.hpp"
#include "ehsa/prognosis/predictor.hpp"
#include "synthetic_workload.hpp"

namespace {

using ehsa::core::Status;
using namespace ehsa::prognosis;

constexpr std::size_t kCapacity = 1000000;  // the N = 10^6 reference
ParticleFilter<GrowthModel, kCapacity> g_filter;  // static storage: every buffer inline
Predictor<GrowthModel, kCapacity, 512> g_predictor;

[[noreturn]] void fail(const std::string& msg) {
  std::fprintf(stderr, "ehsa-pf-h2h: %s\n", msg.c_str());
  std::exit(2);
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Sample {
  double t, z;
};

std::vector<Sample> read_measurements(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path + ": cannot open (" + std::strerror(errno) + ")");
  std::vector<Sample> out;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    const std::string body = line.substr(0, line.find('#'));
    if (body.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream ss(body);
    Sample s{};
    std::string extra;
    if (!(ss >> s.t >> s.z) || (ss >> extra) || !std::isfinite(s.t) || !std::isfinite(s.z))
      fail(path + ":" + std::to_string(lineno) + ": expected two finite numbers 't z', got '" +
           body + "'");
    if (!out.empty() && !(s.t > out.back().t))
      fail(path + ":" + std::to_string(lineno) + ": t = " + std::to_string(s.t) +
           " does not increase (previous " + std::to_string(out.back().t) + ")");
    out.push_back(s);
  }
  if (out.size() < 2) fail(path + ": needs at least two measurements");
  return out;
}

std::size_t parse_count(const char* key, const char* v, std::size_t lo, std::size_t hi) {
  char* end = nullptr;
  const unsigned long long x = std::strtoull(v, &end, 10);
  if (end == v || *end != '\0' || x < lo || x > hi)
    fail(std::string(key) + " = '" + v + "': expected an integer in [" + std::to_string(lo) +
         ", " + std::to_string(hi) + "]");
  return static_cast<std::size_t>(x);
}

}  // namespace

int main(int argc, char** argv) {
  std::string path;
  std::size_t n = 0, repeat = 1;
  std::uint64_t seed = 42;
  FilterConfig fc;
  fc.scheme = ResamplingScheme::kResidual;
  fc.policy = ResamplingPolicy::kEveryStep;
  std::vector<double> rul_at;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (i + 1 >= argc) fail(key + ": missing value");
    const char* v = argv[++i];
    if (key == "--measurements") {
      path = v;
    } else if (key == "--particles") {
      n = parse_count("--particles", v, 1, kCapacity);
    } else if (key == "--repeat") {
      repeat = parse_count("--repeat", v, 1, 1000);
    } else if (key == "--seed") {
      seed = parse_count("--seed", v, 0, ~0ull >> 1);
    } else if (key == "--policy") {
      const std::string p = v;
      if (p == "every") fc.policy = ResamplingPolicy::kEveryStep;
      else if (p == "ess") fc.policy = ResamplingPolicy::kWhenEssBelow;
      else fail("--policy = '" + p + "': expected every or ess");
    } else if (key == "--scheme") {
      const std::string p = v;
      if (p == "residual") fc.scheme = ResamplingScheme::kResidual;
      else if (p == "systematic") fc.scheme = ResamplingScheme::kSystematic;
      else fail("--scheme = '" + p + "': expected residual or systematic");
    } else if (key == "--rul-at") {
      std::stringstream ss(v);
      std::string item;
      while (std::getline(ss, item, ',')) {
        char* end = nullptr;
        const double t = std::strtod(item.c_str(), &end);
        if (end == item.c_str() || *end != '\0' || !std::isfinite(t))
          fail("--rul-at item '" + item + "': expected a finite time");
        rul_at.push_back(t);
      }
    } else {
      fail("unknown option " + key);
    }
  }
  if (path.empty() || n == 0) fail("--measurements and --particles are required");
  const std::vector<Sample> z = read_measurements(path);
  const double dt = z[1].t - z[0].t;
  fc.particle_count = n;
  fc.seed = seed;
  const GrowthModel model = ehsa::bench::synthetic_model();
  PredictionConfig pc;
  if (pc.hazard.set_uniform(1.0, 1.0) != Status::kOk) fail("hazard zone refused");
  pc.dt = dt;
  pc.horizon_steps = 512;
  pc.summary.histogram_bin_width = 5.0;
  pc.summary.histogram_bins = 64;

  double best_update = 1e300, best_predict = 1e300;
  std::vector<double> rul_mean(rul_at.size()), rul_median(rul_at.size());
  for (std::size_t r = 0; r < repeat; ++r) {
    if (g_filter.init(model, fc) != Status::kOk) fail("filter init refused");
    double t_update = 0.0, t_predict = 0.0;
    std::size_t next_rul = 0;
    double prev_t = z[0].t - dt;  // the prior is at one step before the first measurement
    for (const Sample& s : z) {
      const double t0 = cpu_seconds();
      const Status st = g_filter.update(s.z, s.t - prev_t);
      t_update += cpu_seconds() - t0;
      prev_t = s.t;
      if (st != Status::kOk) fail("update at t = " + std::to_string(s.t) + " failed");
      if (next_rul < rul_at.size() && std::fabs(s.t - rul_at[next_rul]) < 0.5 * dt) {
        const double p0 = cpu_seconds();
        const Status ps = g_predictor.predict(g_filter, pc);
        t_predict = cpu_seconds() - p0;  // the last one: the workload's final prediction
        if (ps != Status::kOk) fail("prediction at t = " + std::to_string(s.t) + " failed");
        rul_mean[next_rul] = g_predictor.rul().mean;
        rul_median[next_rul] = g_predictor.rul().median;
        ++next_rul;
      }
    }
    if (next_rul != rul_at.size()) fail("a --rul-at time is not a measurement time");
    if (t_update < best_update) best_update = t_update;
    if (t_predict < best_predict) best_predict = t_predict;
  }
  std::printf("{\"particles\": %zu, \"updates\": %zu, \"update_s\": %.9g, \"predict_s\": %.9g, "
              "\"rul\": [",
              n, z.size(), best_update, best_predict);
  for (std::size_t k = 0; k < rul_at.size(); ++k)
    std::printf("%s{\"t\": %.9g, \"mean\": %.9g, \"median\": %.9g}", k ? ", " : "", rul_at[k],
                rul_mean[k], rul_median[k]);
  std::printf("]}\n");
  return 0;
}
