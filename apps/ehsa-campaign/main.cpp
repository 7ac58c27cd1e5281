// ehsa-campaign: seed 000 end to end on the plant.
//   ehsa-campaign run [--histories N] [--healthy M] [--seed S] [--jobs J] [--out DIR]
//   ehsa-campaign select-features [--levels N] [--repeats M] [--seed S] [--jobs J]
//     [--config FILE] [--param key=value]...
//     [--campaign-config FILE] [--life-config FILE] [--bit-config FILE] [--engine-config FILE]
//     [--history-param degraded|healthy:ID[@FLIGHT]:key=value]...
// Exit codes: 0 ok, 2 usage or configuration (one line naming file:line:key, or --param: key;
// also a campaign setting the engine refuses),
// 3 plant/solver or run-time error; also 3 when the campaign ran to the end but some histories
// were stopped by a solver error (results and the failures are in summary.json), 4 I/O.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <exception>
#include <functional>
#include <vector>

#include "ehsa/campaign/campaign.hpp"
#include "ehsa/campaign/heli_campaign.hpp"
#include "ehsa/campaign/heli_selection.hpp"
#include "ehsa/campaign/heli_settings.hpp"
#include "ehsa/campaign/selection.hpp"
#include "ehsa/campaign/settings.hpp"
#include "ehsa/campaign/shard.hpp"
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <unistd.h>
#include "ehsa/sim/bit_config.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/field_table.hpp"
#include "ehsa/sim/heli_params_config.hpp"
#include "ehsa/sim/params_config.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ehsa-campaign: leakage BIT, feature selection and life-history campaigns"};
  app.require_subcommand(1);
  app.option_defaults()->always_capture_default();
  // The settings come from config/campaign.yaml, life.yaml, bit.yaml and engine.yaml (the
  // built-in copies, or the files given); an option below overrides its key when given, so
  // the options are bound to a staging copy and applied after the files are loaded.
  ehsa::campaign::CampaignFiles settings_files;
  // Staging values start at the built-in files' so that --help shows them.
  ehsa::campaign::CampaignConfig cli;
  ehsa::campaign::SelectionConfig cli_sel;
  try {
    cli = ehsa::campaign::load_campaign_config({}, &cli_sel);
  } catch (const ehsa::sim::ConfigError& e) {
    std::fprintf(stderr, "ehsa-campaign: error: %s\n", e.what());
    return 2;
  }
  using CC = ehsa::campaign::CampaignConfig;
  using SC = ehsa::campaign::SelectionConfig;
  std::vector<std::function<void(CC&, SC&)>> given;
  // `opt`'s value is copied into the loaded settings by `copy` when the option was given.
  const auto overrides = [&given](CLI::Option* opt, std::function<void(CC&, SC&)> copy) {
    given.push_back([opt, copy](CC& c, SC& s) {
      if (opt->count() > 0) copy(c, s);
    });
  };
  std::vector<std::string> settings_set;
  const auto add_files = [&settings_files, &settings_set](CLI::App* sub) {
    sub->add_option("--setting", settings_set,
                    "override one key of a settings file: file:key=value with file campaign, "
                    "life, bit or engine, e.g. bit:level_s=0.8 (repeatable)");
    sub->add_option("--campaign-config", settings_files.campaign,
                    "campaign settings (YAML); default: the built-in config/campaign.yaml");
    sub->add_option("--life-config", settings_files.life,
                    "life histories and failure definition (YAML); default: the built-in "
                    "config/life.yaml");
    sub->add_option("--bit-config", settings_files.bit,
                    "leakage BIT (YAML); default: the built-in config/bit.yaml");
    sub->add_option("--engine-config", settings_files.engine,
                    "engine settings (YAML); default: the built-in config/engine.yaml");
  };
  auto* sel = app.add_subcommand("select-features",
                                 "sweep leakage over the environment and rank BIT features");
  overrides(sel->add_option("--levels", cli_sel.levels, "leakage levels, log-spaced healthy..failure")
                ->check(CLI::Range(3, 50)),
            [&](CC&, SC& s) { s.levels = cli_sel.levels; });
  overrides(sel->add_option("--repeats", cli_sel.repeats, "environment draws per level")
                ->check(CLI::Range(2, 100)),
            [&](CC&, SC& s) { s.repeats = cli_sel.repeats; });
  overrides(sel->add_option("--seed", cli_sel.seed, "seed"),
            [&](CC&, SC& s) { s.seed = cli_sel.seed; });
  sel->add_option("--jobs", cli_sel.jobs, "worker threads")->check(CLI::Range(1, 64));
  overrides(sel->add_option("--dp-levels", cli.bit.dp_levels_pa, "BIT pressure levels (Pa), in order")
                ->delimiter(','),
            [&](CC& c, SC&) { c.bit.dp_levels_pa = cli.bit.dp_levels_pa; });
  overrides(sel->add_option("--level-s", cli.bit.level_s, "time per pressure level (s)"),
            [&](CC& c, SC&) { c.bit.level_s = cli.bit.level_s; });
  add_files(sel);
  // Plant parameters for both subcommands: a file (default: the built-in reference) and
  // --param overrides, through the same validated loader as ehsa-sim and ehsa-hil.
  std::string config_path;
  std::vector<std::string> params_set;
  sel->add_option("--config", config_path,
                  "plant parameter file (YAML); default: the built-in config/ehsa_reference.yaml");
  sel->add_option("--param", params_set, "override one plant parameter, key=value (repeatable)");
  std::string out_dir = "campaign-out";
  bool plots = true;
  auto* run = app.add_subcommand("run", "life-history campaign: detection and RUL metrics");
  overrides(run->add_option("--histories", cli.degraded_histories, "degraded histories")
                ->check(CLI::Range(0, 1000)),
            [&](CC& c, SC&) { c.degraded_histories = cli.degraded_histories; });
  overrides(run->add_option("--healthy", cli.healthy_histories, "healthy histories (false alarms)")
                ->check(CLI::Range(0, 1000)),
            [&](CC& c, SC&) { c.healthy_histories = cli.healthy_histories; });
  overrides(run->add_option("--seed", cli.seed, "campaign seed"),
            [&](CC& c, SC&) { c.seed = cli.seed; });
  cli.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  run->add_option("--jobs", cli.jobs, "worker threads (results do not depend on it)")
      ->check(CLI::Range(1, 64));
  run->add_option("--out", out_dir, "output directory");
  overrides(run->add_option("--baseline", cli.life.baseline_flights, "detector baseline flights")
                ->check(CLI::Range(10, 500)),
            [&](CC& c, SC&) { c.life.baseline_flights = cli.life.baseline_flights; });
  run->add_flag("!--no-plots", plots, "skip the PNG plots");
  overrides(run->add_option("--particles", cli.particles, "particle count")
                ->check(CLI::Range(10, 1000)),
            [&](CC& c, SC&) { c.particles = cli.particles; });
  overrides(run->add_option("--x-noise", cli.indicator_noise_rel_sd_per_sqrt_h,
                            "process noise on the indicator, per failure indicator (1/sqrt(h))"),
            [&](CC& c, SC&) {
              c.indicator_noise_rel_sd_per_sqrt_h = cli.indicator_noise_rel_sd_per_sqrt_h;
            });
  overrides(run->add_option("--rate-noise", cli.growth_noise_sd_per_sqrt_h,
                            "random walk of the growth rate (1/h per sqrt(h))"),
            [&](CC& c, SC&) { c.growth_noise_sd_per_sqrt_h = cli.growth_noise_sd_per_sqrt_h; });
  run->add_option("--meas-rel", cli.measurement_sd_relative,
                  "measurement noise growth with the indicator (default: from the sweep)");
  overrides(run->add_flag("--adapt,!--no-adapt", cli.adapt_process_noise,
                          "innovation-based process-noise adaptation (default: campaign.yaml's)"),
            [&](CC& c, SC&) { c.adapt_process_noise = cli.adapt_process_noise; });
  add_files(run);
  std::string shard_text;
  run->add_option("--shard", shard_text,
                  "run only share K of N (1 <= K <= N) of the histories and write "
                  "OUT/shard-K-of-N.bin for 'ehsa-campaign merge' (e.g. a Slurm array task)");
  auto* merge = app.add_subcommand(
      "merge", "combine the shard files of a campaign into its summary.json, CSVs and plots");
  std::vector<std::string> shard_files;
  merge->add_option("shards", shard_files, "the shard files (all N of them)")->required();
  merge->add_option("--out", out_dir, "output directory");
  merge->add_flag("!--no-plots", plots, "skip the PNG plots");
  add_files(merge);
  merge->add_option("--config", config_path,
                    "plant parameter file (YAML) of the run; default: the built-in one");
  merge->add_option("--param", params_set, "the run's plant parameter overrides (repeatable)");
  run->add_option("--config", config_path,
                  "plant parameter file (YAML); default: the built-in config/ehsa_reference.yaml");
  run->add_option("--param", params_set, "override one plant parameter, key=value (repeatable)");
  std::vector<std::string> history_params;
  run->add_option("--history-param", history_params,
                  "override a plant parameter of one history only: degraded:ID:key=value or "
                  "healthy:ID:key=value, from flight F on with ID@F (repeatable)");
  // Seed 001's helicopter campaign (campaign/heli_campaign.hpp): its own plant and settings
  // (config/heli_campaign.yaml, the built-in copy or --settings FILE); as for the EHSA's, an
  // option below overrides its key only when given, through a staging copy whose values start
  // at the built-in file's (so --help shows them).
  using HC = ehsa::campaign::HeliCampaignConfig;
  HC heli;
  try {
    heli = ehsa::campaign::load_heli_campaign_settings("");
  } catch (const ehsa::sim::ConfigError& e) {
    std::fprintf(stderr, "ehsa-campaign: error: %s\n", e.what());
    return 2;
  }
  heli.jobs = cli.jobs;
  std::vector<std::function<void(HC&)>> heli_given;
  const auto heli_override = [&heli_given](CLI::Option* opt, std::function<void(HC&)> copy) {
    heli_given.push_back([opt, copy](HC& c) {
      if (opt->count() > 0) copy(c);
    });
  };
  std::string heli_out = "heli-campaign-out";
  std::string heli_config_path;
  std::string heli_settings_path;
  std::vector<std::string> heli_params;
  std::vector<std::string> heli_settings_set;
  auto* heli_cmd = app.add_subcommand(
      "heli", "seed 001's helicopter campaign: HP filter clogging, solutions 01 (F_fo1) and 02 (F_fo2)");
  heli_cmd->add_option("--settings", heli_settings_path,
                       "campaign settings (YAML); default: the built-in config/heli_campaign.yaml");
  heli_cmd->add_option("--setting", heli_settings_set,
                       "override one key of the settings file, key=value, e.g. windows.window_s=4 (repeatable)");
  heli_override(heli_cmd->add_option("--histories", heli.degraded_histories, "degraded histories")
                    ->check(CLI::Range(0, 1000)),
                [&](HC& c) { c.degraded_histories = heli.degraded_histories; });
  heli_override(heli_cmd->add_option("--healthy", heli.healthy_histories, "healthy histories")
                    ->check(CLI::Range(0, 1000)),
                [&](HC& c) { c.healthy_histories = heli.healthy_histories; });
  heli_override(heli_cmd->add_option("--seed", heli.seed, "campaign seed"), [&](HC& c) { c.seed = heli.seed; });
  heli_cmd->add_option("--jobs", heli.jobs, "worker threads (results do not depend on it)")
      ->check(CLI::Range(1, 64));
  heli_cmd->add_option("--out", heli_out, "output directory");
  heli_override(heli_cmd->add_option("--acceleration", heli.acceleration, "wear multiplier of the accelerated histories"),
                [&](HC& c) { c.acceleration = heli.acceleration; });
  heli_override(heli_cmd->add_option("--accelerated-every", heli.accelerated_every,
                                     "every n-th degraded history is accelerated (0: none)"),
                [&](HC& c) { c.accelerated_every = heli.accelerated_every; });
  heli_override(heli_cmd->add_option("--healthy-fh", heli.healthy_fh, "length of a healthy history (FH)"),
                [&](HC& c) { c.healthy_fh = heli.healthy_fh; });
  heli_override(heli_cmd->add_option("--window", heli.window_s, "feature window per flight (s)"),
                [&](HC& c) { c.window_s = heli.window_s; });
  heli_override(heli_cmd->add_option("--baseline", heli.baseline_windows, "detector baseline windows"),
                [&](HC& c) { c.baseline_windows = heli.baseline_windows; });
  heli_override(heli_cmd->add_option("--broadband", heli.broadband_scale,
                                     "factor on the broadband airframe motion in the windows"),
                [&](HC& c) { c.broadband_scale = heli.broadband_scale; });
  heli_override(heli_cmd->add_option("--particles", heli.particles, "particles per chain"),
                [&](HC& c) { c.particles = heli.particles; });
  heli_override(heli_cmd->add_flag("--turbulent-correction,!--no-turbulent-correction", heli.turbulent_correction,
                                   "remove the clean element's turbulent drop from the features"),
                [&](HC& c) { c.turbulent_correction = heli.turbulent_correction; });
  heli_override(heli_cmd->add_flag("--fluid-laws,!--no-fluid-laws", heli.fluid_laws,
                                   "refer the features to 40 C with the fluid's Walther law and density"),
                [&](HC& c) { c.fluid_laws = heli.fluid_laws; });
  std::string heli_growth = "clogging";
  heli_override(heli_cmd->add_option("--growth", heli_growth,
                                     "filter model: clogging (the clogging ratio through h(c)) or exponential "
                                     "(the indicator's growth)")
                    ->check(CLI::IsMember({"clogging", "exponential"})),
                [&](HC& c) {
                  c.growth_form = heli_growth == "clogging" ? ehsa::prognosis::GrowthForm::kClogging
                                                            : ehsa::prognosis::GrowthForm::kExponential;
                });
  heli_override(heli_cmd->add_option("--detector-floor", heli.detector_min_relative_sd,
                                     "the detectors' repeatability floor, relative sd, solutions 01 and 02"),
                [&](HC& c) { c.detector_min_relative_sd = heli.detector_min_relative_sd; });
  bool heli_select = false;
  ehsa::campaign::HeliSelectionConfig heli_selection;
  heli_cmd->add_flag("--select", heli_select,
                     "rank the HP-filter feature candidates on the plant (campaign/heli_selection.hpp) instead of "
                     "running histories: writes ranking.md and selection_points.csv");
  heli_cmd->add_option("--select-runs", heli_selection.runs, "plant runs per clogging level and temperature (default 2)")
      ->check(CLI::Range(1, 100));
  bool heli_plots = true;
  heli_cmd->add_flag("!--no-plots", heli_plots, "skip the PNG plots");
  heli_cmd->add_option("--config", heli_config_path,
                       "plant parameter file (YAML); default: the built-in config/heli_reference.yaml");
  heli_cmd->add_option("--param", heli_params, "override one plant parameter, key=value (repeatable)");
  const auto load_params = [&] {
    ehsa::plant::EhsaParams p = config_path.empty() ? ehsa::sim::load_builtin_params()
                                                    : ehsa::sim::load_params_file(config_path);
    ehsa::sim::apply_param_overrides(p, params_set);
    return p;
  };
  // The files, then the options that were given.
  ehsa::campaign::SelectionConfig sc;
  const auto load_settings = [&] {
    ehsa::campaign::CampaignConfig c = ehsa::campaign::load_campaign_config(settings_files, &sc);
    for (const auto& s : settings_set) ehsa::campaign::apply_setting(c, sc, s);
    for (const auto& apply : given) apply(c, sc);
    // The options' values under the files' rules.
    ehsa::campaign::check_settings(c, sc, "command line");
    c.jobs = cli.jobs;
    c.measurement_sd_relative = cli.measurement_sd_relative;
    sc.jobs = cli_sel.jobs;
    return c;
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    // The PNG plots of an output directory by one of the plot scripts.
    const auto plot = [](const std::string& script, const std::string& dir) {
      // Debian's interpreter first: its python3-matplotlib is what .ci/install-deps installs.
      const std::string py = ::access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
      const std::string cmd = py + " '" + script + "' '" + dir + "' > /dev/null 2>&1";
      if (std::system(cmd.c_str()) != 0)
        std::fprintf(stderr, "ehsa-campaign: plots skipped (python3 with matplotlib needed: %s)\n", script.c_str());
      else
        std::printf("\nplots: %s/*.png\n", dir.c_str());
    };
    // summary.json, CSVs, the table and the plots of a whole campaign's result (a run, or
    // the merge of its shards): the same bytes either way.
    const auto publish = [&](const ehsa::campaign::CampaignResult& r,
                             const ehsa::campaign::CampaignConfig& cc, double wall) -> int {
      std::error_code ec;
      std::filesystem::create_directories(out_dir, ec);
      std::vector<std::string> files;
      try {
        files = ehsa::campaign::write_campaign(r, cc, out_dir);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "ehsa-campaign: error: %s\n", e.what());
        return 4;
      }
      int flights = 0;
      for (const auto& h : r.histories) flights += static_cast<int>(h.flights.size());
      std::printf("ehsa-campaign: %zu histories, %d flights, %.1f s wall (%d jobs), "
                  "%.1f ms per flight BIT, %ld plant samples\n",
                  r.histories.size(), flights, wall, cc.jobs,
                  flights > 0 ? 1e3 * wall * cc.jobs / flights : 0.0, r.plant_samples);
      // The mapped threshold is what EngineConfig::failure gets: in indicator units (the
      // temperature-compensated fault indicator, dimensionless) as map_failure_to_feature()
      // produces it; the healthy mean and sd are of the feature itself (m/Pa).
      char units[96] = "feature units, m/Pa";
      if (r.threshold.threshold.units == ehsa::engine::ThresholdUnits::kIndicator)
        std::snprintf(units, sizeof units, "fault indicator, temperature-compensated, p = %.3g",
                      r.threshold.temperature_exponent);
      std::printf("failure threshold (%s): mean %.4g sd %.3g [%.4g, %.4g]; "
                  "healthy feature (m/Pa) mean %.4g sd %.3g\n\n",
                  units, r.threshold.threshold.mean, r.threshold.threshold.sd,
                  r.threshold.threshold.lower, r.threshold.threshold.upper,
                  r.threshold.healthy_mean, r.threshold.healthy_sd);
      std::printf("%s", ehsa::campaign::results_markdown(r, cc).c_str());
      if (plots) plot(EHSA_PLOT_SCRIPT, out_dir);
      std::printf("results: %s/summary.json\n", out_dir.c_str());
      if (r.aggregate.failed_histories > 0) {
        std::fflush(stdout);
        for (const auto& h : r.histories) {
          if (h.failed) {
            std::fprintf(stderr, "ehsa-campaign: error: %s history %d: %s\n",
                         h.history.degraded ? "degraded" : "healthy", h.history.id,
                         h.failure_message.c_str());
          }
        }
        std::fprintf(stderr,
                     "ehsa-campaign: error: %d of %zu histories stopped by a solver error; the "
                     "others ran to the end (%s/summary.json)\n",
                     r.aggregate.failed_histories, r.histories.size(), out_dir.c_str());
        return 3;
      }
      return 0;
    };
    if (*heli_cmd) {
      ehsa::plant::HeliParams p = heli_config_path.empty() ? ehsa::sim::load_builtin_heli_params()
                                                           : ehsa::sim::load_heli_params_file(heli_config_path);
      for (const auto& a : heli_params) ehsa::sim::apply_heli_param_override(p, a);
      // The file, its --setting keys, then the options that were given, under the file's rules.
      {
        HC loaded = ehsa::campaign::load_heli_campaign_settings(heli_settings_path);
        for (const auto& a : heli_settings_set) ehsa::campaign::apply_heli_campaign_setting(loaded, a, "--setting");
        for (const auto& apply : heli_given) apply(loaded);
        ehsa::campaign::check_heli_campaign_settings(loaded, "command line");
        loaded.jobs = heli.jobs;
        heli = loaded;
      }
      if (heli_select) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = ehsa::campaign::run_heli_selection(p, heli, heli_selection);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::string table = ehsa::campaign::heli_ranking_markdown(r);
        try {
          std::filesystem::create_directories(heli_out);
          std::ofstream md(heli_out + "/ranking.md");
          md << table;
          std::ofstream csv(heli_out + "/selection_points.csv");
          csv << "clogging,oil_temp_k,confounder,run,window";
          for (const auto& n : r.names) csv << "," << n;
          csv << "\n";
          csv.precision(9);
          for (const auto& pt : r.points) {
            csv << pt.clogging << "," << pt.oil_temp_k << "," << pt.confounder << "," << pt.run << "," << pt.window;
            for (double v : pt.values) csv << "," << v;
            csv << "\n";
          }
          if (!md || !csv) throw std::runtime_error("cannot write " + heli_out + "/ranking.md or selection_points.csv");
        } catch (const std::exception& e) {
          std::fprintf(stderr, "ehsa-campaign: error: %s\n", e.what());
          return 4;
        }
        std::printf("ehsa-campaign heli --select: %zu points, %.1f s wall (%d jobs)\n\n%s\nresults: %s/ranking.md\n",
                    r.points.size(), wall, heli.jobs, table.c_str(), heli_out.c_str());
        return 0;
      }
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = ehsa::campaign::run_heli_campaign(p, heli);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      try {
        (void)ehsa::campaign::write_heli_campaign(r, heli, heli_out, wall);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "ehsa-campaign: error: %s\n", e.what());
        return 4;
      }
      int flights = 0, relief = 0;
      for (const auto& h : r.histories) {
        flights += static_cast<int>(h.flights.size());
        relief += h.relief_windows;
      }
      std::printf("ehsa-campaign heli: %zu histories, %d flights, %.1f s wall (%d jobs); plant check: %d windows "
                  "with HS01's relief valve open\n",
                  r.histories.size(), flights, wall, heli.jobs, relief);
      for (int s = 0; s < ehsa::campaign::kHeliSolutions; ++s) {
        const auto k = static_cast<std::size_t>(s);
        std::printf("%s: turbulent coefficient %.4g Pa s^2/m^6 (data sheet); threshold %.4g Pa s/m^3 [%.4g, %.4g]; "
                    "F/F0 - 1 = %.3g c / (1 - c)^%.3g\n",
                    ehsa::campaign::heli_solution_name(s), r.calibration.turbulent_coef[k], r.calibration.threshold[k],
                    r.calibration.threshold_lower[k], r.calibration.threshold_upper[k], r.calibration.kappa[k],
                    r.calibration.exponent[k]);
      }
      std::printf("\n%s\n", ehsa::campaign::heli_results_markdown(r, heli).c_str());
      if (heli_plots) plot(EHSA_HELI_PLOT_SCRIPT, heli_out);
      std::printf("results: %s/summary.json\n", heli_out.c_str());
      int failed = 0;
      for (const auto& h : r.histories) {
        if (!h.failed) continue;
        ++failed;
        std::fprintf(stderr, "ehsa-campaign: error: %s history %d: %s\n", h.degraded ? "degraded" : "healthy", h.id,
                     h.failure_message.c_str());
      }
      return failed > 0 ? 3 : 0;
    }
    if (*run) {
      const auto params = load_params();
      ehsa::campaign::CampaignConfig cc = load_settings();
      for (const auto& h : history_params)
        cc.history_overrides.push_back(ehsa::campaign::parse_history_override(h));
      ehsa::campaign::ShardSpec shard;
      if (!shard_text.empty()) {
        shard = ehsa::campaign::parse_shard(shard_text);
        cc.shard_index = shard.index;
        cc.shard_count = shard.count;
      }
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = ehsa::campaign::run_campaign(params, cc);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (shard_text.empty()) return publish(r, cc, wall);
      std::error_code ec;
      std::filesystem::create_directories(out_dir, ec);
      const std::string path = out_dir + "/" + ehsa::campaign::shard_file_name(shard);
      try {
        ehsa::campaign::write_shard(r, cc, path);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "ehsa-campaign: error: %s\n", e.what());
        return 4;
      }
      std::printf("ehsa-campaign: shard %d of %d, %.1f s wall (%d jobs): %s\n", shard.index + 1,
                  shard.count, wall, cc.jobs, path.c_str());
      return 0;
    }
    if (*merge) {
      const auto params = load_params();
      const ehsa::campaign::CampaignConfig cc = load_settings();
      ehsa::campaign::CampaignResult r;
      try {
        r = ehsa::campaign::merge_shards(shard_files, cc);
      } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "ehsa-campaign: error: %s\n", e.what());
        return 2;
      }
      (void)params;  // the shards ran the plant; --config/--param only keep the syntax the same
      return publish(r, cc, 0.0);
    }
    if (*sel) {
      const auto params = load_params();
      const ehsa::campaign::CampaignConfig c = load_settings();
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = ehsa::campaign::run_selection(params, c.bit, c.engine.front, c.failure,
                                                   c.life.environment, sc);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%-12s %-9s %-11s", "k1_m3_s_pa", "oil_C", "supply_MPa");
      for (const auto& n : ehsa::campaign::candidate_names()) std::printf(" %17s", n.c_str());
      std::printf("\n");
      for (const auto& p : r.points) {
        std::printf("%-12.4g %-9.2f %-11.4f", p.k1_m3_s_pa, p.oil_temp_k - 273.15,
                    p.supply_pa * 1e-6);
        for (double v : p.features.values) std::printf(" %17.6g", v);
        std::printf("\n");
      }
      std::printf("\nfeature ranking (%d levels x %d repeats, %.1f s wall):\n%s", sc.levels,
                  sc.repeats, wall, ehsa::campaign::format_ranking(r.ranking).c_str());
    }
  } catch (const ehsa::sim::ConfigError& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "ehsa-campaign: error: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {  // a campaign setting the engine or runner refuses
    std::fflush(stdout);
    std::fprintf(stderr, "ehsa-campaign: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "ehsa-campaign: error: %s\n", e.what());
    return 3;
  }
  return 0;
}
