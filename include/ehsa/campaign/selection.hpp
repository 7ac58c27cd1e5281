#pragma once
// Feature selection for the leakage BIT (PHM.md "Features"): sweep internal leakage from healthy
// to failure over the environment's range (oil temperature, supply pressure; a sensor-noise seed
// per BIT, the noise levels being the parameter file's), run the BIT on the plant for each point, compute every candidate feature, and rank
// the candidates by correlation with leakage, monotonicity, signal-to-noise ratio and
// prognosability.
#include <cstdint>
#include <string>
#include <vector>

#include "ehsa/campaign/failure.hpp"
#include "ehsa/campaign/features.hpp"
#include "ehsa/sim/bit.hpp"
#include "ehsa/sim/engine_config.hpp"
#include "ehsa/plant/ehsa/params.hpp"

namespace ehsa::campaign {

// Values: config/campaign.yaml's select_features section (campaign/settings.hpp). The leakage
// runs from the plant's healthy k1 to the failure definition's, the oil temperature and supply
// pressure are drawn from the life's EnvironmentRange (config/life.yaml).
struct SelectionConfig {
  int levels = 0;                       ///< leakage levels, log-spaced (>= 3)
  int repeats = 0;                      ///< environment draws per level (>= 2)
  std::uint64_t seed = 0;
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

SelectionResult run_selection(const plant::EhsaParams& base, const sim::BitConfig& bit,
                              const sim::EngineFrontSettings& engine,
                              const FailureDefinition& failure, const EnvironmentRange& range,
                              const SelectionConfig& config);

// The ranking as a fixed-width text table (one line per candidate, best first).
std::string format_ranking(const std::vector<CandidateScore>& ranking);

}  // namespace ehsa::campaign
