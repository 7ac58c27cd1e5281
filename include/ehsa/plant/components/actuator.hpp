#pragma once
// Actuator components (PHYSICS.md "Equations"; seed 000 section 3): chamber continuity with a
// pressure/temperature/air-dependent bulk modulus and dead volumes, internal leakage (seed 000
// eq. 1), seal friction depending on the chamber pressures and viscous friction (the end stops
// and the masses are in mechanics.hpp). Each is a free function of its local state and port
// pressures, so the helicopter's tandem actuator (four chambers on one rod) reuses them.
#include <cmath>

#include "ehsa/plant/components/component_params.hpp"
#include "ehsa/plant/components/fluid.hpp"
#include "ehsa/plant/components/smooth.hpp"

namespace ehsa::plant {

// Internal leakage 1 -> 2, seed 000 eq. (1): Q = k1 dp + k2 sqrt(|dp|) sgn(dp), the root made
// smooth as dp / (dp^2 + dp0^2)^(1/4). The smoothing changes the k2 term by the factor
// (1 + dp0^2 / dp^2)^(-1/4): -0.25 % at |dp| = 10 dp0 (10 bar with the default dp0 = 1 bar),
// -2.5e-5 % at 100 dp0; below dp0 the term is laminar-like, slope k2 / sqrt(dp0).
template <class T>
T internal_leakage(const LeakageParams& l, const T& dp) {
  T q = l.k1_m3_s_pa * dp;
  if (l.k2_m3_s_sqrtpa != 0.0) q += l.k2_m3_s_sqrtpa * signed_root(dp, l.k2_transition_pa);
  return q;
}

// Chamber continuity: (V / beta_e(p)) p' = Q_in - dV/dt. Returns p'.
template <class T>
T chamber_pressure_rate(const FluidState& fs, const T& p, const T& volume, const T& q_in,
                        const T& dvolume_dt) {
  return effective_bulk_modulus(fs, p) / volume * (q_in - dvolume_dt);
}

// Seal friction [F0 + c_p (p1 + p2)] sgn(v) with a smooth sign, plus viscous B v. Opposes v.
template <class T>
T seal_friction(const FrictionParams& f, const T& p1, const T& p2, const T& v) {
  return (f.seal_breakaway_n + f.seal_pressure_coef_n_pa * (p1 + p2)) *
             soft_sign(v, f.seal_velocity_m_s) +
         f.viscous_n_s_m * v;
}

}  // namespace ehsa::plant
