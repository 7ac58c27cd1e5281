#include "ehsa/plant/heli/heli_plant.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "ehsa/plant/heli/heli_sampled_model.hpp"
#include "ehsa/plant/sampled_plant.hpp"

namespace ehsa::plant {

namespace {

constexpr int kMech = TandemState::kMech;
constexpr double kMaxClogging = 0.99;  // the condition.*_clogging limit

double stroke_of(const double* x, int j) {
  const double* a = x + HeliLayout::actuator(j) + kMech;
  return a[SleeveRodState::kRodPos] - a[SleeveRodState::kSleevePos];
}

void check_input(const char* name, double v, double lo, double hi, const char* unit) {
  if (!(v >= lo && v <= hi)) reject_param_value(std::string("input.") + name, v, ParamInfo{lo, hi, unit, "-"});
}

}  // namespace

HeliCondition condition_of(const HeliConditionParams& c) {
  HeliCondition h;
  for (std::size_t k = 0; k < kHeliSystems; ++k) {
    h.temp_k[k] = c.system[k].oil_temp_k;
    h.hp_clogging[k] = c.system[k].hp_clogging;
    h.lp_clogging[k] = c.system[k].lp_clogging;
    h.pump_wear_depth_m[k] = c.system[k].pump_wear_depth_m;
  }
  for (std::size_t j = 0; j < kHeliActuators; ++j) {
    const HeliActuatorCondition& a = c.actuator[j];
    h.seal_worn_m3[j] = {a.piston_a_worn_m3, a.gland_worn_m3, a.piston_b_worn_m3};
    h.null_bias_a[j] = {a.null_bias_a_a, a.null_bias_b_a};
  }
  return h;
}

HeliConditionParams condition_params_of(const HeliCondition& h) {
  HeliConditionParams c;
  for (std::size_t k = 0; k < kHeliSystems; ++k) {
    c.system[k].oil_temp_k = h.temp_k[k];
    c.system[k].hp_clogging = h.hp_clogging[k];
    c.system[k].lp_clogging = h.lp_clogging[k];
    c.system[k].pump_wear_depth_m = h.pump_wear_depth_m[k];
  }
  for (std::size_t j = 0; j < kHeliActuators; ++j) {
    HeliActuatorCondition& a = c.actuator[j];
    a.piston_a_worn_m3 = h.seal_worn_m3[j][0];
    a.gland_worn_m3 = h.seal_worn_m3[j][1];
    a.piston_b_worn_m3 = h.seal_worn_m3[j][2];
    a.null_bias_a_a = h.null_bias_a[j][0];
    a.null_bias_b_a = h.null_bias_a[j][1];
  }
  return c;
}

// ---- HeliSampledModel ------------------------------------------------------------------

HeliSampledModel::HeliSampledModel(const HeliParams& p)
    : p_(p), ode_(p), sensors_(p), slow_(p, p.condition.system[0].oil_temp_k) {
  slow_.set_temperature_k(1, p.condition.system[1].oil_temp_k);
  apply_condition();
}

CvodeOptions HeliSampledModel::cvode_options() const { return heli_cvode_options(p_, ode_); }

void HeliSampledModel::set_params(const HeliParams& p) {
  p_ = p;
  ode_ = HeliModel(p_);  // same object: the integrator keeps its reference
  sensors_.set_params(p_);
  if (loads_) loads_->set_params(p_.rotor);
  apply_condition();
}

unsigned HeliSampledModel::profile_dependencies(std::string_view path) const {
  if (path_starts_with(path, "condition.")) return kDepCondition;
  throw ParameterError(std::string(path), 0.0,
                       "profile target (on the helicopter only the condition.* fields follow a profile; "
                       "the other parameters change with set_params)");
}

void HeliSampledModel::refresh(unsigned deps) {
  if (deps & kDepCondition) apply_condition();
}

void HeliSampledModel::validate_cross_fields() const { ehsa::plant::validate_cross_fields(p_); }

// The ODE's condition: the parameters' condition group, plus the slow states' evolved wear,
// deposits and clogging when they advance (their temperature then replaces the parameter's).
HeliCondition HeliSampledModel::condition_now() const {
  HeliCondition c = condition_of(p_.condition);
  if (!slow_settings_.advance) return c;
  const HeliCondition s = slow_.condition();
  for (std::size_t k = 0; k < kHeliSystems; ++k) {
    c.temp_k[k] = s.temp_k[k];
    // An element past 0.99 (a history that never replaces it, its indicator long tripped) is
    // held there: the open-area law (1 - c)^n has no flow path at c = 1.
    c.hp_clogging[k] = std::min(c.hp_clogging[k] + s.hp_clogging[k], kMaxClogging);
    c.lp_clogging[k] = std::min(c.lp_clogging[k] + s.lp_clogging[k], kMaxClogging);
    c.pump_wear_depth_m[k] += s.pump_wear_depth_m[k];
  }
  for (std::size_t j = 0; j < kHeliActuators; ++j)
    for (std::size_t i = 0; i < 3; ++i) c.seal_worn_m3[j][i] += s.seal_worn_m3[j][i];
  return c;
}

void HeliSampledModel::apply_condition() {
  cond_ = condition_now();
  ode_.set_condition(cond_);
}

void HeliSampledModel::set_condition(const HeliCondition& c) {
  p_.condition = condition_params_of(c);
  apply_condition();
}

void HeliSampledModel::commit_condition() { apply_condition(); }

void HeliSampledModel::set_oil_temperature(int system, double temp_k) {
  slow_.set_temperature_k(system, temp_k);
  if (!slow_settings_.hold_condition) apply_condition();
}

void HeliSampledModel::replace_hp_filter(int system) {
  slow_.replace_hp_filter(system);
  if (!slow_settings_.hold_condition) apply_condition();
}

std::vector<double> HeliSampledModel::initial_state() {
  std::vector<double> x0 = ode_.rest_state();
  std::copy(x0.begin(), x0.end(), x_.begin());
  for (int j = 0; j < kHeliActuators; ++j) measured_[static_cast<std::size_t>(j)] = stroke_of(x0.data(), j);
  return x0;
}

void HeliSampledModel::check_inputs(const HeliInputs& in) const {
  const double mra = 0.5 * p_.mra.stroke_m, tra = 0.5 * p_.tra.stroke_m;
  check_input("heave_m", in.command.heave_m, -mra, mra, "m");
  check_input("lon_rad", in.command.lon_rad, -0.35, 0.35, "rad");
  check_input("lat_rad", in.command.lat_rad, -0.35, 0.35, "rad");
  check_input("tra_m", in.command.tra_m, -tra, tra, "m");
  check_input("fuel_temp_k", in.fuel_temp_k, 200.0, 450.0, "K");
}

std::array<double, HeliSampledModel::kHeldCount> HeliSampledModel::begin_sample(const HeliInputs& in,
                                                                               const SampleWindow& w,
                                                                               ehsa::core::Rng& rng) {
  using I = HeliOdeInputs;
  const HeliControllerParams& ctl = p_.controller;
  const HeliCommand& cmd = in.command;
  const std::array<double, 3> z = swash_mix(ode_.swash(), {cmd.heave_m, cmd.lon_rad, cmd.lat_rad});
  const double* x = x_.data();
  const double* sw = x + HeliLayout::kSwash;
  std::array<double, kHeldCount> h{};
  PlateLoad plate{};
  if (in.loads_on) {
    if (!loads_) loads_.emplace(p_.rotor, rng);
    loads_->step(w.t0_s, w.dt_s, rng);
    plate = loads_->plate_load(sw[0], std::atan(sw[1]), std::atan(sw[2]));
    frame_ = loads_->frame_segment();
  } else {
    plate = {p_.rotor.steady_force_n + p_.rotor.heave_gain_n_m * sw[0], -p_.rotor.tilt_gain_n_m_rad * std::atan(sw[1]),
             -p_.rotor.tilt_gain_n_m_rad * std::atan(sw[2])};
    frame_ = FrameSegment{};
  }
  h[I::kHeldPlateForce] = plate.force_n;
  h[I::kHeldPlateLon] = plate.lon_n_m;
  h[I::kHeldPlateLat] = plate.lat_n_m;
  const bool sensed = ctl.loop_feedback == kLoopSensed;
  for (int j = 0; j < kHeliActuators; ++j) {
    const auto js = static_cast<std::size_t>(j);
    const double target = j < 3 ? z[js] : cmd.tra_m;
    const double* a = x + HeliLayout::actuator(j);
    // The FCC's loop: the last rod LVDT reading (one-sample computation delay, as the EHSA's),
    // or the true stroke at the sample instant.
    const double e = target - (sensed ? measured_[js] : stroke_of(x, j));
    // The design velocity gain is the MRA's (20 cm^2); a smaller bore moves faster per amp.
    const double area = j < 3 ? p_.mra.area_m2 : p_.tra.area_m2;
    const double gain = ctl.design_velocity_gain_m_s_a * p_.mra.area_m2 / area;
    const double i0 = std::clamp(ctl.kv_1_s * e / gain, -ctl.current_limit_a, ctl.current_limit_a);
    dp_a_[js] = a[TandemState::kP1] - a[TandemState::kP2];
    dp_b_[js] = a[TandemState::kP3] - a[TandemState::kP4];
    const EqualisedCurrents c = equalised_currents(i0, ctl.equalisation_a_pa, dp_a_[js], dp_b_[js]);
    h[static_cast<std::size_t>(I::kHeldCurrentA + j)] = c.a;
    h[static_cast<std::size_t>(I::kHeldCurrentB + j)] = c.b;
  }
  return h;
}

void HeliSampledModel::load_inputs(const HeliInputs& in, const HeldInputs<kHeldCount>& held) {
  ode_in_.held = held;
  ode_in_.tra_force_n = p_.tail_linkage.steady_force_n;
  ode_in_.frame = frame_;
  fuel_temp_k_ = in.fuel_temp_k;
  ode_.set_inputs(ode_in_);
}

void HeliSampledModel::fill_truth_states(const double* x, double t_s, const HeldInputs<kHeldCount>& held,
                                         HeliTruth& t) {
  using L = HeliLayout;
  using H = HydraulicSystemState;
  using I = HeliOdeInputs;
  std::copy(x, x + HeliModel::kStateCount, x_.begin());
  ode_.evaluate(t_s, x, dx_.data(), aux_);
  t.time_s = t_s;
  t.x = x_;
  const double* sw = x + L::kSwash;
  t.heave_m = sw[0];
  t.lon_rad = std::atan(sw[1]);
  t.lat_rad = std::atan(sw[2]);
  for (int k = 0; k < kHeliSystems; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const double* s = x + L::system(k);
    const HydraulicSystemFlows<double>& f = aux_.sys[ks];
    HeliSystemTruth& st = t.system[ks];
    st.supply_pa = s[H::kSupply];
    st.outlet_pa = s[H::kOutlet];
    st.filter_in_pa = s[H::kFilterIn];
    st.return_pa = s[H::kReturn];
    st.reservoir_m3 = s[H::kReservoir];
    st.destroke_rad = s[H::kPump + PumpState::kDestroke];
    st.hp_flow_m3_s = f.hp_filter;
    st.hp_dp_pa = filter_drop_pa(ode_.system(k).hp, f.hp_filter);
    st.lp_flow_m3_s = f.lp_filter;
    st.lp_dp_pa = s[H::kReturn] - f.reservoir_pa;
    st.delivery_m3_s = f.delivery;
    st.case_drain_m3_s = f.case_drain;
    st.relief_m3_s = f.relief;
  }
  for (int j = 0; j < kHeliActuators; ++j) {
    const auto js = static_cast<std::size_t>(j);
    const double* a = x + L::actuator(j);
    HeliActuatorTruth& at = t.actuator[js];
    at.stroke_m = stroke_of(x, j);
    at.stroke_vel_m_s = a[kMech + SleeveRodState::kRodVel] - a[kMech + SleeveRodState::kSleeveVel];
    for (int c = 0; c < 4; ++c) at.chamber_pa[static_cast<std::size_t>(c)] = a[TandemState::kP1 + c];
    at.spool_m = {a[TandemState::kValveA + ServoValveState::kSpool], a[TandemState::kValveB + ServoValveState::kSpool]};
    at.current_cmd_a = {held.value[static_cast<std::size_t>(I::kHeldCurrentA + j)].cur,
                        held.value[static_cast<std::size_t>(I::kHeldCurrentB + j)].cur};
    at.rod_end_force_n = aux_.act[js].mech.rod_end;
  }
  // Slow states over the sample just integrated (the constructor's call at t = 0 covers none).
  if (slow_settings_.advance && t_s > 0.0) {
    slow_.advance(x, aux_, sample_period_s(), fuel_temp_k_, slow_settings_.usage_scale);
    if (!slow_settings_.hold_condition) apply_condition();
  }
  for (int k = 0; k < kHeliSystems; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    HeliSystemTruth& st = t.system[ks];
    st.oil_temp_k = cond_.temp_k[ks];
    st.hp_clogging = cond_.hp_clogging[ks];
    st.lp_clogging = cond_.lp_clogging[ks];
    st.pump_wear_depth_m = cond_.pump_wear_depth_m[ks];
    st.pump_leak_m3_s_pa = ode_.system(k).pump_leak_coef;
    const DebrisLedger& l = slow_.ledger(k);
    st.hp_deposit_m3 = l.hp_m3;
    st.lp_deposit_m3 = l.lp_m3;
    st.fines_m3 = l.fines_m3;
    st.removed_hp_m3 = l.removed_hp_m3;
    st.pump_worn_m3 = slow_.pump_worn_m3(k);
    st.ledger_balance_m3 = l.balance_m3();
  }
  for (int j = 0; j < kHeliActuators; ++j) {
    const auto js = static_cast<std::size_t>(j);
    HeliActuatorTruth& at = t.actuator[js];
    at.seal_worn_m3 = cond_.seal_worn_m3[js];
    const TandemConst& c = ode_.actuator(j);
    at.leak_m3_s_pa = {c.leak_a_m3_s_pa, c.leak_gland_m3_s_pa, c.leak_b_m3_s_pa};
  }
}

HeliSensorFrame HeliSampledModel::sample(const HeliInputs&, const HeliTruth& truth, ehsa::core::Rng& rng) {
  const HeliSensorFrame f = sensors_.sample(ode_, truth.x.data(), aux_, truth.time_s, ode_in_, cond_, rng);
  for (std::size_t j = 0; j < kHeliActuators; ++j) measured_[j] = f.actuator[j].rod_m;
  return f;
}

// ---- HeliPlant ---------------------------------------------------------------------------

struct HeliPlant::Impl : SampledPlant<HeliSampledModel> {
  using SampledPlant::SampledPlant;
};

HeliPlant::HeliPlant(const HeliParams& p, std::uint64_t seed) {
  validate(p);
  impl_ = std::make_unique<Impl>(p, seed);
}
HeliPlant::~HeliPlant() = default;
HeliPlant::HeliPlant(HeliPlant&&) noexcept = default;
HeliPlant& HeliPlant::operator=(HeliPlant&&) noexcept = default;

HeliSensorFrame HeliPlant::step(const HeliInputs& in) { return impl_->step(in); }
void HeliPlant::set_params(const HeliParams& p) {
  validate(p);
  impl_->set_params(p);
}
void HeliPlant::set_profiles(std::vector<ParameterProfile> profiles) { impl_->set_profiles(profiles); }
void HeliPlant::set_condition(const HeliCondition& c) {
  HeliParams q = impl_->params();
  q.condition = condition_params_of(c);
  validate(q);
  impl_->model().set_condition(c);
}
void HeliPlant::set_slow_states(const HeliSlowStateSettings& s) {
  if (!(s.usage_scale > 0.0 && std::isfinite(s.usage_scale)))
    reject_param_value("slow_states.usage_scale", s.usage_scale, ParamInfo{1e-300, 1e300, "-", "-"});
  impl_->model().set_slow_state_settings(s);
  if (!s.hold_condition) impl_->model().commit_condition();
}
void HeliPlant::commit_condition() { impl_->model().commit_condition(); }
void HeliPlant::set_oil_temperature(int system, double temp_k) {
  if (system != 0 && system != 1) reject_param_value("set_oil_temperature.system", system, ParamInfo{0, 1, "-", "-"});
  check_input("oil_temp_k", temp_k, 200.0, 450.0, "K");
  impl_->model().set_oil_temperature(system, temp_k);
}
void HeliPlant::replace_hp_filter(int system) {
  if (system != 0 && system != 1) reject_param_value("replace_hp_filter.system", system, ParamInfo{0, 1, "-", "-"});
  impl_->model().replace_hp_filter(system);
}

const HeliParams& HeliPlant::params() const { return impl_->params(); }
const HeliTruth& HeliPlant::truth() const { return impl_->truth(); }
const HeliCondition& HeliPlant::condition() const { return impl_->model().condition(); }
const HeliSlowStates& HeliPlant::slow_states() const { return impl_->model().slow_states(); }
const HeliModel& HeliPlant::model() const { return impl_->model().ode(); }
const std::vector<double>& HeliPlant::state() const { return impl_->state(); }
const std::array<double, kHeliActuators>& HeliPlant::dp_a() const { return impl_->model().dp_a(); }
const std::array<double, kHeliActuators>& HeliPlant::dp_b() const { return impl_->model().dp_b(); }
double HeliPlant::time_s() const { return impl_->time_s(); }
double HeliPlant::sample_period_s() const { return impl_->sample_period_s(); }
long HeliPlant::samples() const { return impl_->samples(); }
IntegratorStats HeliPlant::stats() const { return impl_->stats(); }

}  // namespace ehsa::plant
