#include "ehsa/features/filter_resistance.hpp"

#include <cmath>

namespace ehsa::features {

using core::Status;

namespace {
bool finite_nonneg(double x) noexcept { return std::isfinite(x) && x >= 0.0; }
}  // namespace
using detail::channel_ok;

Status FilterResistanceExtractor::configure(const FilterResistanceConfig& c,
                                            double sample_hz) noexcept {
  if (!(std::isfinite(sample_hz) && sample_hz > 0.0)) return Status::kInvalidArgument;
  if (!channel_ok(c.dp_channel) || !channel_ok(c.temp_channel)) return Status::kInvalidArgument;
  if (!detail::settle_ok(c.settle_s) || !finite_nonneg(c.min_flow_m3_s) ||
      !finite_nonneg(c.tare_flow_m3_s) || !std::isfinite(c.min_temp_k) || c.min_samples == 0)
    return Status::kInvalidArgument;
  if (!(c.viscosity.c_k < c.min_temp_k) || !std::isfinite(c.viscosity.a) ||
      !std::isfinite(c.viscosity.b_k))
    return Status::kInvalidArgument;  // the law must be defined over the gate's temperatures
  if (c.flow_source == FlowSource::kFlowChannel) {
    if (!channel_ok(c.flow_channel)) return Status::kInvalidArgument;
  } else if (c.flow_source == FlowSource::kRodSpeeds || c.flow_source == FlowSource::kRodSpeedsSigned) {
    if (c.rod_count == 0 || c.rod_count > kMaxFlowRods) return Status::kInvalidArgument;
    for (std::uint32_t i = 0; i < c.rod_count; ++i)
      if (!channel_ok(c.rod_channel[i]) || !(std::isfinite(c.rod_area_m2[i]) && c.rod_area_m2[i] > 0.0))
        return Status::kInvalidArgument;
  } else {
    return Status::kInvalidArgument;
  }
  // The filters, validated on trial copies so a refusal changes nothing.
  signal::LowPass2 dp, q;
  Status s = dp.configure(c.cutoff_hz, sample_hz);
  if (s == Status::kOk) s = q.configure(c.cutoff_hz, sample_hz);
  signal::Derivative d[kMaxFlowRods];
  for (std::uint32_t i = 0; s == Status::kOk && i < kMaxFlowRods; ++i)
    s = d[i].configure(c.speed_bandwidth_hz, sample_hz);
  if (s != Status::kOk) return s;
  config_ = c;
  lp_dp_ = dp;
  lp_q_ = q;
  for (std::uint32_t i = 0; i < kMaxFlowRods; ++i) speed_[i] = d[i];
  settle_samples_ = detail::settle_count(c.settle_s, sample_hz);
  samples_ = used_ = 0;
  sum_ = 0.0;
  return Status::kOk;
}

double FilterResistanceExtractor::raw_flow(const core::SensorFrame& f) noexcept {
  if (config_.flow_source == FlowSource::kFlowChannel) return f.value[config_.flow_channel];
  double rectified = 0.0, signed_sum = 0.0;
  for (std::uint32_t i = 0; i < config_.rod_count; ++i) {
    speed_[i].update_screened(f.value[config_.rod_channel[i]]);
    const double q = config_.rod_area_m2[i] * speed_[i].value();
    rectified += std::fabs(q);
    signed_sum += q;
  }
  const double q = config_.flow_source == FlowSource::kRodSpeeds ? rectified : std::fabs(signed_sum);
  return q + config_.tare_flow_m3_s;
}

void FilterResistanceExtractor::begin(const core::SensorFrame& first) noexcept {
  samples_ = used_ = 0;
  sum_ = 0.0;
  // Filters start at the window's first sample (no start-up transient from zero).
  lp_dp_.reset(first.value[config_.dp_channel]);
  if (config_.flow_source == FlowSource::kFlowChannel) {
    lp_q_.reset(first.value[config_.flow_channel]);
  } else {
    for (std::uint32_t i = 0; i < config_.rod_count; ++i) speed_[i].reset(first.value[config_.rod_channel[i]]);
    lp_q_.reset(config_.tare_flow_m3_s);
  }
}

void FilterResistanceExtractor::add(const core::SensorFrame& f) noexcept {
  lp_dp_.update_screened(f.value[config_.dp_channel]);
  lp_q_.update_screened(raw_flow(f));
  if (++samples_ <= settle_samples_) return;
  const double q = lp_q_.value();
  const double t = f.value[config_.temp_channel];
  if (!(q >= config_.min_flow_m3_s && q > 0.0) || !(t >= config_.min_temp_k)) return;
  sum_ += std::fabs(lp_dp_.value() / q) * viscosity_ratio_to_40c(t, config_.viscosity);
  ++used_;
}

FeatureResult FilterResistanceExtractor::finish() const noexcept {
  return mean_feature(sum_, used_, config_.min_samples);
}

}  // namespace ehsa::features
