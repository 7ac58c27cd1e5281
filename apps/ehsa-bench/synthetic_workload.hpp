#pragma once
// The synthetic exponential degradation of the particle-filter benchmarks (bench_prognosis.cpp)
// and of the ProgPy head-to-head driver (pf_head_to_head.cpp): truth a = 0.05, x0 = 0.01,
// dt = 0.5, sigma = 0.005, threshold x >= 1 (tests/prognosis/synthetic.hpp has the same
// numbers), and the filter model both run: prior x ~ N(0.01, 0.01), a ~ N(0.02, 0.02),
// process noise 0.002 (x) and 0.0005 (a) per sqrt(time unit).
#include <cstdlib>

#include "ehsa/core/status.hpp"
#include "ehsa/prognosis/growth_model.hpp"

namespace ehsa::bench {

constexpr double kX0 = 0.01, kRate = 0.05, kDt = 0.5, kSigma = 0.005;

inline prognosis::GrowthModel synthetic_model() {
  prognosis::GrowthModelConfig c;
  c.form = prognosis::GrowthForm::kExponential;
  c.x0_mean = kX0;
  c.x0_sd = 0.01;
  c.a0_mean = 0.02;
  c.a0_sd = 0.02;
  c.x_noise_sd_per_sqrt_time = 0.002;
  c.a_noise_sd_per_sqrt_time = 0.0005;
  c.measurement_sd = kSigma;
  prognosis::GrowthModel m;
  if (m.configure(c) != core::Status::kOk) std::abort();  // literals above: cannot happen
  return m;
}

}  // namespace ehsa::bench
