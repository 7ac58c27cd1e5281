#pragma once
// Prognostic performance metrics of Saxena et al. (2008), "Metrics for evaluating performance of
// prognostic techniques" (PHM 2008), as summarised in design/PHM.md. Host-only: may allocate,
// reports bad input with std::invalid_argument (naming the argument).
//
// Conventions (chosen so that the worked example of PHM.md comes out exactly; see
// tests/eval/test_prognostic_metrics.cpp):
// - r*(t) = t_EoL - t is the true RUL at prediction time t.
// - Each prediction carries a point RUL (used by RA, CRA and the error series) and a
//   distribution (used for the probability mass P[a, b] by PH and alpha-lambda). A point
//   prediction is a Dirac distribution: P[a, b] is 1 when a <= r <= b (closed interval).
// - t_P, the time of the first prediction, is the first element's time unless given.
// - t_lambda = t_P + lambda (t_EoL - t_P); the alpha-lambda prediction is the first one at or
//   after t_lambda; CRA averages RA (RUL-based) over predictions with t <= t_lambda.
// - Convergence uses Saxena's zero-order-hold geometry by default (M(t) held at M(t_i) over
//   [t_i, t_{i+1}); the last value closes the area and contributes no strip); a trapezoid
//   (piecewise-linear) variant is offered as well.
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

namespace ehsa::eval {

// A predicted RUL distribution in one of the forms a prognoser can emit. probability_in(a, b)
// is the mass in the closed interval [a, b].
class RulDistribution {
 public:
  enum class Kind { kPoint, kSamples, kPmf, kIntervalFunction };

  // Dirac at rul.
  static RulDistribution point(double rul);
  // Weighted samples (weights empty = equal weights); weights must be >= 0 with positive sum.
  static RulDistribution samples(std::vector<double> values, std::vector<double> weights = {});
  // A pmf over contiguous bins [edges[j], edges[j+1]) with masses[j]; mass inside a bin is
  // taken as uniform for partial overlap. mass_beyond is the mass above edges.back() (e.g. the
  // prognoser's mass beyond its horizon); it counts for intervals reaching +inf only.
  static RulDistribution pmf(std::vector<double> edges, std::vector<double> masses,
                             double mass_beyond = 0.0);
  // A failure-time pmf on a step grid, as ehsa::prognosis emits it: step_pmf[k] = P(RUL = k dt),
  // k = 0..K, spread uniformly over the bin [(k - 1/2) dt, (k + 1/2) dt), plus the mass
  // beyond the horizon.
  static RulDistribution from_step_pmf(const std::vector<double>& step_pmf, double dt,
                                       double mass_beyond = 0.0);
  // Any function giving P[a, b] (e.g. a closed-form cdf difference).
  static RulDistribution interval_function(std::function<double(double, double)> fn);

  Kind kind() const noexcept { return kind_; }
  double probability_in(double lo, double hi) const;

 private:
  Kind kind_ = Kind::kPoint;
  double point_ = 0.0;
  std::vector<double> values_;
  std::vector<double> weights_;  // normalised
  std::vector<double> edges_;
  std::vector<double> masses_;  // normalised together with mass_beyond_
  double mass_beyond_ = 0.0;
  std::function<double(double, double)> fn_;
};

struct RulPrediction {
  double time = 0.0;  // prediction time (same unit as t_EoL)
  double rul = 0.0;   // point estimate of the RUL (mean or median, the caller's choice)
  RulDistribution distribution = RulDistribution::point(0.0);

  // A point prediction: distribution = Dirac at rul.
  static RulPrediction point(double time, double rul);
};

// Band around r* that prognostic horizon counts as "inside".
enum class HorizonBand {
  kConstant,  // [r* - alpha t_EoL, r* + alpha t_EoL]   (Saxena 2008; PHM.md)
  kCone,      // [r* (1 - alpha), r* (1 + alpha)]
};
// Which prediction time defines the horizon.
enum class HorizonRule {
  kFirstEntry,   // the first prediction with mass >= beta inside the band
  kStaysInside,  // the first prediction from which every later prediction is inside as well
};

struct HorizonResult {
  bool found = false;
  double horizon = 0.0;     // t_EoL - t_i (0 when not found)
  double entry_time = 0.0;  // t_i
  std::size_t index = 0;    // index of the prediction at t_i
};

HorizonResult prognostic_horizon(const std::vector<RulPrediction>& predictions, double t_eol,
                                 double alpha, double beta, HorizonBand band, HorizonRule rule);

struct AlphaLambdaResult {
  bool evaluated = false;  // false when no prediction lies at or after t_lambda (before t_EoL)
  bool passed = false;
  double t_lambda = 0.0;
  std::size_t index = 0;      // the prediction evaluated
  double probability = 0.0;   // P[(1 - alpha) r*, (1 + alpha) r*]
};

// t_p: time of the first prediction (NaN = predictions.front().time).
AlphaLambdaResult alpha_lambda(const std::vector<RulPrediction>& predictions, double t_eol,
                               double alpha, double lambda, double beta,
                               double t_p = std::numeric_limits<double>::quiet_NaN());

// RA = 1 - |r* - r| / r* for one prediction (Saxena 2008).
double relative_accuracy(const RulPrediction& prediction, double t_eol);

struct RaAtLambdaResult {
  bool evaluated = false;
  double t_lambda = 0.0;
  std::size_t index = 0;
  double ra = 0.0;
};
// RA of the first prediction at or after t_lambda.
RaAtLambdaResult relative_accuracy_at_lambda(
    const std::vector<RulPrediction>& predictions, double t_eol, double lambda,
    double t_p = std::numeric_limits<double>::quiet_NaN());

// Cumulative RA: the mean RA (on RUL, not on time of event) of predictions with
// t <= t_lambda (lambda = 1: every prediction before t_EoL).
double cumulative_relative_accuracy(const std::vector<RulPrediction>& predictions, double t_eol,
                                    double lambda = 1.0,
                                    double t_p = std::numeric_limits<double>::quiet_NaN());

// |r - r*| at every prediction time: the usual error metric M(t) for convergence.
std::vector<double> absolute_error_series(const std::vector<RulPrediction>& predictions,
                                          double t_eol);

enum class ConvergenceGeometry {
  kZeroOrderHold,  // Saxena 2008: strips [t_i, t_{i+1}) of height M(t_i)
  kTrapezoid,      // M linear between prediction times
};

struct ConvergenceResult {
  double centroid_t = 0.0;
  double centroid_m = 0.0;
  double distance = 0.0;  // from (t_p, 0) to the centroid; smaller = faster convergence
};

// times strictly increasing, metric >= 0, at least two points, non-zero area.
// t_p: NaN = times.front().
ConvergenceResult convergence(const std::vector<double>& times, const std::vector<double>& metric,
                              ConvergenceGeometry geometry = ConvergenceGeometry::kZeroOrderHold,
                              double t_p = std::numeric_limits<double>::quiet_NaN());

}  // namespace ehsa::eval
