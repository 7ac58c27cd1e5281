#pragma once
// Feature selection for seed 001's HP-filter chain (issue 11; HELICOPTER.md 5, "the candidate
// ranking of `selection` is the seed's lengthy process of feature selection" [S sec. 6.3]):
// the candidates of F_fo1 and F_fo2 and their variants, each computed on the helicopter plant
// over one campaign window (HS01, the campaign's window segment and extractor settings),
// swept over the HP element's clogging and the oil temperature, and ranked with the selection
// metrics of the EHSA's leakage BIT (campaign/features.hpp: rank correlation, monotonicity of
// the level means, SNR, prognosability) and an isolation term:
//
//   confusion = the largest shift of the clean element's mean feature, as a fraction of the
//               clean-to-end-of-life span, under a condition that is not clogging:
//                 temperature: 0 C or 70 C against 40 C (the feature is referred to 40 C);
//                 pump wear:   leak-path depth 2 um (case drain 2-3x healthy, HELICOPTER.md 3.4);
//                 seal wear:   the four HS01 piston seals at their leak failure, 2.7 mm^3 each
//                              (HELICOPTER.md 3.6).
//   score = |spearman| x monotonicity x prognosability x max(0, 1 - confusion).
//
// The candidates (the first of each family is the campaign's chain):
//   F_fo1              dP_f / Q_orifice, turbulent drop removed, the fluid's own mu(T) (eq. 19)
//   F_fo1-no-turb      the same without the turbulent correction
//   F_fo1-vogel        the same with the kinematic Vogel fit only (no Walther, no density)
//   F_fo2              dP_f / (sum A_i |x_i'| + Q_tare(T)) (eq. 21, HELICOPTER.md's reading)
//   F_fo2-signed       dP_f / (|sum A_i x_i'| + Q_tare(T)): eq. 21 as printed
//   F_fo2-const-tare   F_fo2 with the tare at its 40 C value
//   dP_f-40C           the filter dP alone, referred to 40 C (mean over the window)
#include <cstdint>
#include <string>
#include <vector>

#include "ehsa/campaign/features.hpp"
#include "ehsa/campaign/heli_campaign.hpp"
#include "ehsa/plant/heli/params.hpp"

namespace ehsa::campaign {

struct HeliSelectionConfig {
  std::vector<double> clogging{0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9};  ///< HS01 HP clogging levels
  std::vector<double> temps_k{273.15, 313.15, 343.15};                 ///< oil temperatures (K)
  int runs = 2;             ///< plant runs per (level, temperature), each on its own streams
  int windows_per_run = 3;  ///< consecutive campaign windows per run (each a point)
  double pump_wear_depth_m = 2.0e-6;  ///< confounder (HELICOPTER.md 3.4)
  double seal_worn_m3 = 2.7e-9;       ///< confounder, per HS01 piston seal (HELICOPTER.md 3.6)
};

struct HeliSelectionPoint {
  double clogging = 0.0;
  double oil_temp_k = 0.0;
  int confounder = 0;               ///< 0 none, 1 pump wear, 2 seal wear
  int run = 0, window = 0;
  std::vector<double> values;       ///< per candidate (NaN: no feature in this window)
};

struct HeliCandidateScore {
  CandidateScore base;              ///< spearman .. prognosability, confusion = the worst below
  double confusion_temp = 0.0, confusion_pump = 0.0, confusion_seal = 0.0;
};

struct HeliSelectionResult {
  std::vector<std::string> names;   ///< the candidates, in HeliSelectionPoint::values order
  std::vector<HeliSelectionPoint> points;
  std::vector<HeliCandidateScore> ranking;  ///< best first
  HeliCalibration calibration;      ///< the campaign's (tare, tare exponent, turbulent coefficient)
};

const std::vector<std::string>& heli_candidate_names();

// Throws std::invalid_argument for a setting out of range (naming it), plant::SolverError when
// CVODE fails.
HeliSelectionResult run_heli_selection(const plant::HeliParams& p, const HeliCampaignConfig& c,
                                       const HeliSelectionConfig& s);
// The same on a calibration already made (calibrate_heli_features with the same p and c).
HeliSelectionResult run_heli_selection(const plant::HeliParams& p, const HeliCampaignConfig& c,
                                       const HeliSelectionConfig& s, const HeliCalibration& calibration);

// The ranking as a Markdown table (rank, candidate, the metrics, each confusion, score).
std::string heli_ranking_markdown(const HeliSelectionResult& r);

}  // namespace ehsa::campaign
