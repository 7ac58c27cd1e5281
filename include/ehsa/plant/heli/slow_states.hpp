#pragma once
// The slow states of the helicopter system, advanced per sample outside the stiff solve
// (HELICOPTER.md 2.3 and 3): Archard wear of each internal seal (eq. 11, from the truth of the
// sample: relative rod speed and the seal's pressure difference), pump wear (slipper and
// valve-plate sliding at R_p omega under the net contact force; a fraction sets the leak-path
// depth, 3.4), debris from both sources split by size into the HP and LP filters and the
// fluid (debris.hpp) with one ledger per system, the clogging ratios from the deposits
// (Kepler/packing, filter.hpp), and the oil temperature of each system (thermal lump, exact
// exponential with the sample's heat held). condition() hands them to HeliModel for the next
// sample: their change per sample is far below the integrator tolerance (splitting error).
//
// Debris routing: seals of chambers 1-2 (piston A) and the gland shed into HS01's return
// (valve a), piston B into HS02's; each pump into its own system.
#include <array>

#include "ehsa/plant/components/debris.hpp"
#include "ehsa/plant/heli/heli_model.hpp"

namespace ehsa::plant {

class HeliSlowStates {
 public:
  explicit HeliSlowStates(const HeliParams& p, double initial_temp_k = 313.15);
  // Advance by one sample from the state x at its end (the model's algebraic flows evaluated
  // there), with the fuel temperature of the heat exchanger. Wear and debris scale with
  // `acceleration` (accelerated histories, HELICOPTER.md 3.7).
  void advance(const HeliModel& model, const double* x, double t, double dt_s, double fuel_temp_k,
               double acceleration = 1.0);
  // The same from the model's algebraic quantities at x, already evaluated (no allocation).
  void advance(const double* x, const HeliModel::Aux& aux, double dt_s, double fuel_temp_k, double acceleration = 1.0);
  // HP element of `system` replaced (HELICOPTER.md 3.7 step 5): its deposit leaves the ledger as
  // removed, the clogging restarts at the clean element; the pump's worn volume is kept.
  void replace_hp_filter(int system);
  HeliCondition condition() const { return cond_; }
  // The thermal lump of `system` set to t_k (a start temperature other than the common one).
  void set_temperature_k(int system, double t_k) { cond_.temp_k[static_cast<std::size_t>(system)] = t_k; }
  const DebrisLedger& ledger(int system) const { return ledger_[static_cast<std::size_t>(system)]; }
  const DebrisTable& table() const { return table_; }
  double pump_worn_m3(int system) const { return pump_worn_[static_cast<std::size_t>(system)]; }
  // Heat put into system k's lump over the last sample (W).
  double heat_w(int system) const { return heat_[static_cast<std::size_t>(system)]; }

 private:
  HeliParams p_;
  DebrisTable table_;
  HeliCondition cond_;
  std::array<DebrisLedger, kHeliSystems> ledger_;
  std::array<double, kHeliSystems> pump_worn_{}, heat_{};
};

}  // namespace ehsa::plant
