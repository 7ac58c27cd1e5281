#pragma once
// Standard normal draws by the ziggurat method (Marsaglia & Tsang 2000, 128 layers, in the
// form of Doornik 2005, "An improved ziggurat method to generate normal random samples", which
// takes the layer index and the abscissa from independent bits). Exact (not an approximation):
// about 98.8 % of draws cost one 64-bit draw, a table read, a multiply and a compare, against
// a logarithm and a square root per pair for the polar method. Used in the particle filter's
// inner loops; the bits come from ehsa::core::Rng only, so results stay seed-deterministic.
#include <cmath>
#include <cstdint>

#include "ehsa/core/rng.hpp"

namespace ehsa::prognosis {

struct ZigguratTable {
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;           // start of the tail
  static constexpr double kV = 9.91256303526217e-3;      // area of each layer
  double x[kLayers + 1];  // layer edges, x[0] = V / f(R) (base strip), x[1] = R, x[128] = 0
  double ratio[kLayers];  // x[i + 1] / x[i]: below it a point is inside the curve for sure
};

// Literal table (src/prognosis/ziggurat.cpp), constant-initialised.
extern const ZigguratTable kZigguratTable;

namespace detail {
double ziggurat_slow_path(core::Rng& rng, int layer, double u) noexcept;
}  // namespace detail

inline double ziggurat_normal(core::Rng& rng) noexcept {
  const std::uint64_t bits = rng.next_u64();
  // Top 53 bits: u uniform on [-1, 1); the low 7 bits: the layer (independent of u).
  const double u = static_cast<double>(bits >> 11) * 0x1.0p-52 - 1.0;
  const int layer = static_cast<int>(bits & 0x7F);
  if (std::fabs(u) < kZigguratTable.ratio[layer]) return u * kZigguratTable.x[layer];
  // The out-of-line slow path gets a copy: were the caller's generator passed by reference,
  // its address would escape and its state would live in memory on the fast path too.
  core::Rng spill = rng;
  const double v = detail::ziggurat_slow_path(spill, layer, u);
  rng = spill;
  return v;
}

}  // namespace ehsa::prognosis
