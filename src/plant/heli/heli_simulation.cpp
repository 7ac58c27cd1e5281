#include "ehsa/plant/heli/heli_simulation.hpp"

#include <algorithm>
#include <cmath>


namespace ehsa::plant {

namespace {
constexpr std::uint64_t kHeliRngStream = 0x4e11ULL;
}

HeliSimulation::HeliSimulation(const HeliParams& p, const HeliCondition& c, std::uint64_t seed, bool loads_on)
    : model_(p), rng_(seed, kHeliRngStream), loads_(p.rotor, rng_), loads_on_(loads_on),
      k_eq_(p.controller.equalisation_a_pa), cond_(c), sensors_(p) {
  model_.set_condition(c);
  integrator_ = std::make_unique<CvodeIntegrator>(model_, model_.rest_state(), 0.0, heli_cvode_options(p, model_));
}

HeliSimulation::~HeliSimulation() = default;

const std::vector<double>& HeliSimulation::state() const { return integrator_->state(); }
CvodeStats HeliSimulation::stats() const { return integrator_->stats(); }

double HeliSimulation::stroke_m(int j) const {
  const double* a = state().data() + HeliLayout::actuator(j) + TandemState::kMech;
  return a[SleeveRodState::kRodPos] - a[SleeveRodState::kSleevePos];
}

HeliSensorFrame HeliSimulation::step(const HeliCommand& cmd) {
  const HeliParams& p = model_.params();
  const HeliControllerParams& ctl = p.controller;
  const double dt = ctl.sample_period_s;
  const double t0 = static_cast<double>(k_) * dt;
  const std::array<double, 3> z = swash_mix(model_.swash(), {cmd.heave_m, cmd.lon_rad, cmd.lat_rad});
  const std::vector<double>& x = state();
  HeliOdeInputs u;
  u.t0_s = t0;
  u.dt_s = dt;
  u.current_a_prev = last_.current_a;
  u.current_b_prev = last_.current_b;
  u.plate_prev = last_.plate;
  const double* sw = x.data() + HeliLayout::kSwash;
  if (loads_on_) {
    loads_.step(t0, dt, rng_);
    u.plate = loads_.plate_load(sw[0], std::atan(sw[1]), std::atan(sw[2]));
    u.frame = loads_.frame_segment();
  } else {
    u.plate = {p.rotor.steady_force_n + p.rotor.heave_gain_n_m * sw[0], -p.rotor.tilt_gain_n_m_rad * std::atan(sw[1]),
               -p.rotor.tilt_gain_n_m_rad * std::atan(sw[2])};
  }
  u.tra_force_n = p.tail_linkage.steady_force_n;
  for (int j = 0; j < kHeliActuators; ++j) {
    const auto js = static_cast<std::size_t>(j);
    const double target = j < 3 ? z[js] : cmd.tra_m;
    const double* a = x.data() + HeliLayout::actuator(j);
    const double e = target - stroke_m(j);
    // The design velocity gain is the MRA's (20 cm^2); a smaller bore moves faster per amp.
    const double area = j < 3 ? p.mra.area_m2 : p.tra.area_m2;
    const double gain = ctl.design_velocity_gain_m_s_a * p.mra.area_m2 / area;
    const double i0 = std::clamp(ctl.kv_1_s * e / gain, -ctl.current_limit_a, ctl.current_limit_a);
    dp_a_[js] = a[TandemState::kP1] - a[TandemState::kP2];
    dp_b_[js] = a[TandemState::kP3] - a[TandemState::kP4];
    const EqualisedCurrents c = equalised_currents(i0, k_eq_, dp_a_[js], dp_b_[js]);
    u.current_a[js] = c.a;
    u.current_b[js] = c.b;
  }
  if (k_ == 0) u.plate_prev = u.plate;  // the first sample starts from the load it applies
  model_.set_inputs(u);
  last_ = u;
  ++k_;
  integrator_->advance_to(static_cast<double>(k_) * dt);
  return sensors_.sample(model_, state().data(), time_s(), u, cond_, rng_);
}

}  // namespace ehsa::plant
