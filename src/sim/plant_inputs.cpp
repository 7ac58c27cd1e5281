#include "ehsa/sim/plant_inputs.hpp"

namespace ehsa::sim {

plant::PlantInputs plant_inputs(const Environment& env) noexcept {
  plant::PlantInputs in;
  in.oil_temp_k = env.oil_temp_k;
  in.supply_pa = env.supply_pa;
  in.return_pa = env.return_pa;
  in.airspeed_m_s = env.airspeed_m_s;
  in.altitude_m = env.altitude_m;
  in.on_ground = env.on_ground;
  return in;
}

}  // namespace ehsa::sim
