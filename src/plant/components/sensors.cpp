#include "ehsa/plant/components/sensors.hpp"

#include <cmath>
#include <cstdint>

namespace ehsa::plant {

void SecondOrderLowPass::configure(double bandwidth_hz, double damping, double dt_s) {
  // State (y, y'): A = [[0, 1], [-w^2, -2 z w]], B = [0, w^2]. Exact discretisation by the
  // matrix exponential (scaling and squaring of a 12-term Taylor series: 2x2, done once).
  const double w = 2.0 * 3.14159265358979323846 * bandwidth_hz;
  const double a[2][2] = {{0.0, 1.0}, {-w * w, -2.0 * damping * w}};
  // Augmented 3x3 [[A, B], [0, 0]] so exp gives both A_d and B_d = int exp(A s) ds B.
  double m[3][3] = {{a[0][0], a[0][1], 0.0}, {a[1][0], a[1][1], w * w}, {0.0, 0.0, 0.0}};
  int squarings = 0;
  double norm = std::fabs(m[1][0]) * dt_s + std::fabs(m[1][1]) * dt_s + w * w * dt_s;
  while (norm > 0.5) {
    norm *= 0.5;
    ++squarings;
  }
  const double h = dt_s / std::ldexp(1.0, squarings);
  double e[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double term[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int k = 1; k <= 12; ++k) {
    double next[3][3] = {};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int l = 0; l < 3; ++l) next[i][j] += term[i][l] * m[l][j] * h / k;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        term[i][j] = next[i][j];
        e[i][j] += next[i][j];
      }
  }
  for (int s = 0; s < squarings; ++s) {
    double sq[3][3] = {};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int l = 0; l < 3; ++l) sq[i][j] += e[i][l] * e[l][j];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) e[i][j] = sq[i][j];
  }
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) a_[i][j] = e[i][j];
    b_[i] = e[i][2];
  }
}

double SecondOrderLowPass::update(double input) {
  const double y = a_[0][0] * y_ + a_[0][1] * ydot_ + b_[0] * input;
  const double yd = a_[1][0] * y_ + a_[1][1] * ydot_ + b_[1] * input;
  y_ = y;
  ydot_ = yd;
  return y_;
}

AdcReading read_channel(const ChannelParams& c, double true_value, ehsa::core::Rng& rng) {
  const double noisy = true_value + c.noise_sd * rng.normal();
  // 2^bits exactly, as ldexp gives it; the shift avoids two libm calls per channel and sample.
  const double levels = c.adc_bits >= 0 && c.adc_bits < 63
                            ? static_cast<double>(std::uint64_t{1} << c.adc_bits)
                            : std::ldexp(1.0, c.adc_bits);
  const double lsb = (c.range_max - c.range_min) / levels;
  double code = std::floor((noisy - c.range_min) / lsb + 0.5);
  bool in_range = true;
  if (code < 0.0) {
    code = 0.0;
    in_range = false;
  } else if (code > levels - 1.0) {
    code = levels - 1.0;
    in_range = false;
  }
  return AdcReading{c.range_min + code * lsb, in_range};
}

}  // namespace ehsa::plant
