#include "ehsa/campaign/life.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "ehsa/core/rng.hpp"

namespace ehsa::campaign {

const char* to_string(GrowthShape s) {
  return s == GrowthShape::kExponential ? "exponential" : "power_law";
}

double leakage_at(const LifeHistory& h, double t_h, double k1_healthy, double k1_failure) {
  if (!h.degraded || t_h <= h.onset_h) return k1_healthy;
  const double life = h.eol_h - h.onset_h;
  const double u = (t_h - h.onset_h) / life;  // 0 at onset, 1 at end of life
  if (h.shape == GrowthShape::kExponential) {
    return k1_healthy * std::pow(k1_failure / k1_healthy, u);
  }
  return k1_healthy + (k1_failure - k1_healthy) * std::pow(u, h.power_exponent);
}

LifeHistory make_history(const LifeConfig& c, const FailureDefinition& failure,
                         double k1_healthy_m3_s_pa, std::uint64_t seed, int id, bool degraded) {
  if (c.baseline_flights < 1 || c.onset_window_flights < 0 ||
      !(c.hours_per_flight_min > 0.0 && c.hours_per_flight_max >= c.hours_per_flight_min) ||
      !(c.life_after_onset_min_h > 0.0 && c.life_after_onset_max_h >= c.life_after_onset_min_h) ||
      !(k1_healthy_m3_s_pa > 0.0 && failure.k1_m3_s_pa() > k1_healthy_m3_s_pa))
    throw std::invalid_argument("LifeConfig: inconsistent ranges (flights, hours, leakage)");
  // One stream per history and kind: the same history whatever the others or the thread.
  core::Rng rng(seed, (static_cast<std::uint64_t>(id) << 1) | (degraded ? 1u : 0u));
  LifeHistory h;
  h.id = id;
  h.degraded = degraded;
  const double inf = std::numeric_limits<double>::infinity();
  h.onset_h = inf;
  h.eol_h = inf;
  const int onset_flight =
      c.baseline_flights + static_cast<int>(rng.below(static_cast<std::uint64_t>(c.onset_window_flights) + 1));
  const double life_h = rng.uniform(c.life_after_onset_min_h, c.life_after_onset_max_h);
  h.shape = rng.uniform() < 0.5 ? GrowthShape::kExponential : GrowthShape::kPowerLaw;
  h.power_exponent = rng.uniform(c.power_exponent_min, c.power_exponent_max);
  const EnvironmentRange& e = c.environment;
  double usage = 0.0;
  for (int k = 0; k < c.max_flights; ++k) {
    usage += rng.uniform(c.hours_per_flight_min, c.hours_per_flight_max);
    if (degraded && k == onset_flight) {
      h.onset_h = usage;
      h.eol_h = usage + life_h;
    }
    if (usage >= h.eol_h) break;
    if (!degraded && k >= c.healthy_history_flights) break;
    Flight f;
    f.index = k;
    f.usage_h = usage;
    f.k1_m3_s_pa = leakage_at(h, usage, k1_healthy_m3_s_pa, failure.k1_m3_s_pa());
    f.oil_temp_k = rng.uniform(e.oil_temp_min_k, e.oil_temp_max_k);
    f.supply_pa = e.supply_nominal_pa * (1.0 + e.supply_rel_sd * rng.normal());
    h.flights.push_back(f);
  }
  return h;
}

}  // namespace ehsa::campaign
