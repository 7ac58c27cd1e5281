#pragma once
// Small helpers the EHSA plant tests share.
#include <vector>

#include "ehsa/plant/ehsa/params.hpp"

namespace ehsa::plant::test {

// The reference parameters with the valve's null bias and its temperature and supply shifts
// removed, so a test's figures are about the hydraulic null.
inline EhsaParams quiet_params() {
  EhsaParams p;
  p.servovalve.null_bias_a = 0.0;
  p.servovalve.null_shift_a_per_k = 0.0;
  p.servovalve.null_shift_a_per_pa = 0.0;
  return p;
}

inline double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

}  // namespace ehsa::plant::test
