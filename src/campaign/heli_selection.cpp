#include "ehsa/campaign/heli_selection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "ehsa/core/heli_channels.hpp"
#include "ehsa/features/filter_resistance.hpp"
#include "ehsa/plant/heli/heli_frame.hpp"
#include "ehsa/plant/heli/heli_plant.hpp"
#include "ehsa/plant/heli/life.hpp"
#include "ehsa/plant/heli/mission.hpp"
#include "heli_windows.hpp"
#include "parallel.hpp"

namespace ehsa::campaign {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kT40 = 313.15;
constexpr std::size_t kExtractors = 6;  // the candidates computed by FilterResistanceExtractor
constexpr std::size_t kCandidates = kExtractors + 1;  // and dP_f referred to 40 C

void check(bool ok, const char* key, double v, const char* limit) {
  if (ok) return;
  std::ostringstream os;
  os << "heli selection: " << key << " = " << v << " is out of range (" << limit << ")";
  throw std::invalid_argument(os.str());
}

// The extractors of the candidates, in heli_candidate_names() order (the last candidate is
// computed beside them).
std::array<features::FilterResistanceConfig, kExtractors> candidate_configs(const HeliCampaignConfig& c,
                                                                            const HeliCalibration& cal,
                                                                            const plant::HeliParams& p) {
  std::array<features::FilterResistanceConfig, kExtractors> f;
  const double tare = cal.tare_flow_m3_s, e = cal.tare_viscosity_exponent;
  f[0] = detail::extractor_config(c, tare, e, cal.turbulent_coef[0], p, 0);
  f[1] = detail::extractor_config(c, tare, e, 0.0, p, 0);
  f[2] = f[0];
  f[2].walther_a = f[2].walther_b = 0.0;
  f[2].thermal_expansion_1_k = 0.0;
  f[3] = detail::extractor_config(c, tare, e, cal.turbulent_coef[1], p, 1);
  f[4] = f[3];
  f[4].flow_source = features::FlowSource::kRodSpeedsSigned;
  f[5] = f[3];
  f[5].tare_viscosity_exponent = 0.0;
  return f;
}

// Every channel the extractor reads holds a valid sample.
bool reads_valid(const features::FilterResistanceConfig& c, const core::SensorFrame& f) {
  core::ChannelMask need = core::channel_bit(c.dp_channel) | core::channel_bit(c.temp_channel);
  if (c.flow_source == features::FlowSource::kFlowChannel) need |= core::channel_bit(c.flow_channel);
  else
    for (std::uint32_t i = 0; i < c.rod_count; ++i) need |= core::channel_bit(c.rod_channel[i]);
  return (f.valid & need) == need;
}

struct RunSpec {
  double clogging = 0.0, temp_k = kT40;
  int confounder = 0, run = 0;
};

// One plant run: the reference flight into the campaign's window segment (detail::ramped_into),
// then windows_per_run campaign windows, each a point.
std::vector<HeliSelectionPoint> run_point(const plant::HeliParams& base, const HeliCampaignConfig& c,
                                          const HeliSelectionConfig& s, const HeliCalibration& cal,
                                          const RunSpec& spec, std::uint64_t stream) {
  plant::HeliParams p = detail::window_params(base, c);
  for (auto& sys : p.condition.system) sys.oil_temp_k = spec.temp_k;
  p.condition.system[0].hp_clogging = spec.clogging;
  if (spec.confounder == 1) p.condition.system[0].pump_wear_depth_m = s.pump_wear_depth_m;
  if (spec.confounder == 2)
    for (auto& a : p.condition.actuator) a.piston_a_worn_m3 = s.seal_worn_m3;
  plant::HeliPlant plant(p, (c.seed ^ 0x5e1ecULL) + 0x9e3779b97f4a7c15ULL * stream);
  const std::vector<plant::PoolSegment> pool = plant::reference_segment_pool();
  const plant::HeliMission mission =
      detail::ramped_into(pool[static_cast<std::size_t>(c.window_segment >= 0 ? c.window_segment : 1)].segment);
  const auto configs = candidate_configs(c, cal, p);
  std::array<features::FilterResistanceExtractor, kExtractors> x;
  const double hz = 1.0 / p.controller.sample_period_s;
  for (std::size_t k = 0; k < kExtractors; ++k) {
    if (x[k].configure(configs[k], hz) != core::Status::kOk)
      throw std::invalid_argument("heli selection: an extractor refused its configuration (candidate " +
                                  heli_candidate_names()[k] + ")");
  }
  const double dt = p.controller.sample_period_s;
  const long pre = std::lround(detail::kReferenceSettleS / dt), window = std::lround(c.window_s / dt),
             settle = std::lround(c.settle_s / dt);
  plant::HeliInputs in;
  in.fuel_temp_k = spec.temp_k;
  const std::uint8_t dp_ch = core::heli::system_channel(0, core::heli::kFilterDp);
  const std::uint8_t t_ch = core::heli::system_channel(0, core::heli::kOilTemp);
  std::vector<HeliSelectionPoint> out;
  long k = 0;
  for (int w = 0; w < s.windows_per_run; ++w) {
    double dp_sum = 0.0, relief = 0.0;
    long dp_n = 0;
    std::array<bool, kExtractors> started{};
    const long end = pre + (w + 1) * window;
    for (; k < end; ++k) {
      in.command = mission.command(static_cast<double>(k) * dt);
      const plant::HeliSensorFrame sf = plant.step(in);
      if (k < pre) continue;
      relief += plant.truth().system[0].relief_m3_s;
      const core::SensorFrame f = plant::to_sensor_frame(sf, plant::stroke_commands(plant.model(), in.command),
                                                         plant::HeliFrameContext{});
      // As the engine's frame screen: a frame whose channels an extractor reads are not all
      // valid (the filter dP saturates its 10 bar range in cold oil near the element's end of
      // life) never reaches that extractor.
      for (std::size_t e = 0; e < kExtractors; ++e) {
        if (!reads_valid(configs[e], f)) continue;
        if (!started[e]) x[e].begin(f);
        started[e] = true;
        x[e].add(f);
      }
      if (k - (pre + w * window) >= settle && (f.valid & core::channel_bit(dp_ch)) && (f.valid & core::channel_bit(t_ch))) {
        dp_sum += f.value[dp_ch] * features::filter_viscosity_ratio(configs[0], f.value[t_ch]);
        ++dp_n;
      }
    }
    HeliSelectionPoint pt;
    pt.clogging = spec.clogging;
    pt.oil_temp_k = spec.temp_k;
    pt.confounder = spec.confounder;
    pt.run = spec.run;
    pt.window = w;
    // The plant check of the campaign: a window with HS01's relief valve open scores nothing.
    const bool relief_open = relief / static_cast<double>(window) > detail::kReliefWindowLimitM3S;
    for (std::size_t e = 0; e < kExtractors; ++e) {
      const auto r = started[e] ? x[e].finish() : features::FeatureResult{};  // default: kNotReady
      pt.values.push_back(r.status == core::Status::kOk && !relief_open ? r.value : kNaN);
    }
    pt.values.push_back(dp_n > 0 && !relief_open ? dp_sum / static_cast<double>(dp_n) : kNaN);
    out.push_back(std::move(pt));
  }
  return out;
}

// Mean of candidate f over the points that pass `keep` (NaN: none finite).
template <class Keep>
double mean_of(const std::vector<HeliSelectionPoint>& pts, std::size_t f, Keep keep) {
  double sum = 0.0;
  int n = 0;
  for (const auto& p : pts) {
    if (!keep(p) || !std::isfinite(p.values[f])) continue;
    sum += p.values[f];
    ++n;
  }
  return n > 0 ? sum / n : kNaN;
}

}  // namespace

const std::vector<std::string>& heli_candidate_names() {
  static const std::vector<std::string> names{"F_fo1",        "F_fo1-no-turb",    "F_fo1-vogel", "F_fo2",
                                              "F_fo2-signed", "F_fo2-const-tare", "dP_f-40C"};
  return names;
}

HeliSelectionResult run_heli_selection(const plant::HeliParams& p, const HeliCampaignConfig& c,
                                       const HeliSelectionConfig& s) {
  return run_heli_selection(p, c, s, calibrate_heli_features(p, c));
}

HeliSelectionResult run_heli_selection(const plant::HeliParams& p, const HeliCampaignConfig& c,
                                       const HeliSelectionConfig& s, const HeliCalibration& calibration) {
  check(s.clogging.size() >= 3, "clogging levels", static_cast<double>(s.clogging.size()), ">= 3");
  for (double v : s.clogging) check(v >= 0.0 && v < 1.0, "clogging", v, "[0, 1)");
  check(std::is_sorted(s.clogging.begin(), s.clogging.end()) && s.clogging.front() == 0.0, "clogging[0]",
        s.clogging.front(), "0, then increasing");
  check(!s.temps_k.empty(), "temperatures", 0.0, ">= 1");
  for (double t : s.temps_k) check(t >= 233.15 && t <= 393.15, "temperature (K)", t, "[233.15, 393.15]");
  check(std::find(s.temps_k.begin(), s.temps_k.end(), kT40) != s.temps_k.end(), "temperatures", 0.0,
        "must hold 313.15 K (40 C, the reference)");
  check(s.runs >= 1 && s.runs <= 100, "runs", s.runs, "1 .. 100");
  check(s.windows_per_run >= 1 && s.windows_per_run <= 100, "windows_per_run", s.windows_per_run, "1 .. 100");
  check(s.pump_wear_depth_m >= 0.0 && s.pump_wear_depth_m <= 1e-4, "pump_wear_depth_m", s.pump_wear_depth_m,
        "[0, 1e-4]");
  check(s.seal_worn_m3 >= 0.0 && s.seal_worn_m3 <= 1e-7, "seal_worn_m3", s.seal_worn_m3, "[0, 1e-7]");
  HeliSelectionResult r;
  r.names = heli_candidate_names();
  r.calibration = calibration;
  // The runs: every (level, temperature) without a confounder, then each confounder on the
  // clean element at every temperature, paired on the same streams as its clean runs.
  std::vector<RunSpec> runs;
  std::vector<std::uint64_t> streams;
  for (std::size_t l = 0; l < s.clogging.size(); ++l)
    for (std::size_t t = 0; t < s.temps_k.size(); ++t)
      for (int k = 0; k < s.runs; ++k) {
        runs.push_back({s.clogging[l], s.temps_k[t], 0, k});
        streams.push_back((l * s.temps_k.size() + t) * static_cast<std::uint64_t>(s.runs) + static_cast<std::uint64_t>(k));
      }
  for (int conf = 1; conf <= 2; ++conf)
    for (std::size_t t = 0; t < s.temps_k.size(); ++t)
      for (int k = 0; k < s.runs; ++k) {
        runs.push_back({0.0, s.temps_k[t], conf, k});
        streams.push_back(t * static_cast<std::uint64_t>(s.runs) + static_cast<std::uint64_t>(k));  // level 0's
      }
  std::vector<std::vector<HeliSelectionPoint>> per_run(runs.size());
  detail::run_parallel(c.jobs, [&](int j) {
    for (std::size_t i = static_cast<std::size_t>(j); i < runs.size(); i += static_cast<std::size_t>(c.jobs))
      per_run[i] = run_point(p, c, s, r.calibration, runs[i], streams[i]);
  });
  for (auto& v : per_run)
    for (auto& pt : v) r.points.push_back(std::move(pt));

  for (std::size_t f = 0; f < kCandidates; ++f) {
    std::vector<double> fault, values;
    for (const auto& pt : r.points) {
      if (pt.confounder != 0) continue;
      fault.push_back(pt.clogging);
      values.push_back(pt.values[f]);
    }
    HeliCandidateScore sc;
    sc.base = score_candidate(r.names[f], fault, values);
    const double span = std::fabs(sc.base.span);
    const auto shift = [&](double a, double b) {
      return span > 0.0 && std::isfinite(a) && std::isfinite(b) ? std::fabs(a - b) / span
                                                                 : std::numeric_limits<double>::infinity();
    };
    // Temperature: each temperature's clean mean against 40 C's.
    const double ref = mean_of(r.points, f, [&](const HeliSelectionPoint& q) {
      return q.confounder == 0 && q.clogging == 0.0 && q.oil_temp_k == kT40;
    });
    for (double t : s.temps_k) {
      const double m = mean_of(r.points, f, [&](const HeliSelectionPoint& q) {
        return q.confounder == 0 && q.clogging == 0.0 && q.oil_temp_k == t;
      });
      sc.confusion_temp = std::max(sc.confusion_temp, shift(m, ref));
    }
    // Pump and seal wear: over every temperature, paired with the clean runs on the same streams.
    const double clean = mean_of(r.points, f, [](const HeliSelectionPoint& q) { return q.confounder == 0 && q.clogging == 0.0; });
    sc.confusion_pump = shift(mean_of(r.points, f, [](const HeliSelectionPoint& q) { return q.confounder == 1; }), clean);
    sc.confusion_seal = shift(mean_of(r.points, f, [](const HeliSelectionPoint& q) { return q.confounder == 2; }), clean);
    const double worst = std::max({sc.confusion_temp, sc.confusion_pump, sc.confusion_seal});
    sc.base.confusion = std::isfinite(worst) ? worst : kNaN;
    sc.base.score *= std::isfinite(worst) ? std::max(0.0, 1.0 - worst) : 0.0;
    r.ranking.push_back(sc);
  }
  std::stable_sort(r.ranking.begin(), r.ranking.end(),
                   [](const HeliCandidateScore& a, const HeliCandidateScore& b) { return a.base.score > b.base.score; });
  return r;
}

std::string heli_ranking_markdown(const HeliSelectionResult& r) {
  std::string s =
      "| rank | candidate | spearman | monotonicity | SNR (dB) | prognosability | confusion: temperature | "
      "pump wear | seal wear | score |\n|---|---|---|---|---|---|---|---|---|---|\n";
  char line[320];
  int k = 1;
  for (const auto& c : r.ranking) {
    std::snprintf(line, sizeof line, "| %d | %s | %.3f | %.3f | %.1f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", k++,
                  c.base.name.c_str(), c.base.spearman, c.base.monotonicity, c.base.snr_db, c.base.prognosability,
                  c.confusion_temp, c.confusion_pump, c.confusion_seal, c.base.score);
    s += line;
  }
  return s;
}

}  // namespace ehsa::campaign
