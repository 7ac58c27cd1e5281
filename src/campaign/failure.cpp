#include "ehsa/campaign/failure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "ehsa/campaign/engine_setup.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/features/viscosity.hpp"
#include "parallel.hpp"

namespace ehsa::campaign {

double bit_feature(const plant::EhsaParams& base, double k1_m3_s_pa, double oil_temp_k,
                   double supply_pa, const sim::BitConfig& bit,
                   const sim::EngineFrontSettings& engine, std::uint64_t seed) {
  return run_bit_on_fresh_plant(base, k1_m3_s_pa, oil_temp_k, supply_pa, bit, engine, seed)
      .engine_feature;
}

FeatureThreshold map_failure_to_feature(const plant::EhsaParams& base, const sim::BitConfig& bit,
                                        const sim::EngineFrontSettings& engine,
                                        const FailureDefinition& failure,
                                        const EnvironmentRange& range, int samples,
                                        std::uint64_t seed, int jobs,
                                        bool supply_compensation) {
  if (samples < 3) throw std::invalid_argument("map_failure_to_feature: samples must be >= 3");
  if (jobs < 1) throw std::invalid_argument("map_failure_to_feature: jobs must be >= 1");
  struct Point {
    double temp_k, supply_pa, healthy, failed;
  };
  std::vector<Point> pts(static_cast<std::size_t>(samples));
  core::Rng rng(seed, 0xfa11);
  for (auto& p : pts) {
    p.temp_k = rng.uniform(range.oil_temp_min_k, range.oil_temp_max_k);
    p.supply_pa = range.supply_nominal_pa * (1.0 + range.supply_rel_sd * rng.normal());
  }
  auto work = [&](int first) {
    for (int i = first; i < samples; i += jobs) {
      Point& p = pts[static_cast<std::size_t>(i)];
      const std::uint64_t s = seed * 7919ULL + static_cast<std::uint64_t>(i);
      p.failed = bit_feature(base, failure.k1_m3_s_pa(), p.temp_k, p.supply_pa, bit, engine, s);
      p.healthy =
          bit_feature(base, base.leakage.k1_m3_s_pa, p.temp_k, p.supply_pa, bit, engine, s);
    }
  };
  detail::run_parallel(jobs, work);

  auto stats = [](const std::vector<double>& v, double& mean, double& sd) {
    mean = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    double ss = 0.0;
    for (double x : v) ss += (x - mean) * (x - mean);
    sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  };
  std::vector<double> failed, healthy;
  for (const auto& p : pts) {
    if (std::isfinite(p.failed)) failed.push_back(p.failed);
    if (std::isfinite(p.healthy)) healthy.push_back(p.healthy);
  }
  if (failed.size() < 3 || healthy.size() < 3) {
    // A configuration problem (holds too short to settle, an oil range under the cold
    // lockout), not a fault of the run.
    throw std::invalid_argument(
        "map_failure_to_feature: the BIT produced no pressure-gain feature in " +
        std::to_string(pts.size() - std::min(failed.size(), healthy.size())) + " of " +
        std::to_string(pts.size()) + " runs (holds too short to settle? bit.yaml level_s = " +
        std::to_string(bit.level_s) + " s; oil below the cold lockout of " +
        std::to_string(bit.min_oil_temp_k) + " K?)");
  }
  FeatureThreshold out;
  out.samples = static_cast<int>(failed.size());
  stats(failed, out.failure_mean, out.failure_sd);
  stats(healthy, out.healthy_mean, out.healthy_sd);
  // The exponents of the compensations (ChainConfig): smallest relative scatter over a grid,
  // temperature x = 0, 0.05, ..., 1.5 (0 only without a temperature range) jointly with
  // supply y in [y_lo, y_hi] by 0.05 (y_lo only without a supply range or with
  // supply_compensation off). Ties keep the first (smallest) point, so without a supply range the temperature
  // exponents are the ones the one-dimensional search found before.
  const bool temperature_range = range.oil_temp_max_k - range.oil_temp_min_k >= 1.0;
  const bool supply_range = supply_compensation && range.supply_rel_sd > 0.0;
  struct Exponents {
    double t = 0.0, s = 0.0;
  };
  auto best_exponents = [&](double s_lo, double s_hi, const auto& rel_sd_of) {
    const int t_steps = temperature_range ? 30 : 0;
    const int s_first = supply_range ? static_cast<int>(std::lround(s_lo / 0.05)) : 0;
    const int s_last = supply_range ? static_cast<int>(std::lround(s_hi / 0.05)) : 0;
    Exponents best_x{0.0, 0.05 * s_first};
    double best = rel_sd_of(best_x.t, best_x.s);
    for (int j = s_first; j <= s_last; ++j)
      for (int k = 0; k <= t_steps; ++k) {
        const double r = rel_sd_of(0.05 * k, 0.05 * j);
        if (r < best) {
          best = r;
          best_x = Exponents{0.05 * k, 0.05 * j};
        }
      }
    return best_x;
  };
  auto supply_ratio = [&](double p_pa) { return p_pa / range.supply_nominal_pa; };
  // 1. The feature's own dependences, on the healthy points: f / (nu40/nu(T))^q (p_s/p_ref)^s_f
  // with q making the healthy level flattest. Both levels are then compared in compensated
  // units.
  std::vector<double> h_raw, h_ratio, h_supply;
  for (const auto& p : pts) {
    if (!std::isfinite(p.healthy)) continue;
    h_raw.push_back(p.healthy);
    h_ratio.push_back(features::viscosity_ratio_to_40c(p.temp_k));
    h_supply.push_back(supply_ratio(p.supply_pa));
  }
  auto healthy_compensated = [&](double q, double s_f) {
    std::vector<double> v;
    for (std::size_t i = 0; i < h_raw.size(); ++i)
      v.push_back(h_raw[i] / std::pow(h_ratio[i], q) * std::pow(h_supply[i], s_f));
    return v;
  };
  // s_f is not fitted: the healthy level's dependence is the valve's null pressure sensitivity,
  // proportional to p_s (closed form, tests/campaign/test_bit.cpp checks the plant against it),
  // so s_f = 1 and only q is searched. Fitting both on a sweep of a few points confounds them
  // (8 points put s_f at the edge of any grid).
  const double s_f = supply_range ? 1.0 : 0.0;
  const Exponents qe = best_exponents(s_f, s_f, [&](double q, double s) {
    double m = 0.0, sd = 0.0;
    stats(healthy_compensated(q, s), m, sd);
    return m > 0.0 ? sd / m : std::numeric_limits<double>::infinity();
  });
  const double q = qe.t;
  out.feature_temperature_exponent = q;
  out.feature_supply_exponent = qe.s;
  double healthy_c = 0.0, healthy_c_sd = 0.0;
  stats(healthy_compensated(q, qe.s), healthy_c, healthy_c_sd);
  // 2. Compensation of the indicator at failure: ind (nu40/nu(T))^p (p_s/p_ref)^s_i, with
  // (p, s_i) chosen on this sweep to minimise the relative scatter (no range, no compensation).
  std::vector<double> ind, ratio, f_supply;
  for (const auto& p : pts) {
    if (!std::isfinite(p.failed)) continue;
    const double r = features::viscosity_ratio_to_40c(p.temp_k);
    const double ps = supply_ratio(p.supply_pa);
    ind.push_back(p.failed / std::pow(r, q) * std::pow(ps, qe.s) / healthy_c - 1.0);
    ratio.push_back(r);
    f_supply.push_back(ps);
  }
  auto rel_sd = [&](double p, double s_i, double& mean, double& sd) {
    std::vector<double> v;
    for (std::size_t i = 0; i < ind.size(); ++i)
      v.push_back(ind[i] * std::pow(ratio[i], p) * std::pow(f_supply[i], s_i));
    stats(v, mean, sd);
    return mean > 0.0 ? sd / mean : std::numeric_limits<double>::infinity();
  };
  // s_i is not searched either (the grid is [0, 0]): its effect at failure is about s_i times
  // the supply's 2.5 % scatter, under the BIT-to-BIT noise, and 48-point sweeps of seeds 1, 2,
  // 3 and 101 put it anywhere from 0.05 to 0.9. A regression over 22,000 BITs of the tuning
  // campaigns (seeds 101-105) gives 0.39; with 0 the indicator keeps that 1 % dependence.
  const Exponents pe = best_exponents(0.0, 0.0, [&](double p, double s_i) {
    double m = 0.0, sdv = 0.0;
    return rel_sd(p, s_i, m, sdv);
  });
  const double best_p = pe.t;
  double mean_c = 0.0, sd_c = 0.0;
  (void)rel_sd(best_p, pe.s, mean_c, sd_c);
  out.supply_exponent = pe.s;
  out.supply_reference_pa = range.supply_nominal_pa;
  out.temperature_exponent = best_p;
  out.failure_indicator_mean = mean_c;
  out.failure_indicator_sd = sd_c;
  // The filter's state is the noise-free fault indicator; the BIT-to-BIT scatter at the failure
  // leakage (oil temperature, supply, sensor noise) is measurement noise, which the filter's
  // measurement model carries. What is uncertain about the failure level of the state is the
  // mean indicator at failure over the environment: its standard error from this sweep.
  const double se = sd_c / std::sqrt(static_cast<double>(ind.size()));
  out.threshold.units = engine::ThresholdUnits::kIndicator;
  out.threshold.mean = mean_c;
  out.threshold.sd = se;
  out.threshold.lower = mean_c - 3.0 * se;
  out.threshold.upper = mean_c + 3.0 * se;
  return out;
}

}  // namespace ehsa::campaign
