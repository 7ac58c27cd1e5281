#pragma once
// Feature selection for the leakage BIT (PHM.md "Features"): sweep internal leakage from healthy
// to failure over the environment's range (oil temperature, supply pressure, sensor noise
// seeds), run the BIT on the plant for each point, compute every candidate feature, and rank
// the candidates by correlation with leakage, monotonicity, signal-to-noise ratio and
// prognosability.
#include <cstdint>
#include <string>
#include <vector>

#include "ehsa/campaign/bit.hpp"
#include "ehsa/campaign/features.hpp"
#include "ehsa/plant/ehsa/params.hpp"

namespace ehsa::campaign {

struct SelectionConfig {
  double k1_healthy_m3_s_pa = 4.0e-15;  ///< PHYSICS.md healthy [E]
  double k1_failure_m3_s_pa = 2.4e-13;  ///< failure definition (see failure.hpp)
  int levels = 6;                       ///< leakage levels, log-spaced (>= 3)
  int repeats = 6;                      ///< environment draws per level (>= 2)
  double oil_temp_min_k = 288.15;       ///< post-flight oil range: 15 C ..
  double oil_temp_max_k = 343.15;       ///< .. 70 C
  double supply_rel_sd = 0.01;          ///< supply pressure variation (1 sd, relative)
  std::uint64_t seed = 1;
  int jobs = 1;                         ///< worker threads; results do not depend on it
};

struct SelectionPoint {
  double k1_m3_s_pa = 0.0;
  double oil_temp_k = 0.0;
  double supply_pa = 0.0;
  FeatureVector features;
};

struct SelectionResult {
  std::vector<SelectionPoint> points;     ///< levels x repeats, level-major
  std::vector<CandidateScore> ranking;    ///< best first
};

SelectionResult run_selection(const plant::EhsaParams& base, const BitConfig& bit,
                              const SelectionConfig& config);

// The ranking as a fixed-width text table (one line per candidate, best first).
std::string format_ranking(const std::vector<CandidateScore>& ranking);

}  // namespace ehsa::campaign
