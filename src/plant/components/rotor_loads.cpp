#include "ehsa/plant/components/rotor_loads.hpp"

#include <cmath>

namespace ehsa::plant {

RotorLoadGenerator::RotorLoadGenerator(const RotorLoadParams& p, ehsa::core::Rng& rng) : p_(p) {
  phase_load_ = 2.0 * M_PI * rng.uniform();
  phase_vib_ = 2.0 * M_PI * rng.uniform();
}

void RotorLoadGenerator::step(double t_s, double dt_s, ehsa::core::Rng& rng) {
  // Exact discrete first-order Markov processes: x_k = a x_(k-1) + s sqrt(1 - a^2) n_k.
  const double am = std::exp(-dt_s / p_.modulation_time_s);
  modulation_ = am * modulation_ + p_.modulation_cv * std::sqrt(1.0 - am * am) * rng.normal();
  const double ab = std::exp(-dt_s / p_.broadband_time_s);
  broadband_prev_ = broadband_;
  broadband_ = broadband_next_;
  broadband_next_ = ab * broadband_next_ + p_.broadband_sd_m * std::sqrt(1.0 - ab * ab) * rng.normal();
  t_ = t_s;
  dt_ = dt_s;
  segment_ = {p_.vibration_amplitude_m, 2.0 * M_PI * nbrev_hz(), phase_vib_, broadband_prev_, broadband_, broadband_next_, t_s, dt_s};
  frame_ = segment_.at(t_s);
}

FrameMotion FrameSegment::at(double t_s) const {
  const double u = (t_s - t0_s) / dt_s;
  const double b0 = broadband_prev_m, b1 = broadband_start_m, b2 = broadband_end_m;
  const double bb = 0.5 * (1.0 - u) * (1.0 - u) * b0 + (0.5 + u - u * u) * b1 + 0.5 * u * u * b2;
  const double bb_rate = ((u - 1.0) * b0 + (1.0 - 2.0 * u) * b1 + u * b2) / dt_s;
  return {amplitude_m * std::sin(omega_rad_s * t_s + phase_rad) + bb,
          amplitude_m * omega_rad_s * std::cos(omega_rad_s * t_s + phase_rad) + bb_rate};
}

PlateLoad RotorLoadGenerator::plate_load(double heave_m, double lon_rad, double lat_rad) const {
  const double w = 2.0 * M_PI * nbrev_hz();
  const double osc = p_.oscillatory_force_n * (1.0 + modulation_) * std::sin(w * t_ + phase_load_);
  return {p_.steady_force_n + p_.heave_gain_n_m * heave_m + osc, -p_.tilt_gain_n_m_rad * lon_rad,
          -p_.tilt_gain_n_m_rad * lat_rad};
}

}  // namespace ehsa::plant
