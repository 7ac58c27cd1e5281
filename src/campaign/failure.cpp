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
  // Smallest relative scatter of v_i(x) over x = 0, 0.05, ..., 1.5 (x = 0 only without a
  // temperature range): the exponents of the two temperature compensations below.
  const bool temperature_range = range.oil_temp_max_k - range.oil_temp_min_k >= 1.0;
  auto best_exponent = [&](const auto& rel_sd_of) {
    double best_x = 0.0, best = rel_sd_of(0.0);
    for (int k = 1; temperature_range && k <= 30; ++k) {
      const double r = rel_sd_of(0.05 * k);
      if (r < best) {
        best = r;
        best_x = 0.05 * k;
      }
    }
    return best_x;
  };
  // The supply compensation is not fitted. The feature's exponent is the closed form: the
  // healthy level is the valve's null pressure sensitivity, proportional to p_s
  // (tests/campaign/test_bit.cpp checks the plant against it), so the feature is multiplied by
  // p_s / p_ref. The indicator's exponent is 0: its effect at failure is about the exponent
  // times the supply's 2.5 % scatter, under the BIT-to-BIT noise; 48-point sweeps of seeds 1, 2,
  // 3 and 101 put it anywhere from 0.05 to 0.9, and a regression over 22,000 BITs of the tuning
  // campaigns (seeds 101-105) gives 0.39, a 1 % dependence left in the indicator.
  const bool supply_range = supply_compensation && range.supply_rel_sd > 0.0;
  auto supply_factor = [&](double p_pa) {
    return supply_range ? p_pa / range.supply_nominal_pa : 1.0;
  };
  // 1. The feature's own temperature dependence, on the healthy points (supply-compensated):
  // f / (nu40/nu(T))^q with q making the healthy level flattest. Both levels are then compared
  // in compensated units.
  std::vector<double> h_raw, h_ratio, h_supply;
  for (const auto& p : pts) {
    if (!std::isfinite(p.healthy)) continue;
    h_raw.push_back(p.healthy);
    h_ratio.push_back(features::viscosity_ratio_to_40c(p.temp_k));
    h_supply.push_back(supply_factor(p.supply_pa));
  }
  auto healthy_compensated = [&](double q) {
    std::vector<double> v;
    for (std::size_t i = 0; i < h_raw.size(); ++i)
      v.push_back(h_raw[i] / std::pow(h_ratio[i], q) * h_supply[i]);
    return v;
  };
  const double q = best_exponent([&](double x) {
    double m = 0.0, sd = 0.0;
    stats(healthy_compensated(x), m, sd);
    return m > 0.0 ? sd / m : std::numeric_limits<double>::infinity();
  });
  out.feature_temperature_exponent = q;
  out.feature_supply_exponent = supply_range ? 1.0 : 0.0;
  out.supply_exponent = 0.0;
  out.supply_reference_pa = range.supply_nominal_pa;
  double healthy_c = 0.0, healthy_c_sd = 0.0;
  stats(healthy_compensated(q), healthy_c, healthy_c_sd);
  // 2. Temperature compensation of the indicator at failure: ind(T) (nu40/nu(T))^p, with p
  // chosen on this sweep to minimise the relative scatter (no range, no compensation).
  std::vector<double> ind, ratio;
  for (const auto& p : pts) {
    if (!std::isfinite(p.failed)) continue;
    const double r = features::viscosity_ratio_to_40c(p.temp_k);
    ind.push_back(p.failed / std::pow(r, q) * supply_factor(p.supply_pa) / healthy_c - 1.0);
    ratio.push_back(r);
  }
  auto rel_sd = [&](double p, double& mean, double& sd) {
    std::vector<double> v;
    for (std::size_t i = 0; i < ind.size(); ++i) v.push_back(ind[i] * std::pow(ratio[i], p));
    stats(v, mean, sd);
    return mean > 0.0 ? sd / mean : std::numeric_limits<double>::infinity();
  };
  const double best_p = best_exponent([&](double x) {
    double m = 0.0, sdv = 0.0;
    return rel_sd(x, m, sdv);
  });
  double mean_c = 0.0, sd_c = 0.0;
  (void)rel_sd(best_p, mean_c, sd_c);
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
