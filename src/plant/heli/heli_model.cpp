#include "ehsa/plant/heli/heli_model.hpp"

#include <algorithm>
#include <cmath>

#include "ehsa/plant/components/servovalve.hpp"
#include "ehsa/plant/components/structural.hpp"

namespace ehsa::plant {

namespace {

constexpr double kMu40Temp = 313.15;
constexpr double kGravity = 9.80665;

TandemConst make_tandem(const HeliParams& p, const TandemGeometryParams& g) {
  TandemConst c;
  c.mech.sleeve_mass_kg = g.sleeve_mass_kg;
  c.mech.rod_mass_kg = g.rod_mass_kg;
  c.mech.mount_stiffness_n_m = g.joint_stiffness_n_m;
  c.mech.mount_damping_n_s_m = g.joint_damping_n_s_m;
  c.mech.rod_end_stiffness_n_m = g.rod_end_stiffness_n_m;
  c.mech.rod_end_damping_n_s_m = g.rod_end_damping_n_s_m;
  c.mech.stop_stiffness_n_m = g.stop_stiffness_n_m;
  c.mech.stop_damping_n_s_m = g.stop_damping_n_s_m;
  c.mech.half_stroke_m = 0.5 * g.stroke_m;
  for (int i = 0; i < 4; ++i) {
    c.area_m2[i] = g.area_m2;
    c.v0_m3[i] = g.dead_volume_m3 + g.area_m2 * 0.5 * g.stroke_m;
  }
  for (auto& f : c.seal_friction) f = p.friction;
  return c;
}

}  // namespace

HeliModel::HeliModel(const HeliParams& p) : p_(p) {
  swash_ = p.swash.layout == kSwash120 ? swash_plate_120() : SwashPlateParams{};
  swash_.radius_m = p.swash.radius_m;
  swash_.mass_kg = p.swash.mass_kg;
  swash_.inertia_kg_m2 = p.swash.inertia_kg_m2;
  swash_.damping_n_s_m = p.swash.damping_n_s_m;
  for (int j = 0; j < kHeliActuators; ++j) act_[static_cast<std::size_t>(j)] = make_tandem(p, j == kHeliTra ? p.tra : p.mra);
  set_condition(HeliCondition{});
  scale_ = state_scale();
  xp_.assign(kStateCount, 0.0);
  f0_.assign(kStateCount, 0.0);
  f1_.assign(kStateCount, 0.0);
  pattern_ = structural_pattern();
  values_.assign(static_cast<std::size_t>(pattern_.nonzeros()), 0.0);
  colour_columns();
}

bool HeliModel::dq_jacobian_dense(double t, const double* x, double* jac) {
  const double sqrt_eps = std::sqrt(2.220446049250313e-16);
  rhs(t, x, f0_.data());
  for (int i = 0; i < kStateCount; ++i) xp_[static_cast<std::size_t>(i)] = x[i];
  for (int j = 0; j < kStateCount; ++j) {
    const auto js = static_cast<std::size_t>(j);
    const double h = sqrt_eps * std::max(std::abs(x[j]), scale_[js]);
    xp_[js] = x[j] + h;
    rhs(t, xp_.data(), f1_.data());
    xp_[js] = x[j];
    const double inv = 1.0 / h;
    for (int i = 0; i < kStateCount; ++i) {
      const auto is = static_cast<std::size_t>(i);
      jac[js * static_cast<std::size_t>(kStateCount) + is] = (f1_[is] - f0_[is]) * inv;
    }
  }
  return true;
}

bool HeliModel::sparse_jacobian(double t, const double* x, double* values) {
  const double sqrt_eps = std::sqrt(2.220446049250313e-16);
  rhs(t, x, f0_.data());
  for (int i = 0; i < kStateCount; ++i) xp_[static_cast<std::size_t>(i)] = x[i];
  for (std::size_t g = 0; g + 1 < colour_start_.size(); ++g) {
    const auto c0 = static_cast<std::size_t>(colour_start_[g]), c1 = static_cast<std::size_t>(colour_start_[g + 1]);
    for (std::size_t c = c0; c < c1; ++c) {
      const auto j = static_cast<std::size_t>(colour_cols_[c]);
      xp_[j] = x[j] + sqrt_eps * std::max(std::abs(x[j]), scale_[j]);
    }
    rhs(t, xp_.data(), f1_.data());
    for (std::size_t c = c0; c < c1; ++c) {
      const auto j = static_cast<std::size_t>(colour_cols_[c]);
      const double h = sqrt_eps * std::max(std::abs(x[j]), scale_[j]);
      const double inv = 1.0 / h;
      xp_[j] = x[j];
      for (int k = pattern_.col_start[j]; k < pattern_.col_start[j + 1]; ++k) {
        const auto r = static_cast<std::size_t>(pattern_.row_index[static_cast<std::size_t>(k)]);
        values[k] = (f1_[r] - f0_[r]) * inv;
      }
    }
  }
  return true;
}

bool HeliModel::jacobian(double t, const double* x, double* jac) {
  if (!sparse_jacobian(t, x, values_.data())) return false;
  const auto n = static_cast<std::size_t>(kStateCount);
  std::fill(jac, jac + n * n, 0.0);
  for (std::size_t j = 0; j < n; ++j)
    for (int k = pattern_.col_start[j]; k < pattern_.col_start[j + 1]; ++k)
      jac[j * n + static_cast<std::size_t>(pattern_.row_index[static_cast<std::size_t>(k)])] = values_[static_cast<std::size_t>(k)];
  return true;
}

SparsityPattern HeliModel::structural_pattern() const {
  using S = Structural<kStateCount>;
  constexpr auto n = static_cast<std::size_t>(kStateCount);
  std::vector<char> mask(n * n, 0);
  auto add = [&](const std::vector<double>& x) {
    std::vector<S> xs(n), dd(n);
    for (std::size_t i = 0; i < n; ++i) xs[i] = S::variable(x[i], static_cast<int>(i));
    HeliAux<S> a;
    eval(in_.held.window.t0_s, xs.data(), dd.data(), a);  // any t: the pattern does not depend on it
    for (std::size_t row = 0; row < n; ++row)
      for (std::size_t col = 0; col < n; ++col)
        if (dd[row].deps.test(col)) mask[col * n + row] = 1;
  };
  const std::vector<double> rest = rest_state();
  add(rest);
  for (double side : {1.0, -1.0}) {
    std::vector<double> s = rest;
    for (int j = 0; j < kHeliActuators; ++j) {
      const TandemConst& a = act_[static_cast<std::size_t>(j)];
      const auto m = static_cast<std::size_t>(HeliLayout::actuator(j) + TandemState::kMech);
      s[m + SleeveRodState::kRodPos] = s[m + SleeveRodState::kSleevePos] + side * 2.0 * a.mech.half_stroke_m;
    }
    add(s);
    s = rest;
    for (int j = 0; j < kHeliActuators; ++j) {
      const TandemConst& a = act_[static_cast<std::size_t>(j)];
      for (int base : {int(TandemState::kValveA), int(TandemState::kValveB)}) {
        const ServoValveConst& v = base == TandemState::kValveA ? a.valve_a : a.valve_b;
        s[static_cast<std::size_t>(HeliLayout::actuator(j) + base + ServoValveState::kTheta)] = side * 2.0 * v.xf0 / v.r;
      }
    }
    add(s);
  }
  return SparsityPattern::from_dense_mask(kStateCount, mask);
}

void HeliModel::colour_columns() {
  // Greedy, columns in order: each joins the first group none of whose columns shares a row.
  constexpr auto n = static_cast<std::size_t>(kStateCount);
  std::vector<std::vector<char>> used;  // per group: rows taken
  std::vector<std::vector<int>> groups;
  for (std::size_t j = 0; j < n; ++j) {
    std::size_t g = 0;
    for (; g < groups.size(); ++g) {
      bool clash = false;
      for (int k = pattern_.col_start[j]; k < pattern_.col_start[j + 1] && !clash; ++k)
        clash = used[g][static_cast<std::size_t>(pattern_.row_index[static_cast<std::size_t>(k)])] != 0;
      if (!clash) break;
    }
    if (g == groups.size()) {
      groups.emplace_back();
      used.emplace_back(n, 0);
    }
    groups[g].push_back(static_cast<int>(j));
    for (int k = pattern_.col_start[j]; k < pattern_.col_start[j + 1]; ++k)
      used[g][static_cast<std::size_t>(pattern_.row_index[static_cast<std::size_t>(k)])] = 1;
  }
  colour_start_.assign(1, 0);
  colour_cols_.clear();
  for (const auto& grp : groups) {
    colour_cols_.insert(colour_cols_.end(), grp.begin(), grp.end());
    colour_start_.push_back(static_cast<int>(colour_cols_.size()));
  }
}

void HeliModel::set_condition(const HeliCondition& c) {
  cond_ = c;
  const double mu40 = kinematic_viscosity_m2_s(p_.fluid.type, kMu40Temp) * density_kg_m3(p_.fluid, kMu40Temp, 1.0e7);
  for (int k = 0; k < kHeliSystems; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    FluidState& fs = fluid_[ks];
    fs = make_fluid_state(p_.fluid, c.temp_k[ks], 0.5 * (p_.pump.deadhead_pressure_pa + p_.reservoir.nominal_pressure_pa));
    HydraulicSystemConst& s = sys_[ks];
    s.pump = p_.pump;
    s.fluid = fs;
    s.pump_leak_coef = pump_leakage_coef(p_.pump, mu40 / fs.mu_pa_s, c.pump_wear_depth_m[ks]);
    // The compensator is set once at the reference (40 C, healthy): wear and temperature move
    // the dead-head pressure, as they do on the real regulator.
    s.pump_open_pressure_pa = compensator_open_pressure_pa(p_.pump, pump_leakage_coef(p_.pump, 1.0, 0.0),
                                                           p_.reservoir.nominal_pressure_pa);
    s.check_valve = p_.check_valve;
    s.relief_valve = p_.relief_valve;
    s.lp_bypass = p_.lp_bypass;
    s.hp = filter_coefs(p_.hp_filter, fs.mu_pa_s, fs.density_kg_m3, c.hp_clogging[ks]);
    s.lp = filter_coefs(p_.lp_filter, fs.mu_pa_s, fs.density_kg_m3, c.lp_clogging[ks]);
    s.reservoir = p_.reservoir;
    const double cda = p_.sensors.flow_orifice_cd_area_m2;
    s.flow_orifice_b = fs.density_kg_m3 / (2.0 * cda * cda);
  }
  for (int j = 0; j < kHeliActuators; ++j) {
    TandemConst& a = act_[static_cast<std::size_t>(j)];
    const auto& worn = c.seal_worn_m3[static_cast<std::size_t>(j)];
    const double scale = j == kHeliTra ? std::sqrt(p_.tra.area_m2 / p_.mra.area_m2) : 1.0;  // seal size with the bore
    SealParams piston = p_.piston_seal, gland = p_.gland_seal;
    piston.diameter_m *= scale;
    gland.diameter_m *= scale;
    const FluidState& f1 = fluid_[0];
    const FluidState& f2 = fluid_[1];
    a.leak_a_m3_s_pa = seal_leak_coef(piston, mu40 / f1.mu_pa_s, f1.mu_pa_s, worn[0]);
    a.leak_gland_m3_s_pa = seal_leak_coef(gland, mu40 / f1.mu_pa_s, f1.mu_pa_s, worn[1]);
    a.leak_b_m3_s_pa = seal_leak_coef(piston, mu40 / f2.mu_pa_s, f2.mu_pa_s, worn[2]);
    ServoValveParams va = p_.servovalve, vb = p_.servovalve;
    va.null_bias_a = c.null_bias_a[static_cast<std::size_t>(j)][0];
    vb.null_bias_a = c.null_bias_a[static_cast<std::size_t>(j)][1];
    a.valve_a = make_servovalve_const(va, f1, p_.pump.deadhead_pressure_pa, p_.reservoir.nominal_pressure_pa, f1.temp_k);
    a.valve_b = make_servovalve_const(vb, f2, p_.pump.deadhead_pressure_pa, p_.reservoir.nominal_pressure_pa, f2.temp_k);
  }
}

template <class T>
void HeliModel::eval(double t, const T* x, T* dx, HeliAux<T>& aux) const {
  using L = HeliLayout;
  using H = HydraulicSystemState;
  using I = HeliOdeInputs;
  const double r = in_.held.window.fraction(t);  // first-order hold across the sample
  const FrameMotion y = in_.frame.at(t);
  const MovingFrame<double> frame{y.pos_m, y.vel_m_s, -kGravity};
  const T* sw = x + L::kSwash;
  std::array<T, 3> rod_force{};
  aux.users_supply = {T(0.0), T(0.0)};
  aux.users_return = {T(0.0), T(0.0)};
  for (int j = 0; j < kHeliActuators; ++j) {
    const auto js = static_cast<std::size_t>(j);
    const T* s1 = x + L::system(0);
    const T* s2 = x + L::system(1);
    const HydraulicPorts<T> hs1{s1[H::kSupply], s1[H::kReturn]};
    const HydraulicPorts<T> hs2{s2[H::kSupply], s2[H::kReturn]};
    T port(0.0), port_v(0.0);
    if (j < 3) {
      const double c = std::cos(swash_.azimuth_rad[js]), s = std::sin(swash_.azimuth_rad[js]);
      port = sw[0] + swash_.radius_m * (sw[1] * c + sw[2] * s);
      port_v = sw[3] + swash_.radius_m * (sw[4] * c + sw[5] * s);
    } else {
      port = x[L::kLinkage];
      port_v = x[L::kLinkage + 1];
    }
    const double ia = in_.held.value[static_cast<std::size_t>(I::kHeldCurrentA + j)].at(r);
    const double ib = in_.held.value[static_cast<std::size_t>(I::kHeldCurrentB + j)].at(r);
    tandem_actuator_rhs(act_[js], fluid_[0], ia, ib, x + L::actuator(j), hs1, hs2, frame,
                        port, port_v, dx + L::actuator(j), aux.act[js]);
    aux.users_supply[0] += aux.act[js].valve_a.q_supply;
    aux.users_return[0] += aux.act[js].valve_a.q_return;
    aux.users_supply[1] += aux.act[js].valve_b.q_supply;
    aux.users_return[1] += aux.act[js].valve_b.q_return;
    if (j < 3) rod_force[js] = aux.act[js].mech.rod_end;
  }
  for (int k = 0; k < kHeliSystems; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    hydraulic_system_rhs(sys_[ks], x + L::system(k), aux.users_supply[ks], aux.users_return[ks], dx + L::system(k), aux.sys[ks]);
  }
  swash_plate_rhs(swash_, sw, rod_force.data(), in_.held.value[I::kHeldPlateForce].at(r),
                  in_.held.value[I::kHeldPlateLon].at(r), in_.held.value[I::kHeldPlateLat].at(r), dx + L::kSwash);
  const TailLinkageParams& tl = p_.tail_linkage;
  dx[L::kLinkage] = x[L::kLinkage + 1];
  dx[L::kLinkage + 1] = (aux.act[kHeliTra].mech.rod_end - in_.tra_force_n - tl.stiffness_n_m * x[L::kLinkage] -
                         tl.damping_n_s_m * x[L::kLinkage + 1]) /
                        tl.mass_kg;
}

void HeliModel::evaluate(double t, const double* x, double* dx, Aux& aux) const { eval(t, x, dx, aux); }

bool HeliModel::rhs(double t, const double* x, double* dx) {
  ++rhs_evals_;
  Aux aux;
  evaluate(t, x, dx, aux);
  return true;
}

std::vector<double> HeliModel::rest_state() const {
  using L = HeliLayout;
  using H = HydraulicSystemState;
  std::vector<double> x(kStateCount, 0.0);
  for (int k = 0; k < kHeliSystems; ++k) {
    const HydraulicSystemConst& s = sys_[static_cast<std::size_t>(k)];
    double* xs = x.data() + L::system(k);
    const double p_res = s.reservoir.nominal_pressure_pa;
    const double p_dh = s.pump.deadhead_pressure_pa;
    const double th = s.pump.max_angle_rad * (1.0 - s.pump_leak_coef * (p_dh - p_res) / pump_ideal_flow_m3_s(s.pump));
    xs[H::kPump + PumpState::kDestroke] = th;
    xs[H::kPump + PumpState::kControlPressure] =
        (s.pump.yoke_preload_n_m + s.pump.yoke_stiffness_n_m_rad * th) / (s.pump.control_area_m2 * s.pump.control_arm_m);
    xs[H::kOutlet] = xs[H::kFilterIn] = xs[H::kSupply] = p_dh;
    xs[H::kReturn] = p_res;
    xs[H::kReservoir] = s.reservoir.nominal_volume_m3;
  }
  for (int j = 0; j < kHeliActuators; ++j) {
    const TandemConst& a = act_[static_cast<std::size_t>(j)];
    double* xa = x.data() + L::actuator(j);
    for (const ServoValveConst* v : {&a.valve_a, &a.valve_b}) {
      const int base = v == &a.valve_a ? TandemState::kValveA : TandemState::kValveB;
      const double pi = pilot_null_pressure_pa(*v, p_.pump.deadhead_pressure_pa, p_.reservoir.nominal_pressure_pa);
      xa[base + ServoValveState::kPa] = pi;
      xa[base + ServoValveState::kPb] = pi;
    }
    for (int c = TandemState::kP1; c <= TandemState::kP4; ++c)
      xa[c] = 0.5 * (p_.pump.deadhead_pressure_pa + p_.reservoir.nominal_pressure_pa);
  }
  return x;
}

std::vector<double> HeliModel::state_scale() const {
  using L = HeliLayout;
  std::vector<double> s(kStateCount, 1e-3);
  for (int k = 0; k < kHeliSystems; ++k) {
    double* v = s.data() + L::system(k);
    v[PumpState::kDestroke] = p_.pump.max_angle_rad;
    v[PumpState::kDestrokeRate] = 10.0;
    // The control chamber's absolute tolerance (abs_tol_fraction x this scale) must resolve the
    // cavitation gate of pump_rhs, whose width is the fluid's min_pressure_pa (p_m): with the
    // pressures' 2e7 Pa scale it was 20 kPa against p_m = 10 kPa, and at start-up, with the
    // spool shut and P_c draining to the case, the error control let P_c step through the gate
    // into the cavitated region and drift there to -2e10 Pa, the yoke on its full-stroke stop and
    // HS01 on its relief valve (29 of 120 campaign start-ups, seeds 1-6, 4 s each, had P_c < 0;
    // 16 opened the relief valve). At p_m / 5 (2 kPa): none of the 120, and 2.6 % fewer steps.
    v[PumpState::kControlPressure] =
        std::min(2e7, 0.2 * p_.fluid.min_pressure_pa / std::max(p_.integrator.abs_tol_fraction, 1e-300));
    for (int i = HydraulicSystemState::kOutlet; i <= HydraulicSystemState::kSupply; ++i) v[i] = 2e7;
    v[HydraulicSystemState::kReturn] = 1e6;
    v[HydraulicSystemState::kReservoir] = 1e-3;
  }
  for (int j = 0; j < kHeliActuators; ++j) {
    double* v = s.data() + L::actuator(j);
    for (int base : {int(TandemState::kValveA), int(TandemState::kValveB)}) {
      v[base + ServoValveState::kCurrent] = 0.01;
      v[base + ServoValveState::kTheta] = 5e-3;
      v[base + ServoValveState::kOmega] = 10.0;
      v[base + ServoValveState::kPa] = 2e7;
      v[base + ServoValveState::kPb] = 2e7;
      v[base + ServoValveState::kSpool] = 5e-4;
      v[base + ServoValveState::kSpoolVel] = 0.5;
    }
    for (int c = TandemState::kP1; c <= TandemState::kP4; ++c) v[c] = 2e7;
    v[TandemState::kMech + 0] = 1e-3;
    v[TandemState::kMech + 1] = 0.1;
    v[TandemState::kMech + 2] = 1e-2;
    v[TandemState::kMech + 3] = 0.1;
  }
  s[L::kSwash + 0] = 1e-2;
  s[L::kSwash + 1] = 0.05;
  s[L::kSwash + 2] = 0.05;
  s[L::kSwash + 3] = 0.1;
  s[L::kSwash + 4] = 0.5;
  s[L::kSwash + 5] = 0.5;
  s[L::kLinkage] = 1e-2;
  s[L::kLinkage + 1] = 0.1;
  return s;
}

CvodeOptions heli_cvode_options(const HeliParams& p, const HeliModel& m) {
  CvodeOptions o;
  o.rel_tol = p.integrator.rel_tol;
  const std::vector<double> sc = m.state_scale();
  o.abs_tol.resize(sc.size());
  for (std::size_t i = 0; i < sc.size(); ++i) o.abs_tol[i] = p.integrator.abs_tol_fraction * sc[i];
  o.max_order = p.integrator.max_order;
  o.max_steps = p.integrator.max_steps_per_sample;
  o.max_step_s = p.integrator.max_step_s;
  o.stab_lim_det = p.integrator.stability_limit_detection;
  o.dgmax_lsetup = p.integrator.lsetup_gamma_tolerance;
  // KLU on the 682-entry pattern: BM_HeliFirstAssembly 1.2-1.4 -> 0.26 ms per sample with loads on
  // (with the coloured Jacobian). Without KLU: run-time-length kernels and Eigen's blocked dynamic
  // LU, 30 % faster than fixed_size_kernels<112>() with DenseLu's unblocked loops.
  o.linear_solver = klu_available() ? LinearSolverKind::kKlu : LinearSolverKind::kEigenDense;
  return o;
}

}  // namespace ehsa::plant
