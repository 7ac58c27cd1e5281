#include "ehsa/campaign/features.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "ehsa/features/viscosity.hpp"

namespace ehsa::campaign {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Least-squares slope of y on x with intercept; NaN for fewer than two distinct x.
double ls_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  if (x.size() < 2) return kNaN;
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  return sxx > 0.0 ? sxy / sxx : kNaN;
}

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < idx.size();) {  // average ranks for ties
    std::size_t j = i;
    while (j + 1 < idx.size() && v[idx[j + 1]] == v[idx[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[idx[k]] = 0.5 * static_cast<double>(i + j);
    i = j + 1;
  }
  return r;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n;
  const double mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return (saa > 0.0 && sbb > 0.0) ? sab / std::sqrt(saa * sbb) : 0.0;
}
}  // namespace

const std::vector<std::string>& candidate_names() {
  static const std::vector<std::string> names{"pressure_gain",    "pressure_gain_tc",
                                              "pressure_gain_up", "pressure_gain_down",
                                              "current_gain",     "spool_span",
                                              "flow_gain",        "engine_pressure_gain"};
  return names;
}

FeatureVector compute_candidates(const sim::BitResult& bit) {
  FeatureVector out;
  out.values.assign(candidate_names().size(), kNaN);
  if (!bit.ran || bit.holds.size() < 2) return out;
  std::vector<double> xs, dp, cur;
  for (const sim::BitHold& h : bit.holds) {
    xs.push_back(h.spool_m);
    dp.push_back(h.dp_pa);
    cur.push_back(h.current_a);
  }
  const double kp = std::fabs(ls_slope(xs, dp));
  out.values[0] = kp;
  out.values[1] = kp * features::viscosity_ratio_to_40c(bit.oil_temp_k);
  // Rising and falling branches separately: the spool's hysteresis shifts one against the
  // other, which the pooled fit reads as a slope change.
  const auto peak = static_cast<std::size_t>(std::max_element(dp.begin(), dp.end()) - dp.begin());
  if (peak >= 1) {
    const std::vector<double> x_up(xs.begin(), xs.begin() + static_cast<long>(peak) + 1);
    const std::vector<double> y_up(dp.begin(), dp.begin() + static_cast<long>(peak) + 1);
    out.values[2] = std::fabs(ls_slope(x_up, y_up));
  }
  if (peak + 1 < xs.size()) {
    const std::vector<double> x_dn(xs.begin() + static_cast<long>(peak), xs.end());
    const std::vector<double> y_dn(dp.begin() + static_cast<long>(peak), dp.end());
    out.values[3] = std::fabs(ls_slope(x_dn, y_dn));
  }
  out.values[4] = std::fabs(ls_slope(cur, dp));
  const auto lo = static_cast<std::size_t>(std::min_element(dp.begin(), dp.end()) - dp.begin());
  out.values[5] = std::fabs(xs[peak] - xs[lo]);
  out.values[6] = bit.approach_flow_gain_m_s_per_m;
  return out;
}

CandidateScore score_candidate(const std::string& name, const std::vector<double>& fault,
                               const std::vector<double>& values) {
  CandidateScore s;
  s.name = name;
  std::vector<double> f, v;
  for (std::size_t i = 0; i < fault.size(); ++i) {
    if (std::isfinite(values[i])) {
      f.push_back(fault[i]);
      v.push_back(values[i]);
    }
  }
  if (f.size() < 3) return s;
  s.spearman = pearson(ranks(f), ranks(v));
  // Level statistics.
  std::vector<double> levels = f;
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  std::vector<double> mean(levels.size(), 0.0), m2(levels.size(), 0.0);
  std::vector<int> count(levels.size(), 0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const auto k = static_cast<std::size_t>(std::lower_bound(levels.begin(), levels.end(), f[i]) -
                                            levels.begin());
    ++count[k];
    const double d = v[i] - mean[k];
    mean[k] += d / count[k];
    m2[k] += d * (v[i] - mean[k]);
  }
  if (levels.size() >= 2) {
    int up = 0, down = 0;
    for (std::size_t k = 1; k < levels.size(); ++k) {
      if (mean[k] > mean[k - 1]) ++up;
      if (mean[k] < mean[k - 1]) ++down;
    }
    s.monotonicity = std::fabs(static_cast<double>(up - down)) /
                     static_cast<double>(levels.size() - 1);
    double pooled = 0.0;
    int dof = 0;
    for (std::size_t k = 0; k < levels.size(); ++k) {
      pooled += m2[k];
      dof += count[k] - 1;
    }
    const double sd = dof > 0 ? std::sqrt(pooled / dof) : 0.0;
    const double span = std::fabs(mean.back() - mean.front());
    s.snr_db = sd > 0.0 ? 20.0 * std::log10(span / sd) : std::numeric_limits<double>::infinity();
    const double sd_fail = count.back() > 1 ? std::sqrt(m2.back() / (count.back() - 1)) : 0.0;
    s.prognosability = span > 0.0 ? std::exp(-sd_fail / span) : 0.0;
  }
  s.score = std::fabs(s.spearman) * s.monotonicity * s.prognosability;
  s.healthy_mean = mean.front();
  s.span = mean.back() - mean.front();
  return s;
}

}  // namespace ehsa::campaign
