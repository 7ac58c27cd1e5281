#include "ehsa/hil/loop_stats.hpp"

#include <algorithm>
#include <cmath>

namespace ehsa::hil {

double nearest_rank(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double n = static_cast<double>(sorted.size());
  auto rank = static_cast<std::size_t>(std::ceil(q * n));
  if (rank < 1) rank = 1;
  if (rank > sorted.size()) rank = sorted.size();
  return sorted[rank - 1];
}

Percentiles summarize(std::vector<double> samples) {
  Percentiles p;
  p.count = samples.size();
  if (samples.empty()) return p;
  std::sort(samples.begin(), samples.end());
  p.p50 = nearest_rank(samples, 0.50);
  p.p99 = nearest_rank(samples, 0.99);
  p.min = samples.front();
  p.max = samples.back();
  double sum = 0.0;
  for (double v : samples) sum += v;
  p.mean = sum / static_cast<double>(samples.size());
  return p;
}

LoopStats::LoopStats(std::size_t capacity, double nominal_period_s)
    : capacity_(capacity), nominal_s_(nominal_period_s) {
  period_s_.reserve(capacity);
  step_s_.reserve(capacity);
}

void LoopStats::record(double period_s, double step_s) noexcept {
  ++iterations_;
  if (period_s > 0.0) {
    if (period_s > max_period_s_) max_period_s_ = period_s;
    if (period_s_.size() < capacity_) period_s_.push_back(period_s);  // within the reserve
  }
  if (step_s > max_step_s_) max_step_s_ = step_s;
  if (step_s_.size() < capacity_) step_s_.push_back(step_s);
}

Percentiles LoopStats::period() const {
  Percentiles p = summarize(period_s_);
  p.max = max_period_s_;
  return p;
}

Percentiles LoopStats::jitter() const {
  std::vector<double> j(period_s_);
  for (double& v : j) v -= nominal_s_;
  Percentiles p = summarize(std::move(j));
  if (!period_s_.empty()) p.max = max_period_s_ - nominal_s_;
  return p;
}

Percentiles LoopStats::step() const {
  Percentiles p = summarize(step_s_);
  p.max = max_step_s_;
  return p;
}

}  // namespace ehsa::hil
