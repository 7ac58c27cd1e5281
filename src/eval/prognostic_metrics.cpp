// Saxena et al. (2008) prognostic metrics; conventions documented in the header.
#include "ehsa/eval/prognostic_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace ehsa::eval {
namespace {

void require(bool condition, const char* what) {
  if (!condition) throw std::invalid_argument(std::string("ehsa::eval: ") + what);
}

void check_sequence(const std::vector<RulPrediction>& predictions, double t_eol) {
  require(!predictions.empty(), "predictions must not be empty");
  require(std::isfinite(t_eol), "t_eol must be finite");
  for (std::size_t i = 0; i < predictions.size(); ++i) {
    require(std::isfinite(predictions[i].time) && std::isfinite(predictions[i].rul),
            "prediction time and rul must be finite");
    require(i == 0 || predictions[i].time > predictions[i - 1].time,
            "prediction times must be strictly increasing");
  }
}

double resolve_t_p(const std::vector<RulPrediction>& predictions, double t_p) {
  return std::isnan(t_p) ? predictions.front().time : t_p;
}

double true_rul(double t_eol, double t) { return t_eol - t; }

}  // namespace

RulDistribution RulDistribution::point(double rul) {
  require(std::isfinite(rul), "point rul must be finite");
  RulDistribution d;
  d.kind_ = Kind::kPoint;
  d.point_ = rul;
  return d;
}

RulDistribution RulDistribution::samples(std::vector<double> values, std::vector<double> weights) {
  require(!values.empty(), "samples must not be empty");
  if (weights.empty()) weights.assign(values.size(), 1.0);
  require(weights.size() == values.size(), "samples and weights must have the same size");
  double total = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    require(std::isfinite(values[i]), "samples must be finite");
    require(std::isfinite(weights[i]) && weights[i] >= 0.0, "weights must be finite and >= 0");
    total += weights[i];
  }
  require(total > 0.0, "weights must have a positive sum");
  for (double& w : weights) w /= total;
  RulDistribution d;
  d.kind_ = Kind::kSamples;
  d.values_ = std::move(values);
  d.weights_ = std::move(weights);
  return d;
}

RulDistribution RulDistribution::pmf(std::vector<double> edges, std::vector<double> masses,
                                     double mass_beyond) {
  require(edges.size() >= 2 && masses.size() + 1 == edges.size(),
          "pmf needs n + 1 edges for n masses (n >= 1)");
  require(std::isfinite(mass_beyond) && mass_beyond >= 0.0, "mass_beyond must be >= 0");
  double total = mass_beyond;
  for (std::size_t j = 0; j < masses.size(); ++j) {
    require(std::isfinite(edges[j + 1]) && std::isfinite(edges[j]) && edges[j + 1] > edges[j],
            "pmf edges must be finite and strictly increasing");
    require(std::isfinite(masses[j]) && masses[j] >= 0.0, "pmf masses must be >= 0");
    total += masses[j];
  }
  require(total > 0.0, "pmf must have a positive total mass");
  for (double& m : masses) m /= total;
  RulDistribution d;
  d.kind_ = Kind::kPmf;
  d.edges_ = std::move(edges);
  d.masses_ = std::move(masses);
  d.mass_beyond_ = mass_beyond / total;
  return d;
}

RulDistribution RulDistribution::from_step_pmf(const std::vector<double>& step_pmf, double dt,
                                               double mass_beyond) {
  require(!step_pmf.empty(), "step pmf must not be empty");
  require(std::isfinite(dt) && dt > 0.0, "step pmf needs dt > 0");
  std::vector<double> edges(step_pmf.size() + 1);
  for (std::size_t k = 0; k <= step_pmf.size(); ++k)
    edges[k] = (static_cast<double>(k) - 0.5) * dt;
  return pmf(std::move(edges), step_pmf, mass_beyond);
}

RulDistribution RulDistribution::interval_function(std::function<double(double, double)> fn) {
  require(static_cast<bool>(fn), "interval function must be callable");
  RulDistribution d;
  d.kind_ = Kind::kIntervalFunction;
  d.fn_ = std::move(fn);
  return d;
}

double RulDistribution::probability_in(double lo, double hi) const {
  require(!std::isnan(lo) && !std::isnan(hi), "interval bounds must not be NaN");
  if (hi < lo) return 0.0;
  switch (kind_) {
    case Kind::kPoint:
      return (point_ >= lo && point_ <= hi) ? 1.0 : 0.0;
    case Kind::kSamples: {
      double p = 0.0;
      for (std::size_t i = 0; i < values_.size(); ++i)
        if (values_[i] >= lo && values_[i] <= hi) p += weights_[i];
      return std::min(p, 1.0);
    }
    case Kind::kPmf: {
      double p = 0.0;
      for (std::size_t j = 0; j < masses_.size(); ++j) {
        const double a = std::max(lo, edges_[j]);
        const double b = std::min(hi, edges_[j + 1]);
        if (b > a) p += masses_[j] * (b - a) / (edges_[j + 1] - edges_[j]);
      }
      if (std::isinf(hi) && hi > 0.0) p += mass_beyond_;
      return std::min(p, 1.0);
    }
    case Kind::kIntervalFunction:
      return fn_(lo, hi);
  }
  return 0.0;
}

RulPrediction RulPrediction::point(double time, double rul) {
  RulPrediction p;
  p.time = time;
  p.rul = rul;
  p.distribution = RulDistribution::point(rul);
  return p;
}

HorizonResult prognostic_horizon(const std::vector<RulPrediction>& predictions, double t_eol,
                                 double alpha, double beta, HorizonBand band, HorizonRule rule) {
  check_sequence(predictions, t_eol);
  require(alpha > 0.0 && alpha < 1.0, "alpha must be in (0, 1)");
  require(beta > 0.0 && beta <= 1.0, "beta must be in (0, 1]");
  std::vector<bool> inside(predictions.size(), false);
  for (std::size_t i = 0; i < predictions.size(); ++i) {
    const double r_star = true_rul(t_eol, predictions[i].time);
    double lo = 0.0, hi = 0.0;
    if (band == HorizonBand::kConstant) {
      lo = r_star - alpha * t_eol;
      hi = r_star + alpha * t_eol;
    } else {
      lo = r_star * (1.0 - alpha);
      hi = r_star * (1.0 + alpha);
    }
    inside[i] = predictions[i].distribution.probability_in(lo, hi) >= beta;
  }
  HorizonResult result;
  for (std::size_t i = 0; i < predictions.size(); ++i) {
    if (!inside[i]) continue;
    if (rule == HorizonRule::kStaysInside &&
        !std::all_of(inside.begin() + static_cast<std::ptrdiff_t>(i), inside.end(),
                     [](bool b) { return b; }))
      continue;
    result.found = true;
    result.index = i;
    result.entry_time = predictions[i].time;
    result.horizon = t_eol - predictions[i].time;
    break;
  }
  return result;
}

namespace {
// Index of the first prediction at or after t_lambda and before t_EoL; size() when none.
std::size_t lambda_index(const std::vector<RulPrediction>& predictions, double t_eol,
                         double t_lambda) {
  for (std::size_t i = 0; i < predictions.size(); ++i)
    if (predictions[i].time >= t_lambda && predictions[i].time < t_eol) return i;
  return predictions.size();
}
}  // namespace

AlphaLambdaResult alpha_lambda(const std::vector<RulPrediction>& predictions, double t_eol,
                               double alpha, double lambda, double beta, double t_p) {
  check_sequence(predictions, t_eol);
  require(alpha > 0.0 && alpha < 1.0, "alpha must be in (0, 1)");
  require(lambda >= 0.0 && lambda <= 1.0, "lambda must be in [0, 1]");
  require(beta > 0.0 && beta <= 1.0, "beta must be in (0, 1]");
  t_p = resolve_t_p(predictions, t_p);
  AlphaLambdaResult result;
  result.t_lambda = t_p + lambda * (t_eol - t_p);
  const std::size_t i = lambda_index(predictions, t_eol, result.t_lambda);
  if (i == predictions.size()) return result;
  const double r_star = true_rul(t_eol, predictions[i].time);
  result.evaluated = true;
  result.index = i;
  result.probability =
      predictions[i].distribution.probability_in((1.0 - alpha) * r_star, (1.0 + alpha) * r_star);
  result.passed = result.probability >= beta;
  return result;
}

double relative_accuracy(const RulPrediction& prediction, double t_eol) {
  const double r_star = true_rul(t_eol, prediction.time);
  require(r_star > 0.0, "relative accuracy needs a prediction before t_eol");
  return 1.0 - std::fabs(r_star - prediction.rul) / r_star;
}

RaAtLambdaResult relative_accuracy_at_lambda(const std::vector<RulPrediction>& predictions,
                                             double t_eol, double lambda, double t_p) {
  check_sequence(predictions, t_eol);
  require(lambda >= 0.0 && lambda <= 1.0, "lambda must be in [0, 1]");
  t_p = resolve_t_p(predictions, t_p);
  RaAtLambdaResult result;
  result.t_lambda = t_p + lambda * (t_eol - t_p);
  const std::size_t i = lambda_index(predictions, t_eol, result.t_lambda);
  if (i == predictions.size()) return result;
  result.evaluated = true;
  result.index = i;
  result.ra = relative_accuracy(predictions[i], t_eol);
  return result;
}

double cumulative_relative_accuracy(const std::vector<RulPrediction>& predictions, double t_eol,
                                    double lambda, double t_p) {
  check_sequence(predictions, t_eol);
  require(lambda >= 0.0 && lambda <= 1.0, "lambda must be in [0, 1]");
  t_p = resolve_t_p(predictions, t_p);
  const double t_lambda = t_p + lambda * (t_eol - t_p);
  double sum = 0.0;
  std::size_t n = 0;
  for (const RulPrediction& p : predictions) {
    if (p.time > t_lambda || p.time >= t_eol) continue;
    sum += relative_accuracy(p, t_eol);
    ++n;
  }
  require(n > 0, "cumulative relative accuracy needs a prediction in [t_p, t_lambda]");
  return sum / static_cast<double>(n);
}

std::vector<double> absolute_error_series(const std::vector<RulPrediction>& predictions,
                                          double t_eol) {
  check_sequence(predictions, t_eol);
  std::vector<double> e;
  e.reserve(predictions.size());
  for (const RulPrediction& p : predictions) e.push_back(std::fabs(p.rul - true_rul(t_eol, p.time)));
  return e;
}

ConvergenceResult convergence(const std::vector<double>& times, const std::vector<double>& metric,
                              ConvergenceGeometry geometry, double t_p) {
  require(times.size() >= 2 && times.size() == metric.size(),
          "convergence needs >= 2 points and as many metric values as times");
  for (std::size_t i = 0; i < times.size(); ++i) {
    require(std::isfinite(times[i]) && std::isfinite(metric[i]) && metric[i] >= 0.0,
            "convergence needs finite times and finite metric values >= 0");
    require(i == 0 || times[i] > times[i - 1], "convergence times must be strictly increasing");
  }
  if (std::isnan(t_p)) t_p = times.front();
  double area = 0.0, moment_t = 0.0, moment_m = 0.0;
  for (std::size_t i = 0; i + 1 < times.size(); ++i) {
    const double t0 = times[i], t1 = times[i + 1];
    const double m0 = metric[i], m1 = metric[i + 1];
    if (geometry == ConvergenceGeometry::kZeroOrderHold) {
      // Saxena 2008: x_c = sum 0.5 (t_{i+1}^2 - t_i^2) M_i / sum (t_{i+1} - t_i) M_i,
      //              y_c = sum 0.5 (t_{i+1} - t_i) M_i^2 / sum (t_{i+1} - t_i) M_i.
      area += (t1 - t0) * m0;
      moment_t += 0.5 * (t1 * t1 - t0 * t0) * m0;
      moment_m += 0.5 * (t1 - t0) * m0 * m0;
    } else {
      const double s = m0 + m1;
      if (s <= 0.0) continue;
      const double a = 0.5 * (t1 - t0) * s;
      // Trapezoid centroid: t0 + h (m0 + 2 m1) / (3 (m0 + m1)),
      // height (m0^2 + m0 m1 + m1^2) / (3 (m0 + m1)).
      area += a;
      moment_t += a * (t0 + (t1 - t0) * (m0 + 2.0 * m1) / (3.0 * s));
      moment_m += a * (m0 * m0 + m0 * m1 + m1 * m1) / (3.0 * s);
    }
  }
  require(area > 0.0, "convergence needs a metric with non-zero area");
  ConvergenceResult r;
  r.centroid_t = moment_t / area;
  r.centroid_m = moment_m / area;
  r.distance = std::hypot(r.centroid_t - t_p, r.centroid_m);
  return r;
}

}  // namespace ehsa::eval
