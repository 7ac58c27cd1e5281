#include "ehsa/campaign/selection.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "ehsa/campaign/engine_setup.hpp"
#include "ehsa/core/rng.hpp"
#include "parallel.hpp"

namespace ehsa::campaign {

namespace {
// Stream ids so that every point's draws are independent of the thread that runs it.
constexpr std::uint64_t kEnvStream = 0x5e1ec7;
}  // namespace

SelectionResult run_selection(const plant::EhsaParams& base, const sim::BitConfig& bit,
                              const sim::EngineFrontSettings& engine,
                              const FailureDefinition& failure, const EnvironmentRange& range,
                              const SelectionConfig& c) {
  // From the plant's healthy leakage to the failure definition's.
  const double k1_healthy = base.leakage.k1_m3_s_pa;
  const double k1_failure = failure.k1_m3_s_pa();
  if (c.levels < 3) throw std::invalid_argument("SelectionConfig.levels: must be >= 3");
  if (c.repeats < 2) throw std::invalid_argument("SelectionConfig.repeats: must be >= 2");
  if (!(k1_healthy > 0.0 && k1_failure > k1_healthy))
    throw std::invalid_argument(
        "select-features: need 0 < the plant's leakage.k1_m3_s_pa < the failure k1");
  if (c.jobs < 1) throw std::invalid_argument("SelectionConfig.jobs: must be >= 1");
  SelectionResult out;
  const int n = c.levels * c.repeats;
  out.points.resize(static_cast<std::size_t>(n));
  // Environment draws first, sequentially from one seeded stream: identical for any --jobs.
  core::Rng rng(c.seed, kEnvStream);
  for (int i = 0; i < n; ++i) {
    SelectionPoint& p = out.points[static_cast<std::size_t>(i)];
    const int level = i / c.repeats;
    const double u = static_cast<double>(level) / static_cast<double>(c.levels - 1);
    p.k1_m3_s_pa = k1_healthy * std::pow(k1_failure / k1_healthy, u);
    p.oil_temp_k = rng.uniform(range.oil_temp_min_k, range.oil_temp_max_k);
    p.supply_pa = range.supply_nominal_pa * (1.0 + range.supply_rel_sd * rng.normal());
  }
  auto work = [&](int first, int step) {
    for (int i = first; i < n; i += step) {
      SelectionPoint& p = out.points[static_cast<std::size_t>(i)];
      const BitRun run = run_bit_on_fresh_plant(
          base, p.k1_m3_s_pa, p.oil_temp_k, p.supply_pa, bit, engine,
          c.seed * 1000003ULL + static_cast<std::uint64_t>(i));
      p.features = compute_candidates(run.bit);
      p.features.values.back() = run.engine_feature;
    }
  };
  detail::run_parallel(c.jobs, [&](int j) { work(j, c.jobs); });

  std::vector<double> fault;
  for (const auto& p : out.points) fault.push_back(p.k1_m3_s_pa);
  for (std::size_t f = 0; f < candidate_names().size(); ++f) {
    std::vector<double> v;
    for (const auto& p : out.points) v.push_back(p.features.values[f]);
    out.ranking.push_back(score_candidate(candidate_names()[f], fault, v));
  }
  // Isolation against conditions that are not leakage, at the healthy leakage and the first
  // repeats' environments: a weaker magnet and a null bias (PHYSICS.md null bias/shift).
  const int n_conf = std::min(c.repeats, 4);
  std::vector<FeatureVector> confounded;
  for (int kind = 0; kind < 2; ++kind) {
    for (int r = 0; r < n_conf; ++r) {
      const SelectionPoint& p = out.points[static_cast<std::size_t>(r)];
      plant::EhsaParams params = base;
      if (kind == 0) params.servovalve.magnet_strength = 0.8 * base.servovalve.magnet_strength;
      else params.servovalve.null_bias_a = base.servovalve.null_bias_a + 2.0e-3;
      const BitRun run = run_bit_on_fresh_plant(params, k1_healthy, p.oil_temp_k,
                                                p.supply_pa, bit, engine,
                                                c.seed * 1000003ULL + static_cast<std::uint64_t>(r));
      FeatureVector fv = compute_candidates(run.bit);
      fv.values.back() = run.engine_feature;
      confounded.push_back(fv);
    }
  }
  for (std::size_t f = 0; f < out.ranking.size(); ++f) {
    CandidateScore& sc = out.ranking[f];
    double worst = 0.0;
    for (int kind = 0; kind < 2; ++kind) {
      double m = 0.0;
      for (int r = 0; r < n_conf; ++r)
        m += confounded[static_cast<std::size_t>(kind * n_conf + r)].values[f];
      m /= n_conf;
      // Paired against the same environments at the same seeds without the confounder.
      double m0 = 0.0;
      for (int r = 0; r < n_conf; ++r) m0 += out.points[static_cast<std::size_t>(r)].features.values[f];
      m0 /= n_conf;
      worst = std::max(worst, sc.span != 0.0 ? std::fabs(m - m0) / std::fabs(sc.span)
                                             : std::numeric_limits<double>::infinity());
    }
    sc.confusion = std::isfinite(worst) ? worst : std::numeric_limits<double>::quiet_NaN();
    sc.score *= std::isfinite(worst) ? std::max(0.0, 1.0 - worst) : 0.0;
  }
  std::stable_sort(out.ranking.begin(), out.ranking.end(),
                   [](const CandidateScore& a, const CandidateScore& b) { return a.score > b.score; });
  return out;
}

std::string format_ranking(const std::vector<CandidateScore>& ranking) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line, "%-4s %-20s %9s %9s %9s %9s %9s %7s\n", "rank", "feature",
                "spearman", "monotone", "snr_db", "prognos", "confusion", "score");
  s += line;
  int k = 1;
  for (const auto& r : ranking) {
    std::snprintf(line, sizeof line, "%-4d %-20s %9.3f %9.3f %9.1f %9.3f %9.3f %7.3f\n", k++,
                  r.name.c_str(), r.spearman, r.monotonicity, r.snr_db, r.prognosability,
                  r.confusion, r.score);
    s += line;
  }
  return s;
}

}  // namespace ehsa::campaign
