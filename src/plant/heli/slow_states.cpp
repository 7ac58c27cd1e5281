#include "ehsa/plant/heli/slow_states.hpp"

#include <cmath>
#include <array>

namespace ehsa::plant {

HeliSlowStates::HeliSlowStates(const HeliParams& p, double initial_temp_k)
    : p_(p), table_(make_debris_table(p.debris.hp, p.debris.lp, p.debris.seal, p.debris.pump)) {
  cond_.temp_k = {initial_temp_k, initial_temp_k};
}

void HeliSlowStates::advance(const HeliModel& model, const double* x, double t, double dt_s, double fuel_temp_k,
                             double acceleration) {
  HeliModel::Aux aux;
  std::array<double, HeliModel::kStateCount> dx{};
  model.evaluate(t, x, dx.data(), aux);
  advance(x, aux, dt_s, fuel_temp_k, acceleration);
}

void HeliSlowStates::replace_hp_filter(int system) {
  const auto ks = static_cast<std::size_t>(system);
  ledger_[ks].replace_hp();  // the element and its cake leave (counted as removed); pump wear stays
  cond_.hp_clogging[ks] = clogging_ratio(p_.hp_filter, ledger_[ks].hp_m3);
}

void HeliSlowStates::advance(const double* x, const HeliModel::Aux& aux, double dt_s, double fuel_temp_k,
                             double acceleration) {
  using L = HeliLayout;
  using H = HydraulicSystemState;
  std::array<double, kHeliSystems> seal_debris{0.0, 0.0};
  for (int j = 0; j < kHeliActuators; ++j) {
    const double* a = x + L::actuator(j);
    const double v = a[TandemState::kMech + SleeveRodState::kRodVel] - a[TandemState::kMech + SleeveRodState::kSleeveVel];
    const double scale = j == kHeliTra ? std::sqrt(p_.tra.area_m2 / p_.mra.area_m2) : 1.0;
    SealParams piston = p_.piston_seal, gland = p_.gland_seal;
    piston.diameter_m *= scale;
    gland.diameter_m *= scale;
    const double dps[3] = {a[TandemState::kP1] - a[TandemState::kP2], a[TandemState::kP2] - a[TandemState::kP3],
                           a[TandemState::kP3] - a[TandemState::kP4]};
    const SealParams* seals[3] = {&piston, &gland, &piston};
    auto& worn = cond_.seal_worn_m3[static_cast<std::size_t>(j)];
    for (int s = 0; s < 3; ++s) {
      const double dv = acceleration * seal_wear_rate_m3_s(*seals[s], v, dps[s]) * dt_s;
      worn[static_cast<std::size_t>(s)] += dv;
      seal_debris[s == 2 ? 1 : 0] += dv;
    }
  }
  const double sliding_m_s = p_.pump.pitch_radius_m * p_.pump.shaft_speed_rad_s;
  for (int k = 0; k < kHeliSystems; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const double dv_pump = acceleration * p_.debris.pump_wear_coef_m3_n_m * p_.debris.pump_contact_force_n * sliding_m_s * dt_s;
    pump_worn_[ks] += dv_pump;
    cond_.pump_wear_depth_m[ks] = p_.debris.pump_leak_wear_fraction * pump_worn_[ks] / p_.debris.valve_plate_area_m2;
    ledger_[ks].add(table_, seal_debris[ks], dv_pump);
    cond_.hp_clogging[ks] = clogging_ratio(p_.hp_filter, ledger_[ks].hp_m3);
    cond_.lp_clogging[ks] = clogging_ratio(p_.lp_filter, ledger_[ks].lp_m3);
    // Heat: the pump's geometric flow leaves the reservoir at p_res and every watt of
    // hydraulic power it adds ends as heat in the fluid (throttling in valves, filters, lines,
    // leaks, friction), less nothing: no net work is stored over a sample's cycle.
    const HydraulicSystemFlows<double>& f = aux.sys[ks];
    const double* xs = x + L::system(k);
    heat_[ks] = (f.delivery + f.case_drain) * (xs[H::kOutlet] - f.reservoir_pa);
    cond_.temp_k[ks] = thermal_step_k(p_.thermal, cond_.temp_k[ks], heat_[ks], fuel_temp_k, dt_s);
  }
}

}  // namespace ehsa::plant
