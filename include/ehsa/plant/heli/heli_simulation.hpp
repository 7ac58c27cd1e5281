#pragma once
// The helicopter's first sampled driver, now a thin wrapper over HeliPlant (heli_plant.hpp: the
// model on the generic SampledPlant) for the callers written against it: one control sample
// per step() with a fixed loads setting, the condition set from outside (the caller holds its
// own slow states), the state vector and the model for algebraic evaluations.
#include <array>
#include <cstdint>
#include <vector>

#include "ehsa/plant/heli/heli_model.hpp"
#include "ehsa/plant/heli/heli_plant.hpp"
#include "ehsa/plant/heli/heli_sensors.hpp"
#include "ehsa/plant/integrator.hpp"

namespace ehsa::plant {

class HeliSimulation {
 public:
  // loads_on: N_b/rev rotor load modulation and frame vibration drawn from `seed`; off: the
  // steady rotor and tail loads only, frame at rest. The condition c replaces p.condition.
  HeliSimulation(const HeliParams& p, const HeliCondition& c, std::uint64_t seed, bool loads_on);

  // One sample: loops, loads, integration, then the sensor readings at the sample's end.
  HeliSensorFrame step(const HeliCommand& cmd) { return plant_.step(HeliInputs{cmd, 313.15, loads_on_}); }
  const std::vector<double>& state() const { return plant_.state(); }
  double time_s() const { return plant_.time_s(); }
  IntegratorStats stats() const { return plant_.stats(); }
  const HeliModel& model() const { return plant_.model(); }
  double stroke_m(int j) const { return plant_.truth().actuator[static_cast<std::size_t>(j)].stroke_m; }
  // Chamber dP of each half at the last sample's start (what the equalisation fed back).
  const std::array<double, kHeliActuators>& dp_a() const { return plant_.dp_a(); }
  const std::array<double, kHeliActuators>& dp_b() const { return plant_.dp_b(); }
  // New equalisation gain from the next sample (a parameter change: CVODE reinitialised there).
  void set_equalisation(double k_eq_a_pa);
  // New slow-state condition from the next sample on (the ODE's constants; no restart: the
  // change per sample is below the integrator tolerance).
  void set_condition(const HeliCondition& c) { plant_.set_condition(c); }
  HeliPlant& plant() { return plant_; }

 private:
  HeliPlant plant_;
  bool loads_on_;
};

}  // namespace ehsa::plant
