#include "ehsa/plant/heli/heli_sensors.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ehsa::plant {

namespace {

// Reads channels in order from one generator and remembers whether all stayed in range.
struct ChannelReader {
  ehsa::core::Rng& rng;
  bool ok = true;
  double operator()(const ChannelParams& c, double v, bool& in_range) {
    const AdcReading q = read_channel(c, v, rng);
    in_range = q.in_range;
    ok = ok && q.in_range;
    return q.value;
  }
};

}  // namespace

double virtual_flow_m3_s(double cd_area_m2, double dp_pa, double density_kg_m3) {
  return cd_area_m2 * std::sqrt(2.0 * std::max(dp_pa, 0.0) / density_kg_m3);
}

HeliSensors::HeliSensors(const HeliParams& p) : p_(p) { configure(); }

HeliSensorFrame HeliSensors::sample(const HeliModel& model, const double* x, double t, const HeliOdeInputs& in,
                                    const HeliCondition& cond, ehsa::core::Rng& rng) {
  HeliModel::Aux aux;
  std::array<double, HeliModel::kStateCount> dx{};
  model.evaluate(t, x, dx.data(), aux);
  return sample(model, x, aux, t, in, cond, rng);
}

void HeliSensors::set_params(const HeliParams& p) {
  p_ = p;
  configure();
}

void HeliSensors::configure() {
  const double dt = p_.controller.sample_period_s;
  for (auto& f : rod_) f.configure(p_.sensors.rod_lvdt.bandwidth_hz, p_.sensors.rod_lvdt.damping, dt);
  for (auto& pair : spool_)
    for (auto& f : pair) f.configure(p_.sensors.spool_lvdt.bandwidth_hz, p_.sensors.spool_lvdt.damping, dt);
}

HeliSensorFrame HeliSensors::sample(const HeliModel& model, const double* x, const HeliModel::Aux& aux, double t,
                                    const HeliOdeInputs& in, const HeliCondition& cond, ehsa::core::Rng& rng) {
  using L = HeliLayout;
  using H = HydraulicSystemState;
  const HeliSensorParams& n = p_.sensors;
  HeliSensorFrame f;
  f.t_s = t;
  for (int j = 0; j < kHeliActuators; ++j) {
    const auto js = static_cast<std::size_t>(j);
    const double* a = x + L::actuator(j);
    const double stroke = a[TandemState::kMech + SleeveRodState::kRodPos] - a[TandemState::kMech + SleeveRodState::kSleevePos];
    const double spool[2] = {a[TandemState::kValveA + ServoValveState::kSpool], a[TandemState::kValveB + ServoValveState::kSpool]};
    if (!primed_) {
      rod_[js].reset(stroke);
      spool_[js][0].reset(spool[0]);
      spool_[js][1].reset(spool[1]);
    }
    HeliActuatorReadings& r = f.actuator[js];
    ChannelReader read{rng};
    r.rod_m = read(n.rod_lvdt.ch, rod_[js].update(stroke), r.rod_valid);
    for (std::size_t s = 0; s < 2; ++s) r.spool_m[s] = read(n.spool_lvdt.ch, spool_[js][s].update(spool[s]), r.spool_valid[s]);
    r.current_a[0] = read(n.current, in.current_a(j), r.current_valid[0]);
    r.current_a[1] = read(n.current, in.current_b(j), r.current_valid[1]);
    for (std::size_t c = 0; c < 4; ++c)
      r.chamber_pa[c] = read(n.chamber_pressure, a[TandemState::kP1 + static_cast<int>(c)], r.chamber_valid[c]);
    r.chamber_dp_pa[0] = read(n.chamber_dp, a[TandemState::kP1] - a[TandemState::kP2], r.chamber_dp_valid[0]);
    r.chamber_dp_pa[1] = read(n.chamber_dp, a[TandemState::kP3] - a[TandemState::kP4], r.chamber_dp_valid[1]);
    r.valid = read.ok;
  }
  primed_ = true;
  for (int k = 0; k < kHeliSystems; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const double* s = x + L::system(k);
    const HydraulicSystemConst& c = model.system(k);
    const double q = aux.sys[ks].hp_filter;
    const double filter_dp = filter_drop_pa(c.hp, q);
    const double orifice_dp = c.flow_orifice_b * q * std::abs(q);
    HeliSystemReadings& r = f.system[ks];
    ChannelReader read{rng};
    r.supply_pa = read(n.supply, s[H::kSupply], r.supply_valid);
    r.filter_dp_pa = read(n.filter_dp, filter_dp, r.filter_dp_valid);
    r.orifice_dp_pa = read(n.orifice_dp, orifice_dp, r.orifice_dp_valid);
    r.oil_temp_k = read(n.oil_temp, cond.temp_k[ks], r.oil_temp_valid);
    r.flow_valid = r.orifice_dp_valid && r.oil_temp_valid;
    // The map uses the density at the measured tank temperature and the nominal supply.
    const double rho = density_kg_m3(p_.fluid, r.oil_temp_k, p_.pump.deadhead_pressure_pa);
    r.flow_m3_s = virtual_flow_m3_s(n.flow_orifice_cd_area_m2, r.orifice_dp_pa, rho);
    r.low_pressure = s[H::kSupply] < kLowPressureSwitchPa;
    r.filter_indicator = filter_indicator(p_.hp_filter, filter_dp, cond.temp_k[ks]);
    r.reservoir_level = reservoir_level(p_.reservoir, s[H::kReservoir]);
    r.valid = read.ok;
  }
  return f;
}

}  // namespace ehsa::plant
