// The ziggurat draws are standard normal: distribution-free checks against the closed-form
// cdf, with significance levels stated per check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ehsa/core/rng.hpp"
#include "ehsa/prognosis/ziggurat.hpp"

namespace ehsa::prognosis {
namespace {

double phi_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

TEST(ZigguratTest, LiteralTableMatchesTheRecursion) {
  // Recomputed with this platform's libm: within 4 ulp of the literals (a libm differing in
  // the last bit of exp or log moves an entry by an ulp or two, amplified mildly by the
  // recursion).
  const ZigguratTable& t = kZigguratTable;
  constexpr int c = ZigguratTable::kLayers;
  double x[c + 1];
  double f = std::exp(-0.5 * ZigguratTable::kR * ZigguratTable::kR);
  x[0] = ZigguratTable::kV / f;
  x[1] = ZigguratTable::kR;
  x[c] = 0.0;
  for (int i = 2; i < c; ++i) {
    x[i] = std::sqrt(-2.0 * std::log(ZigguratTable::kV / x[i - 1] + f));
    f = std::exp(-0.5 * x[i] * x[i]);
  }
  for (int i = 0; i <= c; ++i) EXPECT_NEAR(t.x[i], x[i], 4.0 * 0x1.0p-52 * x[i]) << i;
  for (int i = 0; i < c; ++i)
    EXPECT_NEAR(t.ratio[i], x[i + 1] / x[i], 8.0 * 0x1.0p-52 * (x[i + 1] / x[i])) << i;
}

TEST(ZigguratTest, TableClosesAtZeroAndLayersHaveEqualArea) {
  const ZigguratTable& t = kZigguratTable;
  // Layer i (1..127) has area x_i (f(x_{i+1}) - f(x_i)) = V; the recursion makes it so up to
  // rounding; the top layer's area closes the construction within 1e-8 relative: R and V
  // are published to 13 digits and 126 steps of the recursion amplify that (1.2e-9 seen). A
  // 1e-8 relative error in one layer's 1/128 share of the mass is far below what any
  // statistical check of the draws could see.
  auto f = [](double x) { return std::exp(-0.5 * x * x); };
  for (int i = 1; i < ZigguratTable::kLayers - 1; ++i)
    EXPECT_NEAR(t.x[i] * (f(t.x[i + 1]) - f(t.x[i])), ZigguratTable::kV, 1e-12) << i;
  EXPECT_NEAR(t.x[127] * (1.0 - f(t.x[127])), ZigguratTable::kV, 1e-8 * ZigguratTable::kV);
}

TEST(ZigguratTest, DrawsPassKolmogorovSmirnovAgainstTheNormalCdf) {
  // n = 10^6; the KS critical value at significance 1e-6 is sqrt(ln(2 / 1e-6) / (2 n)) =
  // 2.7e-3. A polar-method-quality generator sits near 1e-3.
  const std::size_t n = 1000000;
  core::Rng rng(2024);
  std::vector<double> z(n);
  for (double& v : z) v = ziggurat_normal(rng);
  std::sort(z.begin(), z.end());
  double d = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double f = phi_cdf(z[i]);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  EXPECT_LT(d, 2.7e-3);
}

TEST(ZigguratTest, MomentsAndTailsMatchTheStandardNormal) {
  // n = 4e6. Standard errors: mean 1 / sqrt(n) = 5e-4, variance sqrt(2 / n) = 7.1e-4, fourth
  // moment sqrt(96 / n) = 4.9e-3; tail counts are Poisson. Bounds are 5 standard errors.
  const std::size_t n = 4000000;
  core::Rng rng(77);
  double s1 = 0.0, s2 = 0.0, s4 = 0.0;
  std::size_t beyond_r = 0, beyond_4 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = ziggurat_normal(rng);
    s1 += v;
    s2 += v * v;
    s4 += v * v * v * v;
    if (std::fabs(v) > ZigguratTable::kR) ++beyond_r;  // exercises the tail branch
    if (std::fabs(v) > 4.0) ++beyond_4;
  }
  const double nd = static_cast<double>(n);
  EXPECT_NEAR(s1 / nd, 0.0, 5.0 * 5e-4);
  EXPECT_NEAR(s2 / nd, 1.0, 5.0 * 7.1e-4);
  EXPECT_NEAR(s4 / nd, 3.0, 5.0 * 4.9e-3);
  const double expect_r = nd * 2.0 * (1.0 - phi_cdf(ZigguratTable::kR));
  const double expect_4 = nd * 2.0 * (1.0 - phi_cdf(4.0));
  EXPECT_NEAR(static_cast<double>(beyond_r), expect_r, 5.0 * std::sqrt(expect_r));
  EXPECT_NEAR(static_cast<double>(beyond_4), expect_4, 5.0 * std::sqrt(expect_4));
}

TEST(ZigguratTest, SameSeedGivesTheSameDraws) {
  core::Rng a(5), b(5);
  for (int i = 0; i < 10000; ++i) ASSERT_EQ(ziggurat_normal(a), ziggurat_normal(b));
}

}  // namespace
}  // namespace ehsa::prognosis
