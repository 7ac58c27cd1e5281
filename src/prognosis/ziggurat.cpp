#include "ehsa/prognosis/ziggurat.hpp"

namespace ehsa::prognosis {
namespace {

ZigguratTable make_table() noexcept {
  ZigguratTable t{};
  constexpr int c = ZigguratTable::kLayers;
  double f = std::exp(-0.5 * ZigguratTable::kR * ZigguratTable::kR);
  t.x[0] = ZigguratTable::kV / f;
  t.x[1] = ZigguratTable::kR;
  t.x[c] = 0.0;
  for (int i = 2; i < c; ++i) {
    t.x[i] = std::sqrt(-2.0 * std::log(ZigguratTable::kV / t.x[i - 1] + f));
    f = std::exp(-0.5 * t.x[i] * t.x[i]);
  }
  for (int i = 0; i < c; ++i) t.ratio[i] = t.x[i + 1] / t.x[i];
  return t;
}

}  // namespace

const ZigguratTable kZigguratTable = make_table();

namespace detail {

double ziggurat_slow_path(core::Rng& rng, int layer, double u) noexcept {
  const ZigguratTable& t = kZigguratTable;
  // Bounded retries: each full try is accepted with probability >= 0.988, so 64 failures in
  // a row have probability below 1e-120; the loop cannot run unbounded.
  for (int attempt = 0; attempt < 64; ++attempt) {
    if (layer == 0) {
      // Tail beyond R (Marsaglia 1964): x = -ln(U1) / R, accept when -2 ln(U2) > x^2.
      for (int tail = 0; tail < 64; ++tail) {
        const double x = std::log(rng.uniform_open()) / ZigguratTable::kR;
        const double y = std::log(rng.uniform_open());
        if (-2.0 * y >= x * x) return u < 0.0 ? x - ZigguratTable::kR : ZigguratTable::kR - x;
      }
      return u < 0.0 ? -ZigguratTable::kR : ZigguratTable::kR;
    }
    // Wedge of layer i: accept x = u x_i when a uniform height in [f(x_i), f(x_{i+1})] falls
    // under f(x); f0, f1 are those bounds divided by f(x).
    const double x = u * t.x[layer];
    const double f0 = std::exp(-0.5 * (t.x[layer] * t.x[layer] - x * x));
    const double f1 = std::exp(-0.5 * (t.x[layer + 1] * t.x[layer + 1] - x * x));
    if (f1 + rng.uniform() * (f0 - f1) < 1.0) return x;
    // Rejected: a fresh draw, fast path first.
    const std::uint64_t bits = rng.next_u64();
    u = static_cast<double>(bits >> 11) * 0x1.0p-52 - 1.0;
    layer = static_cast<int>(bits & 0x7F);
    if (std::fabs(u) < t.ratio[layer]) return u * t.x[layer];
  }
  return 0.0;
}

}  // namespace detail
}  // namespace ehsa::prognosis
