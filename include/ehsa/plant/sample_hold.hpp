#pragma once
// First-order hold of the quantities a sampled plant's discrete parts hand to its ODE (the
// controller's current command, a gust force drawn once per sample): across each sample window
// [t0, t0 + dt] the value ramps from the previous sample's target to this sample's, so no
// derivative the BDF history sees jumps at the sample instants and CVODE needs no restart
// there. SampledPlant owns the bank, rolls it at every sample instant and hands it to the model.
#include <array>
#include <cstddef>

namespace ehsa::plant {

// The sample being integrated.
struct SampleWindow {
  double t0_s = 0.0;  ///< start of the sample (s)
  double dt_s = 1.0e-3;  ///< sample period (s)
  // Position of t in the window, clamped to [0, 1].
  double fraction(double t) const {
    double s = (t - t0_s) / dt_s;
    return s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
  }
};

// One held quantity: `prev` at the window's start, `cur` at its end.
struct HeldValue {
  double prev = 0.0;
  double cur = 0.0;
  double at(double fraction) const { return prev + (cur - prev) * fraction; }
  void next(double target) {  // at a sample instant: the old end is the new start
    prev = cur;
    cur = target;
  }
};

// K held quantities over one window.
template <int K>
struct HeldInputs {
  SampleWindow window;
  std::array<HeldValue, K> value{};
  double at(int j, double t) const { return value[static_cast<std::size_t>(j)].at(window.fraction(t)); }
};

}  // namespace ehsa::plant
