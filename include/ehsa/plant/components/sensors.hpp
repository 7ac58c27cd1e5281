#pragma once
// Sensor models (seed 000 section 2.1 and 3): LVDT demodulation low-pass (2nd order), additive
// seeded noise and ADC quantisation with a validity flag when the value leaves the ADC range.
#include "ehsa/core/rng.hpp"
#include "ehsa/plant/components/component_params.hpp"

namespace ehsa::plant {

// Continuous 2nd-order low-pass w^2 / (s^2 + 2 z w s + w^2) discretised exactly (matrix
// exponential) for an input held at the mean of its values at the two ends of each sample
// (trapezoidal hold: second-order accurate for the smooth rod/spool motion).
class SecondOrderLowPass {
 public:
  void configure(double bandwidth_hz, double damping, double dt_s);
  void reset(double y) { y_ = y; ydot_ = 0.0; }
  double update(double input);  // returns the output at the end of the sample
  double value() const { return y_; }

 private:
  double a_[2][2] = {{1.0, 0.0}, {0.0, 1.0}};
  double b_[2] = {0.0, 0.0};
  double y_ = 0.0, ydot_ = 0.0;
};

struct AdcReading {
  double value;
  bool in_range;
};
// Adds N(0, noise_sd) from rng, then quantises to adc_bits over [range_min, range_max]. Out of
// range: the reading saturates at the range end and in_range is false (a sensor fact, the
// parameter is never changed).
AdcReading read_channel(const ChannelParams& c, double true_value, ehsa::core::Rng& rng);

}  // namespace ehsa::plant
