#pragma once
// Aerodynamic hinge load and Dryden turbulence (PHYSICS.md "Equations" and "Dryden
// turbulence", MIL-F-8785C). Per-sample quantities; the hinge moment is linear in the surface
// deflection, so the right-hand side sees a constant force plus a spring.
#include <cstdint>

#include "ehsa/core/rng.hpp"
#include "ehsa/plant/components/component_params.hpp"

namespace ehsa::plant {

// ISA troposphere density (kg/m^3) at pressure altitude h (m), valid below 11 km.
double isa_density_kg_m3(double altitude_m);

// Dryden vertical-gust scale and intensity at low altitude (MIL-F-8785C, in feet inside):
// L_w = h (>= 10 ft), sigma_w = 0.1 W20; above 2000 ft L = 1750 ft and sigma_w stays 0.1 W20.
struct DrydenScale {
  double length_m;
  double sigma_m_s;
};
DrydenScale dryden_vertical(double altitude_m, double wind_20ft_m_s);

// Exact discrete first-order Markov form: a = exp(-V T / L), w_k = a w_(k-1) + s sqrt(1 - a^2) n_k.
// Its stationary standard deviation is s for any T (what the variance test checks).
class DrydenGust {
 public:
  // n_k is drawn from `rng` (owned by the plant, so the stream is seeded and reproducible).
  double update(double airspeed_m_s, double dt_s, const DrydenScale& scale, ehsa::core::Rng& rng);
  double value() const { return w_; }
  void reset() { w_ = 0.0; }

 private:
  double w_ = 0.0;
};

// Force at the rod from H = q S c [C_h0 + C_ha (alpha + w_g / V) + C_hd delta], delta = x / r:
// F = force_n + stiffness_n_m * x (x: surface position at the rod end).
struct AeroLoad {
  double force_n = 0.0;
  double stiffness_n_m = 0.0;
};
AeroLoad hinge_load(const LoadParams& l, double airspeed_m_s, double altitude_m, double gust_m_s);
// The same with the air density given (the plant caches it: altitude changes slowly).
AeroLoad hinge_load_at_density(const LoadParams& l, double airspeed_m_s, double air_density_kg_m3,
                               double gust_m_s);

}  // namespace ehsa::plant
