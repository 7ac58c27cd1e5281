#include "ehsa/sim/scenario.hpp"

#include <cmath>
#include <utility>

namespace ehsa::sim {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
}  // namespace

double chirp_phase_rad(double tau_s, double f0_hz, double f1_hz, double sweep_s,
                       SweepKind kind) {
  if (tau_s <= 0.0) return 0.0;
  const double tau = std::fmin(tau_s, sweep_s);
  double cycles = 0.0;
  if (kind == SweepKind::kLog && f0_hz != f1_hz) {
    // integral of f0 k^(t/T) dt = f0 T (k^(tau/T) - 1) / ln k
    const double ln_k = std::log(f1_hz / f0_hz);
    cycles = f0_hz * sweep_s * (std::exp(ln_k * tau / sweep_s) - 1.0) / ln_k;
  } else {
    cycles = f0_hz * tau + 0.5 * (f1_hz - f0_hz) * tau * tau / sweep_s;
  }
  if (tau_s > sweep_s) cycles += f1_hz * (tau_s - sweep_s);
  return kTwoPi * cycles;
}

CommandProfile::CommandProfile(ScenarioSpec spec) : spec_(std::move(spec)) {
  double t = 0.0;
  double level = spec_.offset_m;
  for (const BitSegment& s : spec_.segments) {
    starts_s_.push_back(t);
    from_m_.push_back(level);
    t += s.duration_s;
    // An open-loop segment has no position level: the level before it carries on.
    if (s.kind != SegmentKind::kCurrent) level = s.level_m;
  }
  bit_length_s_ = t;
  end_level_m_ = level;
}

double CommandProfile::load_force_n(double t_s) const {
  const LoadProfile& l = spec_.load;
  if (t_s < l.start_s) return 0.0;
  const double tau = t_s - l.start_s;
  const double rise = (l.rise_s > 0.0 && tau < l.rise_s) ? tau / l.rise_s : 1.0;
  return l.force_n * rise + l.amplitude_n * std::sin(kTwoPi * l.frequency_hz * tau);
}

CommandSample CommandProfile::bit_at(double t_s) const {
  CommandSample c;
  c.ext_force_n = load_force_n(t_s);
  if (spec_.segments.empty()) {
    c.pos_cmd_m = spec_.offset_m;
    return c;
  }
  if (t_s >= bit_length_s_) {
    // After the profile: hold the last level, phase back to idle.
    c.pos_cmd_m = end_level_m_;
    return c;
  }
  std::size_t i = 0;
  while (i + 1 < starts_s_.size() && t_s >= starts_s_[i + 1]) ++i;
  const BitSegment& s = spec_.segments[i];
  const double tau = t_s < starts_s_[i] ? 0.0 : t_s - starts_s_[i];
  c.phase = core::Phase::kBit;
  c.segment = static_cast<int>(i);
  c.ext_force_n += s.force_n;
  switch (s.kind) {
    case SegmentKind::kHold:
      c.pos_cmd_m = s.level_m;
      break;
    case SegmentKind::kRamp:
      c.pos_cmd_m = from_m_[i] + (s.level_m - from_m_[i]) * tau / s.duration_s;
      break;
    case SegmentKind::kSine:
      c.pos_cmd_m = s.level_m + s.amplitude_m * std::sin(kTwoPi * s.frequency_hz * tau);
      break;
    case SegmentKind::kCurrent:
      c.pos_cmd_m = from_m_[i];  // ignored by the plant while open loop
      c.open_loop = true;
      c.current_cmd_a = s.current_a;
      break;
  }
  return c;
}

CommandSample CommandProfile::at(double t_s) const {
  if (spec_.type == ScenarioType::kBit) return bit_at(t_s);
  CommandSample c;
  c.phase = spec_.environment.on_ground ? core::Phase::kIdle : core::Phase::kFlight;
  c.ext_force_n = load_force_n(t_s);
  const double tau = t_s - spec_.start_s;
  const double x0 = spec_.offset_m;
  switch (spec_.type) {
    case ScenarioType::kStep:
      c.pos_cmd_m = tau >= 0.0 ? x0 + spec_.amplitude_m : x0;
      break;
    case ScenarioType::kSine:
      c.pos_cmd_m =
          tau >= 0.0 ? x0 + spec_.amplitude_m * std::sin(kTwoPi * spec_.frequency_hz * tau) : x0;
      break;
    case ScenarioType::kChirp:
      c.pos_cmd_m = tau >= 0.0 ? x0 + spec_.amplitude_m *
                                          std::sin(chirp_phase_rad(tau, spec_.f0_hz, spec_.f1_hz,
                                                                   spec_.sweep_s, spec_.sweep))
                               : x0;
      break;
    case ScenarioType::kRamp: {
      if (tau <= 0.0) {
        c.pos_cmd_m = x0;
      } else {
        const double x = x0 + spec_.rate_m_s * tau;
        // Stop at end_m: the loader guarantees the slope points from offset_m to end_m.
        c.pos_cmd_m = spec_.rate_m_s > 0.0 ? std::fmin(x, spec_.end_m) : std::fmax(x, spec_.end_m);
      }
      break;
    }
    case ScenarioType::kHoldLoad:
      c.pos_cmd_m = x0;
      break;
    case ScenarioType::kBit:
      break;
  }
  return c;
}

}  // namespace ehsa::sim
