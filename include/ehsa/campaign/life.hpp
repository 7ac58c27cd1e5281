#pragma once
// Life histories for the seed 000 campaign: a sequence of flights, one post-flight BIT each,
// with internal leakage growing from healthy to failure after an onset, along a profile whose
// rate and shape are drawn per history (seeded); oil temperature and supply pressure drawn per
// flight. Healthy histories keep the healthy leakage throughout (false-alarm measurement).
#include <cstdint>
#include <string>
#include <vector>

#include "ehsa/campaign/failure.hpp"

namespace ehsa::campaign {

enum class GrowthShape { kExponential, kPowerLaw };

// Values: config/life.yaml (campaign/settings.hpp). The healthy leakage is the plant's
// (leakage.k1_m3_s_pa of the parameter file), the failure leakage the FailureDefinition's.
struct LifeConfig {
  int baseline_flights = 0;          ///< healthy flights before the onset window (detector baseline)
  int onset_window_flights = 0;      ///< onset drawn uniformly in the next this many flights
  double hours_per_flight_min = 0.0; ///< flight duration range between BITs (h)
  double hours_per_flight_max = 0.0;
  double life_after_onset_min_h = 0.0;  ///< onset to failure, drawn uniformly (h)
  double life_after_onset_max_h = 0.0;
  double power_exponent_min = 0.0;   ///< power-law shape range
  double power_exponent_max = 0.0;
  int healthy_history_flights = 0;   ///< length of a healthy history
  int max_flights = 0;               ///< guard
  EnvironmentRange environment;
};

struct Flight {
  int index = 0;             ///< 0-based
  double usage_h = 0.0;      ///< flight hours at the end of this flight (BIT time)
  double k1_m3_s_pa = 0.0;   ///< true leakage coefficient during the BIT
  double oil_temp_k = 0.0;
  double supply_pa = 0.0;
};

struct LifeHistory {
  int id = 0;
  bool degraded = false;
  GrowthShape shape = GrowthShape::kExponential;
  double power_exponent = 1.0;
  double onset_h = 0.0;        ///< leakage starts to grow (h); +inf for healthy
  double eol_h = 0.0;          ///< true end of life: k1 reaches the failure k1 (h); +inf healthy
  std::vector<Flight> flights; ///< up to the last flight before the end of life
};

const char* to_string(GrowthShape s);

// Leakage at usage t for a degraded history (k1 healthy before onset, failure k1 at eol).
double leakage_at(const LifeHistory& h, double t_h, double k1_healthy, double k1_failure);

// History `id` of a campaign seeded with `seed` (independent streams per id); the leakage
// grows from k1_healthy_m3_s_pa (the plant's) to the failure definition's.
LifeHistory make_history(const LifeConfig& config, const FailureDefinition& failure,
                         double k1_healthy_m3_s_pa, std::uint64_t seed, int id, bool degraded);

}  // namespace ehsa::campaign
