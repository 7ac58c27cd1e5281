#include "ehsa/plant/ehsa_plant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/plant/ehsa_model.hpp"
#include "ehsa/plant/integrator.hpp"
#include "ehsa/plant/loads.hpp"
#include "ehsa/plant/sensors.hpp"

namespace ehsa::plant {

namespace {

[[noreturn]] void reject_input(const char* name, double v, double lo, double hi, const char* unit) {
  throw ParameterError(std::string("input.") + name, v,
                         std::string(std::isfinite(v) ? "" : "finiteness, ") + "range [" +
                             ParameterError::format(lo) + ", " + ParameterError::format(hi) +
                             "] " + unit);
}

// Inline accept test (8 inputs every sample); the message is built only on rejection. With
// finite limits, !(lo <= v <= hi) is exactly "not finite or out of range".
inline void check_input(const char* name, double v, double lo, double hi, const char* unit) {
  if (!(v >= lo && v <= hi)) reject_input(name, v, lo, hi, unit);
}

void check_inputs(const PlantInputs& in, const EhsaParams& p) {
  const double half = 0.5 * p.actuator.stroke_m;
  check_input("pos_cmd_m", in.pos_cmd_m, -half, half, "m");
  check_input("oil_temp_k", in.oil_temp_k, 200.0, 450.0, "K");
  check_input("supply_pa", in.supply_pa, 1.0e6, 5.0e7, "Pa");
  check_input("return_pa", in.return_pa, 0.0, 0.5 * in.supply_pa, "Pa");
  check_input("airspeed_m_s", in.airspeed_m_s, 0.0, 400.0, "m/s");
  check_input("altitude_m", in.altitude_m, -500.0, 11000.0, "m");
  check_input("ext_force_n", in.ext_force_n, -1.0e7, 1.0e7, "N");
  check_input("current_cmd_a", in.current_cmd_a, -1.0, 1.0, "A");
}

CvodeOptions make_options(const EhsaModel& model, const IntegratorParams& g) {
  CvodeOptions o;
  o.rel_tol = g.rel_tol;
  const auto scale = model.state_scale();
  o.abs_tol.assign(scale.begin(), scale.end());
  for (auto& v : o.abs_tol) v *= g.abs_tol_fraction;
  o.max_order = g.max_order;
  o.max_steps = g.max_steps_per_sample;
  o.max_step_s = g.max_step_s;
  o.stab_lim_det = g.stability_limit_detection;
  o.dgmax_lsetup = g.lsetup_gamma_tolerance;
  o.linear_solver = g.linear_solver == kLinSolSundialsDense ? LinearSolverKind::kSundialsDense
                                                          : LinearSolverKind::kEigenDense;
  return o;
}

}  // namespace

struct EhsaPlant::Impl {
  EhsaParams params;
  std::optional<EhsaParams> pending;
  std::vector<ParameterProfile> profiles;
  EhsaModel model;
  std::unique_ptr<CvodeIntegrator> integrator;
  ehsa::core::Rng rng;
  DrydenGust gust;
  SecondOrderLowPass rod_lvdt, spool_lvdt;
  double last_rod_true = 0.0, last_spool_true = 0.0;
  double measured_pos_m = 0.0;
  double last_cmd_m = 0.0;
  double i_cmd_a = 0.0;
  double last_aero_force_n = 0.0;
  double air_altitude_m = std::numeric_limits<double>::quiet_NaN(), air_density = 1.225;
  long k = 0;  // samples taken
  PlantTruth truth;
  bool truth_flows_valid = false;
  CvodeStats base_stats;  // counters carried over reinitialisations

  Impl(const EhsaParams& p, std::uint64_t seed) : params(p), model(p), rng(seed, 0x9e11) {
    PlantInputs in0;
    ModelInputs mi;
    mi.supply_pa = in0.supply_pa;
    mi.return_pa = in0.return_pa;
    mi.temp_k = in0.oil_temp_k;
    model.set_inputs(mi);
    const auto x0 = model.rest_state(in0.supply_pa, in0.return_pa);
    integrator = std::make_unique<CvodeIntegrator>(
        model, std::vector<double>(x0.begin(), x0.end()), 0.0, make_options(model, p.integrator));
    configure_sensors();
    rod_lvdt.reset(x0[EhsaModel::kRodPos] - x0[EhsaModel::kCasePos]);
    spool_lvdt.reset(x0[EhsaModel::kSpool]);
    last_rod_true = rod_lvdt.value();
    last_spool_true = spool_lvdt.value();
    measured_pos_m = last_rod_true;
    last_cmd_m = last_rod_true;
    fill_truth();
  }

  void configure_sensors() {
    const double dt = params.controller.sample_period_s;
    rod_lvdt.configure(params.sensors.rod_lvdt.bandwidth_hz, params.sensors.rod_lvdt.damping, dt);
    spool_lvdt.configure(params.sensors.spool_lvdt.bandwidth_hz, params.sensors.spool_lvdt.damping, dt);
  }

  double t_of(long sample) const { return static_cast<double>(sample) * params.controller.sample_period_s; }

  void apply_pending() {
    if (!pending) return;
    const bool period_changed = pending->controller.sample_period_s != params.controller.sample_period_s;
    const double t_now = t_of(k);
    params = *pending;
    pending.reset();
    model.set_params(params);
    // A parameter jump is a discontinuity of the right-hand side: restart the BDF history.
    const auto st = integrator->stats();
    base_stats.steps += st.steps;
    base_stats.rhs_evals += st.rhs_evals + st.rhs_evals_ls;
    base_stats.jac_evals += st.jac_evals;
    base_stats.lin_setups += st.lin_setups;
    base_stats.error_test_failures += st.error_test_failures;
    base_stats.nonlinear_failures += st.nonlinear_failures;
    const std::vector<double> x = integrator->state();
    integrator = std::make_unique<CvodeIntegrator>(model, x, t_now, make_options(model, params.integrator));
    if (period_changed) {
      // Re-express time on the new grid: k samples of the new period from the current time.
      k = static_cast<long>(std::llround(t_now / params.controller.sample_period_s));
    }
    configure_sensors();
  }

  // States every sample (the sensors need them); flows and forces (one more right-hand-side
  // evaluation) only when truth() is read, so a real-time loop that does not log them saves it.
  void fill_truth() {
    const auto& x = integrator->state();
    using M = EhsaModel;
    PlantTruth& t = truth;
    t.time_s = integrator->time_s();
    t.case_pos_m = x[M::kCasePos];
    t.case_vel_m_s = x[M::kCaseVel];
    t.rod_pos_m = x[M::kRodPos];
    t.rod_vel_m_s = x[M::kRodVel];
    t.load_pos_m = x[M::kLoadPos];
    t.load_vel_m_s = x[M::kLoadVel];
    t.pos_rel_m = x[M::kRodPos] - x[M::kCasePos];
    t.vel_rel_m_s = x[M::kRodVel] - x[M::kCaseVel];
    t.spool_m = x[M::kSpool];
    t.spool_vel_m_s = x[M::kSpoolVel];
    t.armature_rad = x[M::kTheta];
    t.flapper_m = params.servovalve.flapper_length_m * x[M::kTheta];
    t.coil_current_a = x[M::kCurrent];
    t.current_cmd_a = i_cmd_a;
    t.p1_pa = x[M::kP1];
    t.p2_pa = x[M::kP2];
    t.pilot_a_pa = x[M::kPilotA];
    t.pilot_b_pa = x[M::kPilotB];
    t.gust_m_s = gust.value();
    t.density_kg_m3 = model.fluid().density_kg_m3;
    t.viscosity_m2_s = model.fluid().nu_m2_s;
    truth_flows_valid = false;
  }

  const PlantTruth& full_truth() {
    if (truth_flows_valid) return truth;
    const auto& x = integrator->state();
    const auto a = model.aux(integrator->time_s(), x.data());
    PlantTruth& t = truth;
    t.q1_m3_s = a.valve.q1;
    t.q2_m3_s = a.valve.q2;
    t.leak_m3_s = a.leak;
    t.pilot_flow_m3_s = a.valve.q_pilot;
    t.supply_flow_m3_s = a.valve.q_supply_main + a.valve.q_pilot;
    t.hydraulic_force_n = a.hydraulic;
    t.friction_force_n = a.friction;
    t.aero_force_n = a.aero;
    t.beta1_pa = a.beta1;
    t.beta2_pa = a.beta2;
    truth_flows_valid = true;
    return truth;
  }

  ehsa::core::SensorFrame step(const PlantInputs& in) {
    apply_pending();
    check_inputs(in, params);
    const double dt = params.controller.sample_period_s;
    const double t0 = t_of(k);
    if (!profiles.empty()) {
      apply_profiles(params, profiles, t0);
      validate(params);
      model.set_params(params);
    }

    // Sampled position loop: proportional on the last LVDT sample (one-sample computation
    // delay), gain Kv / (design rod speed per amp), optional rate feed-forward, current limit.
    const auto& c = params.controller;
    double i_cmd;
    if (in.open_loop) {
      i_cmd = in.current_cmd_a;
    } else {
      const double kp = c.kv_1_s / c.design_velocity_gain_m_s_a;
      const double cmd_rate = (in.pos_cmd_m - last_cmd_m) / dt;
      i_cmd = kp * (in.pos_cmd_m - measured_pos_m) + c.feedforward * cmd_rate / c.design_velocity_gain_m_s_a;
    }
    const double i_prev = i_cmd_a;
    i_cmd_a = std::clamp(i_cmd, -c.current_limit_a, c.current_limit_a);
    last_cmd_m = in.pos_cmd_m;

    // Loads: Dryden gust on the fixed grid (drawn only when airborne), hinge moment.
    const bool airborne = !in.on_ground && in.airspeed_m_s > 0.0;
    if (airborne && params.load.gusts_enabled) {
      gust.update(in.airspeed_m_s, dt, dryden_vertical(in.altitude_m, params.load.wind_20ft_m_s), rng);
    } else {
      gust.reset();
    }
    ModelInputs mi;
    mi.supply_pa = in.supply_pa;
    mi.return_pa = in.return_pa;
    mi.temp_k = in.oil_temp_k;
    mi.i_cmd_a = i_cmd_a;
    mi.i_cmd_prev_a = i_prev;
    mi.t0_s = t0;
    mi.dt_s = dt;
    mi.ext_force_n = in.ext_force_n;
    if (airborne) {
      if (in.altitude_m != air_altitude_m) {  // the ISA power law only when the altitude moves
        air_altitude_m = in.altitude_m;
        air_density = isa_density_kg_m3(in.altitude_m);
      }
      mi.aero = hinge_load_at_density(params.load, in.airspeed_m_s, air_density, gust.value());
    }
    mi.aero_force_prev_n = last_aero_force_n;
    last_aero_force_n = mi.aero.force_n;
    model.set_inputs(mi);

    integrator->advance_to(t0 + dt);
    ++k;
    fill_truth();
    return sample(in);
  }

  ehsa::core::SensorFrame sample(const PlantInputs& in) {
    using namespace ehsa::core;
    const auto& s = params.sensors;
    EhsaSample f;  // the EHSA's channels by name, packed into the channel frame at the end
    f.time_us = static_cast<std::uint64_t>(std::llround(truth.time_s * 1.0e6));
    f.pos_cmd_m = in.pos_cmd_m;
    std::uint32_t valid = 0;
    auto set = [&](EhsaChannel ch, bool ok) {
      if (ok) valid |= channel_bit(ch);
    };
    set(kChPosCmd, true);
    // LVDTs: the demodulation filter sees the trapezoidal mean of the sample's end values.
    const double rod_in = 0.5 * (last_rod_true + truth.pos_rel_m);
    const double spool_in = 0.5 * (last_spool_true + truth.spool_m);
    last_rod_true = truth.pos_rel_m;
    last_spool_true = truth.spool_m;
    // Fixed draw order, one normal per channel every sample, so streams never shift.
    const auto pos = read_channel(s.rod_lvdt.ch, rod_lvdt.update(rod_in), rng);
    const auto spool = read_channel(s.spool_lvdt.ch, spool_lvdt.update(spool_in), rng);
    const auto dp = read_channel(s.dp, truth.p1_pa - truth.p2_pa, rng);
    const auto p1 = read_channel(s.chamber_pressure, truth.p1_pa, rng);
    const auto p2 = read_channel(s.chamber_pressure, truth.p2_pa, rng);
    const auto cur = read_channel(s.current, truth.coil_current_a, rng);
    const auto temp = read_channel(s.oil_temp, in.oil_temp_k, rng);
    const auto sup = read_channel(s.supply, in.supply_pa, rng);
    f.pos_m = pos.value;
    set(kChPos, pos.in_range);
    f.spool_m = spool.value;
    set(kChSpool, spool.in_range);
    f.dp_pa = dp.value;
    set(kChDp, dp.in_range);
    if (s.chamber_pressures_fitted) {
      f.p1_pa = p1.value;
      f.p2_pa = p2.value;
      set(kChP1, p1.in_range);
      set(kChP2, p2.in_range);
    } else {
      f.p1_pa = 0.0;
      f.p2_pa = 0.0;
    }
    f.current_a = cur.value;
    set(kChCurrent, cur.in_range);
    f.oil_temp_k = temp.value;
    set(kChOilTemp, temp.in_range);
    f.supply_pa = sup.value;
    set(kChSupply, sup.in_range);
    f.valid = valid;
    measured_pos_m = pos.value;
    return pack(f);
  }
};

EhsaPlant::EhsaPlant(const EhsaParams& p, std::uint64_t seed) {
  validate(p);
  impl_ = std::make_unique<Impl>(p, seed);
}
EhsaPlant::~EhsaPlant() = default;
EhsaPlant::EhsaPlant(EhsaPlant&&) noexcept = default;
EhsaPlant& EhsaPlant::operator=(EhsaPlant&&) noexcept = default;

ehsa::core::SensorFrame EhsaPlant::step(const PlantInputs& in) { return impl_->step(in); }

void EhsaPlant::set_params(const EhsaParams& p) {
  validate(p);
  impl_->pending = p;
}

void EhsaPlant::set_profiles(std::vector<ParameterProfile> profiles) {
  for (const auto& prof : profiles) check_profile(prof);
  impl_->profiles = std::move(profiles);
}

const EhsaParams& EhsaPlant::params() const { return impl_->params; }
const PlantTruth& EhsaPlant::truth() const { return impl_->full_truth(); }
double EhsaPlant::time_s() const { return impl_->integrator->time_s(); }
double EhsaPlant::sample_period_s() const { return impl_->params.controller.sample_period_s; }

IntegratorStats EhsaPlant::stats() const {
  const auto st = impl_->integrator->stats();
  const auto& b = impl_->base_stats;
  IntegratorStats s;
  s.steps = b.steps + st.steps;
  s.rhs_evals = b.rhs_evals + st.rhs_evals + st.rhs_evals_ls;
  s.jac_evals = b.jac_evals + st.jac_evals;
  s.lin_setups = b.lin_setups + st.lin_setups;
  s.error_test_failures = b.error_test_failures + st.error_test_failures;
  s.nonlinear_failures = b.nonlinear_failures + st.nonlinear_failures;
  s.samples = impl_->k;
  return s;
}

}  // namespace ehsa::plant
