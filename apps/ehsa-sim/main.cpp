// ehsa-sim: run one scenario of the reference EHSA plant and write the sensor streams (plus
// truth columns) as CSV at the sample rate. See apps/ehsa-sim/README.md.
//
// Exit codes (also printed by --help):
//   0 success, 1 unexpected internal error, 2 bad usage or configuration (unknown option,
//   invalid YAML, --param, scenario name, duration, parameter or input out of range),
//   3 solver failure (CVODE), 4 the output file cannot be written.
#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehsa/plant/errors.hpp"
#include "ehsa/plant/heli/mission.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/embedded.hpp"
#include "ehsa/sim/heli_params_config.hpp"
#include "ehsa/sim/heli_run.hpp"
#include "ehsa/sim/params_config.hpp"
#include "ehsa/sim/run.hpp"
#include "ehsa/sim/scenario_config.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitUsage = 2;
constexpr int kExitSolver = 3;
constexpr int kExitOutput = 4;

constexpr const char* kExitCodesText =
    "Exit codes: 0 success; 1 unexpected internal error; 2 bad usage or configuration\n"
    "(options, YAML, --param, scenario, duration, parameter or input range); 3 solver\n"
    "failure (CVODE); 4 output file cannot be written.";

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "ehsa-sim: error: %s\n", message.c_str());
  return code;
}

void list_scenarios(const ehsa::sim::ScenarioSet& set) {
  std::printf("%-18s %-10s %10s  %s\n", "name", "type", "duration_s", "description");
  for (const auto& s : set.scenarios) {
    std::printf("%-18s %-10s %10g  %s\n", s.name.c_str(),
                ehsa::sim::kScenarioTypeNames[static_cast<int>(s.type)], s.duration_s,
                s.description.c_str());
  }
}

// A failed run must not leave a plausible-looking partial CSV behind.
struct OutputGuard {
  std::string path;
  bool keep = false;
  ~OutputGuard() {
    if (!keep && !path.empty() && path != "-") std::remove(path.c_str());
  }
};

// Opens the output (a failed run leaves no partial file), runs `run(out)` timed, closes it and
// logs the real-time factor and CVODE's work. Summary: samples, sim_time_s, stats.
template <class Run>
int write_csv_run(const std::string& out_path, const std::string& label, Run run) {
  std::ofstream file;
  OutputGuard guard{out_path};
  if (out_path != "-") {
    file.open(out_path, std::ios::binary | std::ios::trunc);
    if (!file) return fail(kExitOutput, "cannot open '" + out_path + "' for writing");
  }
  std::ostream& out = out_path == "-" ? std::cout : file;
  // The one place that reads a clock: the real-time factor of the run.
  const auto t0 = std::chrono::steady_clock::now();
  const auto summary = run(out);
  const auto t1 = std::chrono::steady_clock::now();
  out.flush();
  if (!out) return fail(kExitOutput, "writing '" + out_path + "' failed");
  if (file.is_open()) {
    file.close();
    if (!file) return fail(kExitOutput, "closing '" + out_path + "' failed");
  }
  guard.keep = true;
  const double wall_s = std::chrono::duration<double>(t1 - t0).count();
  const auto& st = summary.stats;
  auto log = spdlog::stderr_logger_st("ehsa-sim");
  log->set_pattern("ehsa-sim: %v");
  log->info("{}: {} samples, {:.3f} s simulated in {:.3f} s wall, real-time factor {:.2f}", label, summary.samples,
            summary.sim_time_s, wall_s, wall_s > 0.0 ? summary.sim_time_s / wall_s : 0.0);
  log->info("CVODE: {} steps, {} RHS evaluations, {} Jacobians, {} LU setups, {} error-test "
            "and {} nonlinear failures",
            st.steps, st.rhs_evals, st.jac_evals, st.lin_setups, st.error_test_failures, st.nonlinear_failures);
  return kExitOk;
}

// --system heli: the helicopter's named scenarios (heli/mission.hpp) through the shared writer
// (sim/heli_run.hpp), every sample as the EHSA's CSV; the EHSA-only options are refused.
int run_heli(const CLI::App& app, const std::string& scenario_name, double duration_s, const std::string& out_path,
             const std::string& config_path, const std::vector<std::string>& params, std::uint64_t seed, int csv_digits,
             bool list, bool print_params) {
  for (const char* ehsa_only : {"--scenarios", "--set", "--defaults", "--write-params"}) {
    if (app.count(ehsa_only) != 0) return fail(kExitUsage, std::string(ehsa_only) + " is not available with --system heli");
  }
  if (list) {
    for (const std::string& n : ehsa::plant::heli_scenario_names()) std::printf("%s\n", n.c_str());
    return kExitOk;
  }
  try {
    ehsa::plant::HeliParams p = config_path.empty() ? ehsa::sim::load_builtin_heli_params()
                                                    : ehsa::sim::load_heli_params_file(config_path);
    for (const std::string& a : params) ehsa::sim::apply_heli_param_override(p, a);
    if (print_params) {
      for (const auto& [path, value] : ehsa::sim::heli_param_values(p)) std::printf("%s=%s\n", path.c_str(), value.c_str());
      return kExitOk;
    }
    if (scenario_name.empty()) return fail(kExitUsage, "--scenario is required (see --system heli --list)");
    if (out_path.empty()) return fail(kExitUsage, "--out is required ('-' for stdout)");
    (void)ehsa::plant::heli_scenario(scenario_name);  // an unknown name is a usage error before any output
    ehsa::sim::HeliRunOptions options;
    options.duration_s = duration_s;
    options.seed = seed;
    options.csv_digits = csv_digits;
    return write_csv_run(out_path, "heli " + scenario_name,
                         [&](std::ostream& out) { return ehsa::sim::run_heli_scenario(p, scenario_name, options, out); });
  } catch (const ehsa::sim::ConfigError& e) {
    return fail(kExitUsage, e.what());
  } catch (const ehsa::plant::ParameterError& e) {
    return fail(kExitUsage, e.what());
  } catch (const std::invalid_argument& e) {
    return fail(kExitUsage, e.what());
  } catch (const ehsa::plant::SolverError& e) {
    return fail(kExitSolver, e.what());
  }
}

int run(int argc, char** argv) {
  CLI::App app{"Run one scenario of the reference EHSA plant and write the sensor streams as CSV.",
               "ehsa-sim"};
  app.footer(kExitCodesText);
  std::string scenario_name;
  double duration_s = -1.0;
  std::string out_path;
  std::string config_path;
  std::string scenarios_path;
  std::vector<std::string> params;
  std::vector<std::string> sets;
  std::uint64_t seed = 1;
  int csv_digits = 9;
  bool list = false;
  bool print_params = false;
  bool defaults = false;
  std::string write_params_path;
  std::string system = "ehsa";
  app.add_option("--system", system,
                 "plant: ehsa (seed 000's reference EHSA, default) or heli (seed 001's helicopter system: "
                 "its named scenarios, config/heli_reference.yaml for --config and --param)")
      ->check(CLI::IsMember({"ehsa", "heli"}));
  app.add_option("--scenario", scenario_name, "scenario name (see --list)");
  app.add_option("--duration", duration_s, "simulated time (s); default: the scenario's duration_s");
  app.add_option("--out", out_path, "output CSV file, '-' for stdout");
  app.add_option("--config", config_path,
                 "parameter file (YAML); default: the built-in config/ehsa_reference.yaml");
  app.add_option("--scenarios", scenarios_path,
                 "scenario file (YAML); default: the built-in config/scenarios.yaml");
  app.add_option("--param", params, "override one parameter, key=value (repeatable), e.g. "
                                    "--param leakage.k1_m3_s_pa=2e-13");
  app.add_option("--set", sets, "override one key of the chosen scenario, key=value (repeatable), "
                                "e.g. --set amplitude_m=0.002 --set environment.oil_temp_k=253.15");
  app.add_option("--seed", seed, "noise and gust seed (default 1)");
  app.add_option("--csv-digits", csv_digits,
                 "significant digits of the CSV reals, 1-17 (default 9; 17 round-trips exactly)")
      ->check(CLI::Range(1, 17));
  app.add_flag("--list", list, "list the scenarios and exit");
  app.add_flag("--print-params", print_params, "print the resolved parameters (path=value) and exit");
  app.add_flag("--defaults", defaults,
               "start from the plant's built-in struct defaults instead of a parameter file");
  app.add_option("--write-params", write_params_path,
                 "write the resolved parameters as YAML to FILE (keeping FILE's comments) and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(kExitUsage, std::string(e.what()) + " (see --help)");
  }

  using ehsa::sim::ConfigError;
  if (system == "heli") return run_heli(app, scenario_name, duration_s, out_path, config_path, params, seed, csv_digits, list,
                                        print_params);
  try {
    const ehsa::sim::ScenarioSet scenarios = scenarios_path.empty()
                                                 ? ehsa::sim::load_builtin_scenarios()
                                                 : ehsa::sim::load_scenarios_file(scenarios_path);
    if (list) {
      list_scenarios(scenarios);
      return kExitOk;
    }
    if (defaults && !config_path.empty()) {
      return fail(kExitUsage, "--defaults and --config exclude each other");
    }
    ehsa::plant::EhsaParams p = defaults               ? ehsa::plant::EhsaParams{}
                                : config_path.empty() ? ehsa::sim::load_builtin_params()
                                                      : ehsa::sim::load_params_file(config_path);
    ehsa::sim::apply_param_overrides(p, params);
    if (!write_params_path.empty()) {
      // Comments come from the file being replaced, else from the built-in reference file.
      std::string previous;
      if (std::ifstream probe(write_params_path); probe) {
        previous = ehsa::sim::read_text_file(write_params_path);
      } else {
        previous = std::string(ehsa::sim::embedded_file("ehsa_reference.yaml"));
      }
      const std::string text = ehsa::sim::params_to_yaml(p, previous);
      std::ofstream w(write_params_path, std::ios::binary | std::ios::trunc);
      if (!(w << text) || !(w.close(), w)) {
        return fail(kExitOutput, "cannot write '" + write_params_path + "'");
      }
      return kExitOk;
    }
    if (print_params) {
      for (const auto& [path, value] : ehsa::sim::param_values(p)) {
        std::printf("%s=%s\n", path.c_str(), value.c_str());
      }
      return kExitOk;
    }
    if (scenario_name.empty()) return fail(kExitUsage, "--scenario is required (see --list)");
    if (out_path.empty()) return fail(kExitUsage, "--out is required ('-' for stdout)");
    ehsa::sim::ScenarioSpec scenario = scenarios.find(scenario_name);
    for (const std::string& a : sets) ehsa::sim::apply_scenario_override(scenario, a);
    ehsa::sim::RunOptions options;
    options.duration_s = duration_s;
    options.seed = seed;
    options.csv_digits = csv_digits;
    if (app.count("--duration") != 0) {
      // Checked here so a bad value is a usage error before any output is created.
      (void)ehsa::sim::sample_count(duration_s, p.controller.sample_period_s);
    }

    return write_csv_run(out_path, scenario.name, [&](std::ostream& out) {
      return ehsa::sim::run_scenario(p, scenario, options, out);
    });
  } catch (const ConfigError& e) {
    return fail(kExitUsage, e.what());
  } catch (const ehsa::plant::ParameterError& e) {
    return fail(kExitUsage, e.what());
  } catch (const ehsa::plant::SolverError& e) {
    return fail(kExitSolver, e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    return fail(kExitInternal, std::string("internal error: ") + e.what());
  } catch (...) {
    return fail(kExitInternal, "internal error (unknown exception)");
  }
}
