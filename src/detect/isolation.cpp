#include "ehsa/detect/isolation.hpp"

#include <cmath>

namespace ehsa::detect {

namespace {
constexpr double kSignatureLimit = 1e6;
constexpr double kDeviationLimit = 1e150;
}  // namespace

core::Status validate(const IsolationConfig& c) noexcept {
  if (c.feature_count == 0 || c.hypothesis_count == 0) return core::Status::kInvalidArgument;
  if (c.feature_count > kMaxIsolationFeatures || c.hypothesis_count > kMaxIsolationHypotheses)
    return core::Status::kCapacityExceeded;
  if (!std::isfinite(c.noise_sd) || !std::isfinite(c.unexplained_chi2)) return core::Status::kNotFinite;
  if (!(c.noise_sd > 0.0) || c.unexplained_chi2 < 0.0) return core::Status::kInvalidArgument;
  for (std::uint32_t h = 0; h < c.hypothesis_count; ++h) {
    if (!std::isfinite(c.prior[h])) return core::Status::kNotFinite;
    if (!(c.prior[h] > 0.0)) return core::Status::kInvalidArgument;
    for (std::uint32_t m = 0; m < c.feature_count; ++m) {
      if (!std::isfinite(c.signature[h][m])) return core::Status::kNotFinite;
      if (std::fabs(c.signature[h][m]) > kSignatureLimit) return core::Status::kInvalidArgument;
    }
  }
  return core::Status::kOk;
}

core::Status isolate(const IsolationConfig& c, const double* z, IsolationResult& out) noexcept {
  if (z == nullptr) return core::Status::kInvalidArgument;
  const core::Status s = validate(c);
  if (s != core::Status::kOk) return s;
  for (std::uint32_t m = 0; m < c.feature_count; ++m)
    if (!(std::fabs(z[m]) <= kDeviationLimit)) return core::Status::kNotFinite;  // NaN fails too

  const double inv_var = 1.0 / (c.noise_sd * c.noise_sd);
  IsolationResult r;
  double loglik[kMaxIsolationHypotheses];
  double residual[kMaxIsolationHypotheses];
  double best_log = -HUGE_VAL;
  for (std::uint32_t h = 0; h < c.hypothesis_count; ++h) {
    const double* sh = c.signature[h];
    double zs = 0.0, ss = 0.0;
    for (std::uint32_t m = 0; m < c.feature_count; ++m) {
      zs += z[m] * sh[m];
      ss += sh[m] * sh[m];
    }
    const double alpha = ss > 0.0 && zs > 0.0 ? zs / ss : 0.0;
    double res = 0.0;
    for (std::uint32_t m = 0; m < c.feature_count; ++m) {
      const double e = z[m] - alpha * sh[m];
      res += e * e;
    }
    r.size[h] = alpha;
    residual[h] = res * inv_var;
    loglik[h] = std::log(c.prior[h]) - 0.5 * residual[h];
    if (loglik[h] > best_log) {  // first of equals wins: a fixed order
      best_log = loglik[h];
      r.best = h;
    }
  }
  double total = 0.0;
  for (std::uint32_t h = 0; h < c.hypothesis_count; ++h) {
    r.posterior[h] = std::exp(loglik[h] - best_log);  // <= 1, the best's is exactly 1
    total += r.posterior[h];
  }
  for (std::uint32_t h = 0; h < c.hypothesis_count; ++h) r.posterior[h] /= total;
  r.confidence = r.posterior[r.best];
  r.residual_chi2 = residual[r.best];
  r.unexplained = c.unexplained_chi2 > 0.0 && r.residual_chi2 > c.unexplained_chi2;
  out = r;
  return core::Status::kOk;
}

}  // namespace ehsa::detect
