#include "ehsa/plant/ehsa_model.hpp"

#include <cmath>

namespace ehsa::plant {

EhsaModel::EhsaModel(const EhsaParams& p) { set_params(p); }

void EhsaModel::set_params(const EhsaParams& p) {
  p_ = p;
  half_stroke_ = 0.5 * p_.actuator.stroke_m;
  v01_ = p_.actuator.dead_volume_1_m3 + p_.actuator.area_1_m2 * half_stroke_;
  v02_ = p_.actuator.dead_volume_2_m3 + p_.actuator.area_2_m2 * half_stroke_;
  fluid_dirty_ = true;
  set_inputs(in_);
}

void EhsaModel::set_inputs(const ModelInputs& in) {
  in_ = in;
  // Temperature and supply change slowly: fluid properties and the valve coefficients (pow,
  // exp, log) are recomputed only when they move, the current command every sample.
  if (fluid_dirty_ || in.temp_k != fluid_temp_k_ || in.supply_pa != fluid_supply_pa_ ||
      in.return_pa != sv_.pr) {
    fs_ = make_fluid_state(p_.fluid, in.temp_k, 0.5 * (in.supply_pa + in.return_pa));
    sv_ = make_servovalve_const(p_.servovalve, fs_, in.supply_pa, in.return_pa, in.temp_k);
    fluid_temp_k_ = in.temp_k;
    fluid_supply_pa_ = in.supply_pa;
    fluid_dirty_ = false;
  }
}

EhsaModel::State EhsaModel::rest_state(double supply_pa, double return_pa) const {
  ModelInputs in = in_;
  in.supply_pa = supply_pa;
  in.return_pa = return_pa;
  EhsaModel probe(*this);
  probe.set_inputs(in);
  State x{};
  const double pi = pilot_null_pressure_pa(probe.sv_);
  x[kPilotA] = pi;
  x[kPilotB] = pi;
  x[kP1] = 0.5 * (supply_pa + return_pa);
  x[kP2] = x[kP1];
  x[kRodPos] = p_.mechanics.initial_position_m;
  x[kLoadPos] = p_.mechanics.initial_position_m;
  return x;
}

EhsaModel::State EhsaModel::state_scale() const {
  // Per-state magnitudes; CVODE's absolute tolerance is abs_tol_fraction times these (at the
  // default 1e-3: 3e-5 A, 20 kPa, 0.4 um at the spool, 10 um at the rod and load, 1 um at the
  // case). The armature and spool speeds are internal fast states whose error reaches the
  // outputs only integrated, so their scale is larger (their accuracy otherwise set the steps).
  const auto& s = p_.servovalve;
  const double ps = 2.0e7;
  const double theta = s.flapper_null_gap_m / s.flapper_length_m;  // flapper on the nozzle
  const double spool = 4.0e-4;                                      // about rated opening
  State sc{};
  // Coil current and armature angle at 3x their full-scale values: the position loop feeds
  // LVDT noise into the current command every sample, and resolving the valve's response to it
  // below 1e-5 A cost 40 % more steps for no visible change at the rod (measured, see
  // bench_plant.cpp); 3e-5 A is about the current sensor's own noise.
  sc[kCurrent] = 3.0 * s.rated_current_a;
  sc[kTheta] = 3.0 * theta;
  sc[kOmega] = theta * 1.0e5;
  sc[kPilotA] = ps;
  sc[kPilotB] = ps;
  sc[kSpool] = spool;
  sc[kSpoolVel] = spool * 1.0e4;
  sc[kP1] = ps;
  sc[kP2] = ps;
  sc[kCasePos] = 1.0e-3;  // mount deflection at full force is 0.6 mm
  sc[kCaseVel] = 0.1;
  sc[kRodPos] = 1.0e-2;
  sc[kRodVel] = 0.1;
  sc[kLoadPos] = 1.0e-2;
  sc[kLoadVel] = 0.1;
  return sc;
}

bool EhsaModel::rhs(double t, const double* x, double* xdot) {
  ModelAux<double> a;
  eval(t, x, xdot, a);
  for (int i = 0; i < kN; ++i)
    if (!std::isfinite(xdot[i])) return false;  // CVODE retries with a smaller step
  return true;
}

bool EhsaModel::jacobian(double t, const double* x, double* jac) {
  using D = Dual<kN>;
  D xd[kN];
  D dd[kN];
  for (int i = 0; i < kN; ++i) xd[i] = D::variable(x[i], i);
  ModelAux<D> a;
  eval(t, xd, dd, a);
  for (int col = 0; col < kN; ++col)
    for (int row = 0; row < kN; ++row) {
      const double v = dd[row].d[col];
      if (!std::isfinite(v)) return false;
      jac[col * kN + row] = v;
    }
  return true;
}

ModelAux<double> EhsaModel::aux(double t, const double* x) const {
  ModelAux<double> a;
  double dx[kN];
  eval(t, x, dx, a);
  return a;
}

}  // namespace ehsa::plant
