#pragma once
// Rotor loads on the swash plate and the tail-rotor linkage, and the airframe vibration y_h at
// the actuator mounts (seed 001 sec. 3.4, 5; HELICOPTER.md 1.4 "Swash plate, loads,
// vibration"). Per sample (discrete, outside CVODE like the EHSA's gust), seeded from a
// generator the plant owns:
//  - steady load: compression on the plate F = F_0 + k_h h (collective raises the thrust and
//    the pitch-link loads), moments opposing the cyclic tilt, M = -k_theta theta [E];
//  - oscillatory N_b/rev load: amplitude A_osc at N_b Omega with a phase drawn at start and a
//    slow first-order amplitude modulation (CV sigma_mod, correlation time tau_mod) [E];
//  - frame vibration y_h = A_v sin(N_b Omega t + phi_v) + a broadband first-order Markov
//    component (exact discrete form, drawn one sample ahead; across the samples a uniform
//    quadratic B-spline on the draws: FrameSegment), its speed y_h' from the same expressions.
#include <cmath>

#include "ehsa/core/rng.hpp"

namespace ehsa::plant {

struct RotorLoadParams {
  int blade_count = 4;                    ///< N_b [E]
  double rotor_speed_hz = 4.3;            ///< Omega / (2 pi) [E] (N_b/rev = 17.2 Hz, PHYSICS.md 15-25 Hz)
  double steady_force_n = 30.0e3;         ///< F_0 on the plate, 10 kN per MRA [E]
  double heave_gain_n_m = 2.0e5;          ///< k_h: +2 kN per 10 mm of collective [E]
  double tilt_gain_n_m_rad = 2.0e4;       ///< k_theta [E]
  double oscillatory_force_n = 6.0e3;     ///< N_b/rev amplitude on the plate, 2 kN per MRA [E]
  double modulation_cv = 0.1;             ///< sigma of the amplitude modulation (-) [E]
  double modulation_time_s = 2.0;         ///< its correlation time [E]
  double vibration_amplitude_m = 1.7e-4;  ///< 0.2 g at 17.2 Hz [E]
  double broadband_sd_m = 2.0e-5;         ///< broadband frame motion rms [E]
  double broadband_time_s = 5.0e-3;       ///< its correlation time [E]
};

struct PlateLoad {
  double force_n;      ///< downward on the plate (compression of the MRAs)
  double lon_n_m;
  double lat_n_m;
};
struct FrameMotion {
  double pos_m;
  double vel_m_s;
};
// The frame motion over one sample: the N_b/rev sine evaluated at t, and the broadband part a
// uniform quadratic B-spline on three consecutive draws b_(k-1), b_k, b_(k+1) (the last drawn
// one sample ahead), y = (1-u)^2/2 b_(k-1) + (1/2 + u - u^2) b_k + u^2/2 b_(k+1), u = (t -
// t0)/dt. Position and speed are continuous at the sample instants (the joint's spring and
// damper forces have no steps and no kinks from the broadband part). The linear interpolation
// used before made y_h' a staircase: the joint damper (3e3 N s/m) stepped by ~50 N at every
// sample and rang the 460 Hz sleeve mode (zeta 0.04), 18 of the 23 CVODE steps per sample
// (bench_heli.cpp). The spline is the draws' 3-tap average at the knots: knot rms
// sd sqrt((1 + a)/2), a = exp(-dt/tau) (0.954 sd at the reference 5 ms).
struct FrameSegment {
  double amplitude_m = 0.0;
  double omega_rad_s = 0.0;
  double phase_rad = 0.0;
  double broadband_prev_m = 0.0;   ///< b_(k-1)
  double broadband_start_m = 0.0;  ///< b_k
  double broadband_end_m = 0.0;    ///< b_(k+1)
  double t0_s = 0.0;
  double dt_s = 1.0e-3;
  FrameMotion at(double t_s) const;
};

class RotorLoadGenerator {
 public:
  // The phases are drawn here; a fresh generator with the same seed repeats every value.
  RotorLoadGenerator(const RotorLoadParams& p, ehsa::core::Rng& rng);
  // Advance to time t (one call per sample, dt > 0) and return the load on the plate at pose
  // (heave h, tilts) and the frame motion.
  void step(double t_s, double dt_s, ehsa::core::Rng& rng);
  PlateLoad plate_load(double heave_m, double lon_rad, double lat_rad) const;
  // New amplitudes and gains from the next step (the phases and the Markov states are kept).
  void set_params(const RotorLoadParams& p) { p_ = p; }
  FrameMotion frame() const { return frame_; }
  const FrameSegment& frame_segment() const { return segment_; }
  double nbrev_hz() const { return p_.blade_count * p_.rotor_speed_hz; }

 private:
  RotorLoadParams p_;
  double phase_load_ = 0.0, phase_vib_ = 0.0;
  double modulation_ = 0.0, broadband_prev_ = 0.0, broadband_ = 0.0, broadband_next_ = 0.0;
  FrameSegment segment_;
  double t_ = 0.0, dt_ = 1.0e-3;
  FrameMotion frame_{0.0, 0.0};
};

}  // namespace ehsa::plant
