#pragma once
// How a campaign scores a history, shared by the seed 000 (EHSA leakage) and seed 001
// (helicopter filter) campaigns: the detection metrics of the alarm series against the fault
// size, and the Saxena metrics (PH, alpha-lambda, RA, CRA, convergence) of the RUL predictions
// against the truth end of life; then the aggregate over histories.
#include <cmath>
#include <cstddef>
#include <vector>

#include "ehsa/eval/prognostic_metrics.hpp"

namespace ehsa::campaign {

struct MetricsConfig {
  double alpha_lambda_alpha = 0.0;  ///< alpha-lambda accuracy band (Saxena 2008)
  double lambda = 0.0;              ///< t_lambda = t_P + lambda (t_EoL - t_P)
  double beta = 0.0;                ///< probability mass required inside a band
  double horizon_alpha = 0.0;       ///< PH band r* +/- alpha t_EoL (constant band, first entry)
};

struct HistoryMetrics {
  bool detected = false;
  double detection_h = 0.0;
  double k1_at_detection = 0.0;             ///< seed 000 only: the leakage coefficient
  double leak_fraction_at_detection = 0.0;  ///< the fault size at detection (the series' size:
                                            ///< k1 / k1_failure, or the clogging ratio)
  bool false_alarm = false;                 ///< alarm before onset (or at all, healthy)
  bool missed = false;                      ///< degraded and never detected before EoL
  int predictions = 0;
  int point_predictions = 0;                ///< predictions whose median is within the horizon
  bool horizon_found = false;
  double prognostic_horizon_h = 0.0;
  bool alpha_lambda_evaluated = false;
  bool alpha_lambda_pass = false;
  double ra_at_lambda = 0.0;
  double cra = 0.0;
  double convergence = 0.0;
  double rul_error_at_lambda_h = 0.0;       ///< median RUL - true RUL at t_lambda
};

// One history as the scoring sees it: per monitored flight its time (h), the latched alarm and
// the true fault size; per completed prediction its RUL distribution, and whether its median
// lies within the horizon (a point RUL for RA, CRA and convergence).
struct ScoredSeries {
  bool degraded = false;
  double onset_h = 0.0;
  double eol_h = 0.0;
  std::vector<double> times;
  std::vector<bool> alarm;
  std::vector<double> size;
  std::vector<eval::RulPrediction> predictions;
  std::vector<bool> has_point;
};
HistoryMetrics score_series(const ScoredSeries& s, const MetricsConfig& m);

struct AggregateMetrics {
  int degraded = 0, healthy = 0;
  int detected = 0, missed = 0;
  int false_alarms_healthy = 0, false_alarms_degraded = 0;
  int failed_histories = 0;  ///< histories stopped by an error (not in the other counts)
  double mean_leak_fraction_at_detection = 0.0;  ///< mean fault size at detection
  double mean_detection_lead_h = 0.0;   ///< EoL - detection time
  int horizons_found = 0;
  double mean_prognostic_horizon_h = 0.0;
  int alpha_lambda_evaluated = 0, alpha_lambda_passed = 0;
  double mean_ra_at_lambda = 0.0;
  double mean_cra = 0.0;
  double mean_convergence = 0.0;
  double mean_abs_rul_error_at_lambda_h = 0.0;
};

// A history's entry in the aggregate: failed ones are counted, not scored.
struct ScoredHistory {
  bool failed = false;
  bool degraded = false;
  double eol_h = 0.0;
  HistoryMetrics metrics;
};
AggregateMetrics aggregate_scored(const std::vector<ScoredHistory>& hs);

// The prediction an engine's shared predictor holds once done, at time t_h: the failure-time
// pmf (bins centred on k dt) and its median as the point RUL (the horizon, its lower bound,
// when the median lies beyond it).
template <class Engine>
eval::RulPrediction prediction_from(const Engine& e, double t_h) {
  const auto& f = e.predictor();
  const double dt = f.dt();
  std::vector<double> edges, masses;
  edges.reserve(f.pmf_size() + 1);
  masses.reserve(f.pmf_size());
  for (std::size_t k = 0; k < f.pmf_size(); ++k) {
    edges.push_back((static_cast<double>(k) - 0.5) * dt);
    masses.push_back(f.pmf(k));
  }
  edges.push_back((static_cast<double>(f.pmf_size()) - 0.5) * dt);
  eval::RulPrediction p;
  p.time = t_h;
  const double median = f.rul().median;
  p.rul = std::isfinite(median) ? median : f.rul().horizon;
  p.distribution = eval::RulDistribution::pmf(edges, masses, f.rul().mass_beyond_horizon);
  return p;
}

}  // namespace ehsa::campaign
