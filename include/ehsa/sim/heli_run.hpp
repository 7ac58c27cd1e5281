#pragma once
// One scenario of seed 001's helicopter system (plant::HeliPlant, heli/mission.hpp's named
// scenarios) to CSV: the command, the plate pose, per actuator the true stroke and the rod
// LVDT reading, per system the supply (true and sensed), pump outlet, HP filter flow (true and
// the virtual flow sensor), HP filter dP (true and sensed), return, reservoir volume, oil
// temperature and HP clogging. The scenario's condition is the plant's start; wear, debris and
// heat advance every sample. Shared by ehsa-heli-sim and `ehsa-sim --system heli`.
#include <cstdint>
#include <ostream>
#include <string>

#include "ehsa/plant/heli/params.hpp"
#include "ehsa/plant/integrator.hpp"

namespace ehsa::sim {

struct HeliRunOptions {
  double duration_s = -1.0;  ///< simulated time (s); <= 0: the mission's length
  std::uint64_t seed = 1;    ///< noise, load and vibration seed
  int every = 1;             ///< write every n-th sample (>= 1)
  int csv_digits = 9;        ///< significant digits, 1-17
};

struct HeliRunSummary {
  long samples = 0;
  double sim_time_s = 0.0;
  plant::IntegratorStats stats;
};

std::string heli_csv_header();
// Throws std::invalid_argument for an unknown scenario (naming the known ones), ConfigError
// for bad options, ParameterError and SolverError from the plant.
HeliRunSummary run_heli_scenario(plant::HeliParams p, const std::string& scenario, const HeliRunOptions& options,
                                 std::ostream& csv);

}  // namespace ehsa::sim
