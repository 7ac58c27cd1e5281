#include "ehsa/features/filter_resistance.hpp"

#include <cmath>
#include <limits>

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
      !finite_nonneg(c.tare_flow_m3_s) || !finite_nonneg(c.turbulent_coef_pa_s2_m6) ||
      !finite_nonneg(c.walther_b) || !std::isfinite(c.walther_a) ||
      !(std::isfinite(c.tare_viscosity_exponent) && std::fabs(c.tare_viscosity_exponent) <= 3.0) ||
      !(finite_nonneg(c.thermal_expansion_1_k) && c.thermal_expansion_1_k < 0.01) ||
      !std::isfinite(c.min_temp_k) || c.min_samples == 0)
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
  warmup_samples_ = c.flow_source == FlowSource::kFlowChannel ? 0u
                                                              : detail::settle_count(5.0 * d[0].tau_s(), sample_hz);
  sample_period_s_ = 1.0 / sample_hz;
  nu40_cst_ = c.walther_b > 0.0 ? walther_nu_cst(313.15, c.walther_a, c.walther_b) : 0.0;
  memo_temp_k_ = std::numeric_limits<double>::quiet_NaN();
  // A frame more than 1.5 sample periods after the previous one follows dropped frames.
  gap_limit_us_ = static_cast<std::uint64_t>(1.5e6 / sample_hz);
  samples_ = used_ = 0;
  sum_ = 0.0;
  return Status::kOk;
}

double FilterResistanceExtractor::raw_flow(const core::SensorFrame& f) noexcept {
  const bool gap = f.time_us > last_time_us_ && f.time_us - last_time_us_ > gap_limit_us_;
  last_time_us_ = f.time_us;
  if (config_.flow_source == FlowSource::kFlowChannel) return f.value[config_.flow_channel];
  if (gap) {
    // Frames were dropped (the engine's screen refuses a frame whose filter dP saturates its
    // range, as in cold oil near the element's end of life): the backward difference would take
    // the position change over the gap for one sample's and read the speed that many times too
    // high (F_fo2 came out 43 % low at c = 0.9 and 0 C). Each speed is held across the gap: the
    // derivative restarts on the ramp of its last speed through the new position.
    for (std::uint32_t i = 0; i < config_.rod_count; ++i) {
      const double v = speed_[i].value();
      speed_[i].reset(f.value[config_.rod_channel[i]] - v * sample_period_s_, v);
    }
  }
  double rectified = 0.0, signed_sum = 0.0;
  for (std::uint32_t i = 0; i < config_.rod_count; ++i) {
    speed_[i].update_screened(f.value[config_.rod_channel[i]]);
    const double q = config_.rod_area_m2[i] * speed_[i].value();
    rectified += std::fabs(q);
    signed_sum += q;
  }
  const double q = config_.flow_source == FlowSource::kRodSpeeds ? rectified : std::fabs(signed_sum);
  return q + tare_at(f);
}

double FilterResistanceExtractor::tare_at(const core::SensorFrame& f) const noexcept {
  if (config_.tare_viscosity_exponent == 0.0) return config_.tare_flow_m3_s;
  const double r = viscosity_ratio(f.value[config_.temp_channel]);
  // Outside the laws' range (a temperature the gate rejects anyway): the 40 C tare.
  if (!(r > 0.0 && r < 1e300)) return config_.tare_flow_m3_s;
  return config_.tare_flow_m3_s * std::pow(r, config_.tare_viscosity_exponent);
}

void FilterResistanceExtractor::begin(const core::SensorFrame& first) noexcept {
  samples_ = used_ = 0;
  sum_ = 0.0;
  last_time_us_ = first.time_us;
  // Filters start at the window's first sample (no start-up transient from zero).
  lp_dp_.reset(first.value[config_.dp_channel]);
  if (config_.flow_source == FlowSource::kFlowChannel) {
    lp_q_.reset(first.value[config_.flow_channel]);
  } else {
    for (std::uint32_t i = 0; i < config_.rod_count; ++i) speed_[i].reset(first.value[config_.rod_channel[i]]);
    lp_q_.reset(tare_at(first));
  }
}

void FilterResistanceExtractor::add(const core::SensorFrame& f) noexcept {
  const double dp_raw = f.value[config_.dp_channel];
  const double q_raw = raw_flow(f);
  if (warmup_samples_ > 0 && samples_ + 1 == warmup_samples_) {
    lp_dp_.reset(dp_raw);  // the rod speeds have settled: both low-passes start here
    lp_q_.reset(q_raw);
  } else {
    lp_dp_.update_screened(dp_raw);
    lp_q_.update_screened(q_raw);
  }
  if (++samples_ <= settle_samples_ || samples_ < warmup_samples_) return;
  const double q = lp_q_.value();
  const double t = f.value[config_.temp_channel];
  if (!(q >= config_.min_flow_m3_s && q > 0.0) || !(t >= config_.min_temp_k)) return;
  const double ratio = viscosity_ratio(t);
  // Beyond the density law's range (1 - alpha (T - 15 C) <= 0, far above any oil temperature)
  // the sample is not used.
  if (!(ratio > 0.0 && ratio < 1e300)) return;
  const double dp = std::fabs(lp_dp_.value()) - config_.turbulent_coef_pa_s2_m6 * q * q;
  sum_ += std::fabs(dp / q) * ratio;
  ++used_;
}

double filter_viscosity_ratio(const FilterResistanceConfig& c, double t) noexcept {
  double r = c.walther_b > 0.0 ? walther_viscosity_ratio_to_40c(t, c.walther_a, c.walther_b)
                               : viscosity_ratio_to_40c(t, c.viscosity);
  if (c.thermal_expansion_1_k > 0.0) r *= density_ratio_to_40c(t, c.thermal_expansion_1_k);
  return r;
}

double FilterResistanceExtractor::viscosity_ratio(double t) const noexcept {
  // One evaluation per sample: the rod sources' tare and the ratio's referral ask for the same
  // temperature (the bit pattern decides; NaN never matches, and is recomputed).
  if (t == memo_temp_k_) return memo_ratio_;
  double r = config_.walther_b > 0.0 ? walther_viscosity_ratio_to_40c(t, config_.walther_a, config_.walther_b, nu40_cst_)
                                     : viscosity_ratio_to_40c(t, config_.viscosity);
  if (config_.thermal_expansion_1_k > 0.0) r *= density_ratio_to_40c(t, config_.thermal_expansion_1_k);
  memo_temp_k_ = t;
  memo_ratio_ = r;
  return r;
}

FeatureResult FilterResistanceExtractor::finish() const noexcept {
  return mean_feature(sum_, used_, config_.min_samples);
}

}  // namespace ehsa::features
