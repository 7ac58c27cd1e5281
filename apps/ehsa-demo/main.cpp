// ehsa-demo: the PHM core alone on a synthetic degradation history (no plant): one feature per
// flight, a healthy baseline, then an exponentially growing fault. Prints detection and RUL per
// feature and a Saxena-metrics summary. Deterministic: same arguments, same output.
//
//   ehsa-demo [seed] [growth_per_h]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/eval/prognostic_metrics.hpp"
#include "ehsa/eval/synthetic_history.hpp"

namespace {

bool parse_u64(const char* s, std::uint64_t& out) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s, &end, 10);
  if (end == s || *end != '\0') return false;
  out = v;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = 1;
  ehsa::eval::SyntheticHistoryConfig hc;
  if (argc > 3 || (argc > 1 && !parse_u64(argv[1], seed))) {
    std::fprintf(stderr, "usage: ehsa-demo [seed] [growth_per_h]\n");
    return 2;
  }
  if (argc > 2) {
    char* end = nullptr;
    hc.growth_per_h = std::strtod(argv[2], &end);
    if (end == argv[2] || *end != '\0' || !(hc.growth_per_h > 0.0) || hc.growth_per_h > 1.0) {
      std::fprintf(stderr, "ehsa-demo: growth_per_h '%s' must be in (0, 1] 1/h\n", argv[2]);
      return 2;
    }
  }
  hc.seed = seed;
  const auto history = ehsa::eval::make_synthetic_history(hc);
  const double eol_h = ehsa::eval::synthetic_eol_h(hc);

  auto engine = std::make_unique<ehsa::engine::PhmEngine>();
  const ehsa::core::Status s = engine->init(ehsa::eval::synthetic_engine_config(seed, hc.healthy_feature));
  if (s != ehsa::core::Status::kOk) {
    std::fprintf(stderr, "ehsa-demo: engine init failed: %s\n", ehsa::core::to_string(s));
    return 1;
  }
  std::printf("ehsa-demo: synthetic history, seed %llu, growth %.4g 1/h, true EoL %.1f h\n",
              static_cast<unsigned long long>(seed), hc.growth_per_h, eol_h);
  std::printf("%8s %12s %6s %5s %8s %9s %9s %9s %9s %9s\n", "usage_h", "feature", "conf",
              "alarm", "fault", "rul_med_h", "rul_lo_h", "rul_hi_h", "beyond", "true_rul");
  std::vector<ehsa::eval::RulPrediction> predictions;
  ehsa::engine::HealthReport r;
  for (const auto& p : history) {
    (void)engine->step_feature(p.usage_h, p.feature, r);
    while (r.status & ehsa::engine::kHealthPredictionPending) (void)engine->continue_prediction(r);
    std::printf("%8.1f %12.5g %6.3f %5s", p.usage_h, r.chains[0].feature, r.chains[0].confidence,
                r.chains[0].alarm ? "YES" : "no");
    if (r.chains[0].rul_valid) {
      std::printf(" %8.4f %9.1f %9.1f %9.1f %9.3f %9.1f\n", r.chains[0].fault_mean, r.chains[0].rul_median_h,
                  r.chains[0].rul_lower_h, r.chains[0].rul_upper_h, r.chains[0].rul_beyond_horizon, eol_h - p.usage_h);
      if (std::isfinite(r.chains[0].rul_median_h))
        predictions.push_back(ehsa::eval::RulPrediction::point(p.usage_h, r.chains[0].rul_median_h));
    } else {
      std::printf(" %8s %9s %9s %9s %9s %9.1f\n", "-", "-", "-", "-", "-", eol_h - p.usage_h);
    }
  }
  std::printf("\nsummary: detection at %.1f h (true EoL %.1f h)\n", r.chains[0].alarm_usage_h, eol_h);
  if (predictions.size() >= 2) {
    const auto al = ehsa::eval::alpha_lambda(predictions, eol_h, 0.2, 0.5, 0.5);
    const auto ra = ehsa::eval::relative_accuracy_at_lambda(predictions, eol_h, 0.5);
    const double cra = ehsa::eval::cumulative_relative_accuracy(predictions, eol_h, 0.5);
    const auto ph = ehsa::eval::prognostic_horizon(predictions, eol_h, 0.1, 0.5,
                                                   ehsa::eval::HorizonBand::kConstant,
                                                   ehsa::eval::HorizonRule::kFirstEntry);
    std::printf("alpha-lambda (alpha 0.2, lambda 0.5, median): %s; RA(0.5) %.3f; CRA %.3f; "
                "PH (alpha 0.1, constant band, first entry) %.1f h\n",
                al.passed ? "pass" : "FAIL", ra.ra, cra, ph.found ? ph.horizon : 0.0);
  }
  return 0;
}
