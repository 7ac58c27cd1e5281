#pragma once
// Candidate leakage features computed from one BIT run (host side, for feature selection), and
// the ranking metrics used to choose among them (PHM.md "Features"; seed 001 sec. 6.3 ranks
// by correlation with the fault size, signal-to-noise ratio and accuracy).
#include <string>
#include <vector>

#include "ehsa/sim/bit.hpp"

namespace ehsa::campaign {

// Names of the candidates, in the order of FeatureVector::values.
const std::vector<std::string>& candidate_names();

struct FeatureVector {
  std::vector<double> values;  ///< one per candidate_names(); NaN when not computable
};

// From the settled pressure levels of a BIT:
//  pressure_gain      LS slope dP / x_s with intercept (Pa/m)
//  pressure_gain_tc   the same referred to 40 C: the laminar leak paths (valve radial
//                     clearance, piston seal) conduct as 1/nu, so K_p scales as nu and
//                     K_p nu(40 C) / nu(T) removes the oil temperature (Pa/m)
//  pressure_gain_up   the fit on the rising levels only (Pa/m)
//  pressure_gain_down the fit on the falling levels only (Pa/m)
//  current_gain       LS slope dP / i (Pa/A): includes the torque motor and feedback wire
//  spool_span         x_s(highest level) - x_s(lowest level) (m): rises with leakage
//  flow_gain          rod speed per spool opening in free motion (1/s): a control that
//                     leakage should not move (it carries no pressure)
//  engine_pressure_gain  what the onboard engine computes from the raw frames (filled by the
//                     caller that ran the engine; NaN from compute_candidates)
FeatureVector compute_candidates(const sim::BitResult& bit);

// Ranking of one candidate over a sweep: values[i] observed at fault size fault[i].
struct CandidateScore {
  std::string name;
  double spearman = 0.0;        ///< rank correlation with the fault size (-1..1)
  double monotonicity = 0.0;    ///< |#increasing - #decreasing| / (levels - 1) of level means
  double snr_db = 0.0;          ///< 20 log10(|mean(failure) - mean(healthy)| / pooled sd)
  double prognosability = 0.0;  ///< Coble: exp(-sd(at failure) / |mean(failure) - mean(healthy)|)
  // Isolation: the largest shift a healthy actuator's feature takes under a confounding
  // condition that is not leakage (a 20 % weaker torque-motor magnet; a +2 mA null bias, which
  // PHYSICS.md warns a feature must not mistake for leakage), as a fraction of the
  // healthy-to-failure span. NaN when not measured.
  double confusion = 0.0;
  double score = 0.0;  ///< |spearman| * monotonicity * prognosability * max(0, 1 - confusion)
  double healthy_mean = 0.0;  ///< mean at the healthy level (for the confusion)
  double span = 0.0;          ///< mean(failure) - mean(healthy)
};

// levels: the distinct fault sizes of the sweep (ascending); fault[i] must be one of them.
CandidateScore score_candidate(const std::string& name, const std::vector<double>& fault,
                               const std::vector<double>& values);

}  // namespace ehsa::campaign
