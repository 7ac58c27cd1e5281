#pragma once
// The one conversion from a run's operating conditions (sim::Environment) to the plant's
// inputs: every run loop (ehsa-sim's scenarios, the BIT stimulus, the HIL life's idle frames)
// starts its PlantInputs here, so a new environment field reaches them all at once.
#include "ehsa/plant/ehsa/ehsa_plant.hpp"
#include "ehsa/sim/scenario.hpp"

namespace ehsa::sim {

// Oil temperature, supply and return pressure, airspeed, altitude and on_ground from `env`;
// the command fields (position, force, open loop, current) at their PlantInputs defaults.
plant::PlantInputs plant_inputs(const Environment& env) noexcept;

}  // namespace ehsa::sim
