#pragma once
// Synthetic exponential degradation shared by the particle-filter tests and the benchmark
// inputs: truth x_{k+1} = x_k exp(a dt), measurement y = x + N(0, sigma), threshold x >= 1.
#include <cmath>
#include <cstddef>

#include "ehsa/core/rng.hpp"
#include "ehsa/prognosis/growth_model.hpp"

namespace ehsa::prognosis::test {

struct Synthetic {
  double x0 = 0.01;
  double rate = 0.05;   // per unit time
  double dt = 0.5;      // time units per measurement
  double sigma = 0.005; // measurement noise sd
  double threshold = 1.0;

  // Truth at step k (t = k dt).
  double truth(std::size_t k) const { return x0 * std::exp(rate * dt * static_cast<double>(k)); }
  // First step at which the truth reaches the threshold, and its time.
  std::size_t eol_step() const {
    std::size_t k = 0;
    while (truth(k) < threshold) ++k;
    return k;
  }
  double eol_time() const { return static_cast<double>(eol_step()) * dt; }
};

// The filter's model for the synthetic case: started with a wrong rate (a0 = 0.02) and a broad
// prior around it.
inline GrowthModelConfig synthetic_model_config(const Synthetic& s) {
  GrowthModelConfig c;
  c.form = GrowthForm::kExponential;
  c.x0_mean = s.x0;
  c.x0_sd = 0.01;
  c.a0_mean = 0.02;
  c.a0_sd = 0.02;
  c.x_noise_sd_per_sqrt_time = 0.002;
  c.a_noise_sd_per_sqrt_time = 0.0005;
  c.measurement_sd = s.sigma;
  return c;
}

}  // namespace ehsa::prognosis::test
