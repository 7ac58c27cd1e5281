// ehsa-heli-sim: one scenario of seed 001's helicopter hydraulic system (HeliPlant: two
// pumps/PCMs, four tandem actuators, swash plate, loops, rotor loads, sensors, slow states) to
// CSV, the sibling of ehsa-sim for the second plant (issue 10). Parameters from the built-in
// config/heli_reference.yaml, a --config file and --param overrides, with the same
// file:line:key errors. Exit codes as ehsa-sim's: 0 ok, 2 usage or configuration, 3 solver,
// 4 output.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "ehsa/plant/errors.hpp"
#include "ehsa/plant/heli/heli_plant.hpp"
#include "ehsa/plant/heli/life.hpp"
#include "ehsa/plant/heli/mission.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/heli_params_config.hpp"
#include "ehsa/sim/heli_run.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitUsage = 2;
constexpr int kExitSolver = 3;
constexpr int kExitOutput = 4;

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "ehsa-heli-sim: %s\n", message.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run one scenario of the helicopter hydraulic system (seed 001) and write truth and sensor streams as CSV.",
               "ehsa-heli-sim"};
  std::string scenario_name = "forward-flight";
  double duration_s = -1.0;
  std::string out_path = "-";
  std::string config_path;
  std::vector<std::string> params;
  std::uint64_t seed = 1;
  int decimate = 10;
  bool list = false;
  double life_fh = 0.0;
  double window_s = 0.5;
  double acceleration = 1.0;
  std::uint64_t history = 0;
  bool fixed_flights = false;
  app.add_option("--scenario", scenario_name, "scenario name (see --list); default forward-flight");
  app.add_option("--duration", duration_s, "simulated time (s); default: the mission's length");
  app.add_option("--out", out_path, "output CSV file, '-' for stdout (default)");
  app.add_option("--config", config_path, "parameter file (YAML); default: the built-in config/heli_reference.yaml");
  app.add_option("--param", params, "override one parameter, key=value (repeatable)");
  app.add_option("--seed", seed, "noise, load and vibration seed (default 1)");
  app.add_option("--every", decimate, "write every n-th sample (default 10: 100 Hz)")->check(CLI::PositiveNumber);
  app.add_flag("--list", list, "list the scenarios and exit");
  app.add_option("--life", life_fh, "run a life of this many flight hours through flight windows (HELICOPTER.md 3.7) "
                                    "and write one row per flight instead of a scenario")
      ->check(CLI::PositiveNumber);
  app.add_option("--window", window_s, "fast-plant window per flight (s), with --life; default 0.5")
      ->check(CLI::PositiveNumber);
  app.add_option("--acceleration", acceleration, "wear multiplier, with --life; default 1")->check(CLI::PositiveNumber);
  app.add_option("--history", history, "history index, with --life: its own flight and plant streams (default 0)");
  app.add_flag("--fixed-flights", fixed_flights, "with --life: fixed 1.5 FH forward-flight windows instead of drawn flights");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(kExitUsage, std::string(e.what()) + " (see --help)");
  }
  if (list) {
    for (const auto& n : ehsa::plant::heli_scenario_names()) std::printf("%s\n", n.c_str());
    return kExitOk;
  }
  try {
    ehsa::plant::HeliParams p = config_path.empty() ? ehsa::sim::load_builtin_heli_params()
                                                    : ehsa::sim::load_heli_params_file(config_path);
    for (const auto& a : params) ehsa::sim::apply_heli_param_override(p, a);
    if (life_fh > 0.0) {
      ehsa::plant::LifeSettings ls;
      ls.flight_hours = life_fh;
      ls.window_s = window_s;
      ls.acceleration = acceleration;
      ls.seed = seed;
      ls.history = history;
      ls.drawn_flights = !fixed_flights;
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<ehsa::plant::FlightRecord> life = ehsa::plant::run_life(p, ls);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::ofstream lf;
      if (out_path != "-") {
        lf.open(out_path, std::ios::binary | std::ios::trunc);
        if (!lf) return fail(kExitOutput, "cannot open '" + out_path + "'");
      }
      std::ostream& o = out_path == "-" ? std::cout : lf;
      o.precision(9);
      o << "fh,duration_h,ground_temp_k,ambient_temp_k,vibration_scale,segment,hs1_hp_clogging,hs1_hp_deposit_m3,"
           "pump1_worn_m3,mra1_seal_a_worn_m3,hs1_ledger_balance_m3,hs1_ledger_produced_m3,hs1_temp_k,hs1_hp_replaced\n";
      int replaced = 0;
      for (const auto& r : life) {
        o << r.fh << ',' << r.duration_h << ',' << r.ground_temp_k << ',' << r.ambient_temp_k << ',' << r.vibration_scale
          << ',' << r.segment << ',' << r.hp_clogging << ',' << r.hp_deposit_m3 << ',' << r.pump_worn_m3 << ','
          << r.seal_worn_m3 << ',' << r.ledger_balance_m3 << ',' << r.ledger_produced_m3 << ',' << r.oil_temp_k << ','
          << (r.hp_replaced ? 1 : 0) << '\n';
        replaced += r.hp_replaced ? 1 : 0;
      }
      std::fprintf(stderr, "ehsa-heli-sim: %zu %s flights, %.0f FH, window %.3g s: wall %.1f s; HS01 HP clogging %.3f "
                   "(%d replacements), ledger balance %.3g m^3 of %.3g m^3 produced\n",
                   life.size(), fixed_flights ? "fixed" : "drawn", life.back().fh, window_s, wall, life.back().hp_clogging,
                   replaced, life.back().ledger_balance_m3, life.back().ledger_produced_m3);
      if (!o) return fail(kExitOutput, "write failed");
      return kExitOk;
    }
    std::ofstream file;
    if (out_path != "-") {
      file.open(out_path, std::ios::binary | std::ios::trunc);
      if (!file) return fail(kExitOutput, "cannot open '" + out_path + "'");
    }
    std::ostream& o = out_path == "-" ? std::cout : file;
    ehsa::sim::HeliRunOptions ro;
    ro.duration_s = duration_s;
    ro.seed = seed;
    ro.every = decimate;
    (void)ehsa::sim::run_heli_scenario(p, scenario_name, ro, o);
    if (!o) return fail(kExitOutput, "write failed");
    return kExitOk;
  } catch (const ehsa::sim::ConfigError& e) {
    return fail(kExitUsage, e.what());
  } catch (const ehsa::plant::ParameterError& e) {
    return fail(kExitUsage, e.what());
  } catch (const std::invalid_argument& e) {
    return fail(kExitUsage, e.what());
  } catch (const ehsa::plant::SolverError& e) {
    return fail(kExitSolver, e.what());
  } catch (const std::exception& e) {
    return fail(1, e.what());
  }
}
