// ehsa-campaign: seed 000 end to end on the plant.
//   ehsa-campaign select-features [--levels N] [--repeats M] [--seed S] [--jobs J]
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>

#include "ehsa/campaign/selection.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/params_config.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ehsa-campaign: leakage BIT, feature selection and life-history campaigns"};
  app.require_subcommand(1);
  ehsa::campaign::SelectionConfig sc;
  auto* sel = app.add_subcommand("select-features",
                                 "sweep leakage over the environment and rank BIT features");
  sel->add_option("--levels", sc.levels, "leakage levels, log-spaced healthy..failure")
      ->check(CLI::Range(3, 50));
  sel->add_option("--repeats", sc.repeats, "environment draws per level")->check(CLI::Range(2, 100));
  sel->add_option("--seed", sc.seed, "seed");
  sel->add_option("--jobs", sc.jobs, "worker threads")->check(CLI::Range(1, 64));
  ehsa::campaign::BitConfig bit;
  sel->add_option("--dp-levels", bit.dp_levels_pa, "BIT pressure levels (Pa), in order")
      ->delimiter(',');
  sel->add_option("--level-s", bit.level_s, "time per pressure level (s)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*sel) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto params = ehsa::sim::load_builtin_params();
      const auto r = ehsa::campaign::run_selection(params, bit, sc);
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
    std::fprintf(stderr, "ehsa-campaign: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ehsa-campaign: %s\n", e.what());
    return 3;
  }
  return 0;
}
