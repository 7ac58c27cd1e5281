#include "ehsa/plant/components/loads.hpp"

#include <algorithm>
#include <cmath>

namespace ehsa::plant {

namespace {
constexpr double kFt = 0.3048;  // m per ft
}

double isa_density_kg_m3(double altitude_m) {
  // ISA troposphere: rho = 1.225 (1 - 2.25577e-5 h)^4.2559 [S].
  return 1.225 * std::pow(1.0 - 2.25577e-5 * altitude_m, 4.2559);
}

DrydenScale dryden_vertical(double altitude_m, double wind_20ft_m_s) {
  const double h_ft = std::max(altitude_m / kFt, 10.0);
  const double l_ft = h_ft < 2000.0 ? h_ft : 1750.0;
  return DrydenScale{l_ft * kFt, 0.1 * wind_20ft_m_s};
}

double DrydenGust::update(double airspeed_m_s, double dt_s, const DrydenScale& scale,
                          ehsa::core::Rng& rng) {
  const double a = std::exp(-airspeed_m_s * dt_s / scale.length_m);
  w_ = a * w_ + scale.sigma_m_s * std::sqrt(1.0 - a * a) * rng.normal();
  return w_;
}

AeroLoad hinge_load(const LoadParams& l, double airspeed_m_s, double altitude_m, double gust_m_s) {
  return hinge_load_at_density(l, airspeed_m_s, isa_density_kg_m3(altitude_m), gust_m_s);
}

AeroLoad hinge_load_at_density(const LoadParams& l, double airspeed_m_s, double air_density_kg_m3,
                               double gust_m_s) {
  AeroLoad out;
  if (!l.aero_enabled || airspeed_m_s <= 0.0) return out;
  const double q = 0.5 * air_density_kg_m3 * airspeed_m_s * airspeed_m_s;
  const double qsc = q * l.surface_area_m2 * l.surface_chord_m;
  const double alpha = l.alpha_rad + gust_m_s / airspeed_m_s;
  // Rod force = H / r; delta = x / r gives the spring term C_hd q S c / r^2.
  out.force_n = qsc * (l.ch0 + l.ch_alpha_1_rad * alpha) / l.horn_radius_m;
  out.stiffness_n_m = qsc * l.ch_delta_1_rad / (l.horn_radius_m * l.horn_radius_m);
  return out;
}

}  // namespace ehsa::plant
