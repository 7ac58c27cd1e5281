#include "ehsa/campaign/scoring.hpp"

#include <cmath>

#include "ehsa/eval/detection_metrics.hpp"

namespace ehsa::campaign {

HistoryMetrics score_series(const ScoredSeries& s, const MetricsConfig& m) {
  HistoryMetrics out;
  if (s.times.empty()) return out;
  if (s.degraded) {
    const auto o = eval::evaluate_faulty_history(s.times, s.alarm, s.size, s.onset_h);
    out.detected = o.detected;
    out.detection_h = o.detection_time;
    out.leak_fraction_at_detection = o.fault_size_at_detection;
    out.false_alarm = o.false_alarms > 0;
    out.missed = !o.detected;
  } else {
    const auto o = eval::evaluate_healthy_history(s.times, s.alarm);
    out.false_alarm = o.false_alarms > 0;
  }
  const auto& preds = s.predictions;
  out.predictions = static_cast<int>(preds.size());
  if (!s.degraded || preds.size() < 2) return out;
  const double eol = s.eol_h;
  const auto ph = eval::prognostic_horizon(preds, eol, m.horizon_alpha, m.beta,
                                           eval::HorizonBand::kConstant,
                                           eval::HorizonRule::kFirstEntry);
  out.horizon_found = ph.found;
  out.prognostic_horizon_h = ph.horizon;
  const auto al = eval::alpha_lambda(preds, eol, m.alpha_lambda_alpha, m.lambda, m.beta);
  out.alpha_lambda_evaluated = al.evaluated;
  out.alpha_lambda_pass = al.passed;
  if (al.evaluated) out.rul_error_at_lambda_h = preds[al.index].rul - (eol - preds[al.index].time);
  // RA, CRA and convergence need a point RUL: predictions whose median lies beyond the horizon
  // have none and are left out of them (they still count, by their distribution, for PH and
  // alpha-lambda, where the mass beyond the horizon lies outside every band).
  std::vector<eval::RulPrediction> points;
  for (std::size_t i = 0; i < preds.size(); ++i)
    if (i < s.has_point.size() && s.has_point[i]) points.push_back(preds[i]);
  out.point_predictions = static_cast<int>(points.size());
  if (points.size() < 2) return out;
  const double t_p = preds.front().time;
  const auto ra = eval::relative_accuracy_at_lambda(points, eol, m.lambda, t_p);
  out.ra_at_lambda = ra.evaluated ? ra.ra : 0.0;
  // CRA over [t_p, t_lambda]: if every point prediction there had its median beyond the horizon
  // (none is left), the history scores 0, as RA does when it has none at t_lambda.
  const double t_lambda = t_p + m.lambda * (eol - t_p);
  bool point_in_window = false;
  for (const auto& p : points)
    point_in_window = point_in_window || (p.time <= t_lambda && p.time < eol);
  out.cra = point_in_window ? eval::cumulative_relative_accuracy(points, eol, m.lambda, t_p) : 0.0;
  std::vector<double> t, err;
  for (const auto& p : points) {
    t.push_back(p.time);
    err.push_back(std::fabs(p.rul - (eol - p.time)));
  }
  bool positive_area = false;
  for (std::size_t i = 0; i + 1 < err.size(); ++i) positive_area = positive_area || err[i] > 0.0;
  if (positive_area) out.convergence = eval::convergence(t, err).distance;
  return out;
}

AggregateMetrics aggregate_scored(const std::vector<ScoredHistory>& hs) {
  AggregateMetrics a;
  int lead_n = 0, ra_n = 0;
  for (const auto& h : hs) {
    if (h.failed) {
      ++a.failed_histories;
      continue;
    }
    const HistoryMetrics& m = h.metrics;
    if (!h.degraded) {
      ++a.healthy;
      if (m.false_alarm) ++a.false_alarms_healthy;
      continue;
    }
    ++a.degraded;
    if (m.false_alarm) ++a.false_alarms_degraded;
    if (m.missed) ++a.missed;
    if (m.detected) {
      ++a.detected;
      a.mean_leak_fraction_at_detection += m.leak_fraction_at_detection;
      a.mean_detection_lead_h += h.eol_h - m.detection_h;
      ++lead_n;
    }
    if (m.horizon_found) {
      ++a.horizons_found;
      a.mean_prognostic_horizon_h += m.prognostic_horizon_h;
    }
    if (m.alpha_lambda_evaluated) {
      ++a.alpha_lambda_evaluated;
      if (m.alpha_lambda_pass) ++a.alpha_lambda_passed;
      a.mean_ra_at_lambda += m.ra_at_lambda;
      a.mean_cra += m.cra;
      a.mean_convergence += m.convergence;
      a.mean_abs_rul_error_at_lambda_h += std::fabs(m.rul_error_at_lambda_h);
      ++ra_n;
    }
  }
  if (lead_n > 0) {
    a.mean_leak_fraction_at_detection /= lead_n;
    a.mean_detection_lead_h /= lead_n;
  }
  if (a.horizons_found > 0) a.mean_prognostic_horizon_h /= a.horizons_found;
  if (ra_n > 0) {
    a.mean_ra_at_lambda /= ra_n;
    a.mean_cra /= ra_n;
    a.mean_convergence /= ra_n;
    a.mean_abs_rul_error_at_lambda_h /= ra_n;
  }
  return a;
}

}  // namespace ehsa::campaign
