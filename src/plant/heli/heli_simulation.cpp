#include "ehsa/plant/heli/heli_simulation.hpp"

namespace ehsa::plant {

namespace {
HeliParams with_condition(HeliParams p, const HeliCondition& c) {
  p.condition = condition_params_of(c);
  return p;
}
}  // namespace

HeliSimulation::HeliSimulation(const HeliParams& p, const HeliCondition& c, std::uint64_t seed, bool loads_on)
    : plant_(with_condition(p, c), seed), loads_on_(loads_on) {}

void HeliSimulation::set_equalisation(double k_eq_a_pa) {
  HeliParams q = plant_.params();
  q.controller.equalisation_a_pa = k_eq_a_pa;
  plant_.set_params(q);
}

}  // namespace ehsa::plant
