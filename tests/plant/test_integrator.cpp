// The CVODE wrapper away from the EHSA's 15 states: DenseLu and the compiled kernels at other
// compile-time sizes (bitwise against Eigen and SUNDIALS' own kernels, and against a closed
// form), the sparse-Jacobian interface (CSC pattern, KLU) against the dense path, and
// CVodeReInit against a freshly built integrator.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "ehsa/core/rng.hpp"
#include "ehsa/plant/cvode_kernels.hpp"
#include "ehsa/plant/dense_lu.hpp"
#include "ehsa/plant/ehsa/ehsa_model.hpp"
#include "ehsa/plant/integrator.hpp"

using namespace ehsa::plant;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// ---------------------------------------------------------------------------------------------
// DenseLu at several N: Eigen's PartialPivLU bit for bit up to 16 (Eigen's unblocked limit).

template <int N>
Eigen::Matrix<double, N, N> newton_matrix(ehsa::core::Rng& rng, int draw) {
  Eigen::Matrix<double, N, N> j;
  for (int c = 0; c < N; ++c)
    for (int r = 0; r < N; ++r) {
      const double u = rng.uniform();
      j(r, c) = u < 0.3 ? 0.0 : (rng.uniform() - 0.5) * std::pow(10.0, rng.uniform(-3.0, 9.0));
    }
  if (N > 3 && draw % 3 == 0) j.row(N - 1) = -j.row(1);  // pivot ties in magnitude
  const double gamma = std::pow(10.0, rng.uniform(-6.0, -3.0));
  return Eigen::Matrix<double, N, N>::Identity() - gamma * j;
}

template <int N>
void expect_dense_lu_matches_eigen() {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  ehsa::core::Rng rng(5, static_cast<std::uint64_t>(N));
  for (int draw = 0; draw < 200; ++draw) {
    const Mat m = newton_matrix<N>(rng, draw);
    const Eigen::PartialPivLU<Mat> ref(m);
    DenseLu<N> lu;
    ASSERT_TRUE(lu.factor(m.data()));
    for (int k = 0; k < N * N; ++k)
      ASSERT_TRUE(same_bits(lu.lu()[k], ref.matrixLU().data()[k])) << "N " << N << " draw " << draw << " element " << k;
    for (int rhs = 0; rhs < 3; ++rhs) {
      Vec b;
      for (int i = 0; i < N; ++i) b(i) = (rng.uniform() - 0.5) * std::pow(10.0, rng.uniform(-8.0, 8.0));
      if (rhs == 1) b(0) = 0.0;  // Eigen skips exactly zero entries
      const Vec x_ref = ref.solve(b);
      Vec x;
      lu.solve(b.data(), x.data());
      for (int i = 0; i < N; ++i)
        ASSERT_TRUE(same_bits(x(i), x_ref(i))) << "N " << N << " draw " << draw << " row " << i;
    }
  }
}

TEST(DenseLuTest, MatchesEigenBitForBitAtEverySizeUpToSixteen) {
  expect_dense_lu_matches_eigen<1>();
  expect_dense_lu_matches_eigen<2>();
  expect_dense_lu_matches_eigen<3>();
  expect_dense_lu_matches_eigen<4>();
  expect_dense_lu_matches_eigen<5>();
  expect_dense_lu_matches_eigen<7>();
  expect_dense_lu_matches_eigen<9>();
  expect_dense_lu_matches_eigen<16>();
}

// Above 16 Eigen blocks, so only correctness: M x = b to round-off times cond(M) (diagonally
// dominant draws, cond < 10: 1e-12 relative is far above round-off), pivoting exercised by a
// zero leading entry, and an exactly singular matrix reported.
TEST(DenseLuTest, SolvesAboveTheUnblockedSizeToRoundOff) {
  constexpr int N = 24;
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  ehsa::core::Rng rng(13, 3);
  Mat m = Mat::Identity() * 4.0;
  for (int c = 0; c < N; ++c)
    for (int r = 0; r < N; ++r) m(r, c) += rng.uniform(-0.2, 0.2);
  m.row(0).swap(m.row(5));  // the first pivot is off the diagonal
  Vec b;
  for (int i = 0; i < N; ++i) b(i) = rng.uniform(-1.0, 1.0);
  DenseLu<N> lu;
  ASSERT_TRUE(lu.factor(m.data()));
  Vec x;
  lu.solve(b.data(), x.data());
  EXPECT_LT((m * x - b).norm(), 1e-12 * b.norm());
  m.col(11).setZero();
  EXPECT_FALSE(lu.factor(m.data()));
}

// ---------------------------------------------------------------------------------------------
// A 5-state linear test system with a closed form: two damped rotations (a stiff and a slow
// one) and a forced first-order decay,
//   (x1, x2)' = [[-a1, w1], [-w1, -a1]] (x1, x2),  (x3, x4)' likewise with a2, w2,
//   x5' = -k (x5 - c).
// Odd on purpose (the two-lane kernels' scalar tail), coupled in pairs (the LU pivots).
class LinearFive final : public OdeSystem {
 public:
  static constexpr int kStateCount = 5;
  static constexpr double a1 = 2.0, w1 = 20.0, a2 = 60.0, w2 = 300.0, k = 1.0e3, c = 0.7;

  int size() const override { return kStateCount; }
  bool rhs(double, const double* x, double* dx) override {
    dx[0] = -a1 * x[0] + w1 * x[1];
    dx[1] = -w1 * x[0] - a1 * x[1];
    dx[2] = -a2 * x[2] + w2 * x[3];
    dx[3] = -w2 * x[2] - a2 * x[3];
    dx[4] = -k * (x[4] - c);
    return true;
  }
  bool jacobian(double, const double*, double* j) override {
    for (int i = 0; i < 25; ++i) j[i] = 0.0;
    set(j, 0, 0, -a1); set(j, 0, 1, w1); set(j, 1, 0, -w1); set(j, 1, 1, -a1);
    set(j, 2, 2, -a2); set(j, 2, 3, w2); set(j, 3, 2, -w2); set(j, 3, 3, -a2);
    set(j, 4, 4, -k);
    return true;
  }
  bool has_jacobian() const override { return true; }
  // The block pattern, column by column (the diagonal included).
  bool has_sparse_jacobian() const override { return true; }
  SparsityPattern jacobian_pattern() const override {
    std::vector<char> mask(25, 0);
    for (auto [row, col] : {std::pair{0, 1}, {1, 0}, {2, 3}, {3, 2}}) mask[static_cast<std::size_t>(col * 5 + row)] = 1;
    return SparsityPattern::from_dense_mask(5, mask);
  }
  bool sparse_jacobian(double t, const double* x, double* values) override {
    double j[25];
    jacobian(t, x, j);
    const SparsityPattern p = jacobian_pattern();
    for (int col = 0; col < 5; ++col)
      for (int q = p.col_start[static_cast<std::size_t>(col)]; q < p.col_start[static_cast<std::size_t>(col) + 1]; ++q)
        values[q] = j[col * 5 + p.row_index[static_cast<std::size_t>(q)]];
    return true;
  }

  static std::vector<double> initial() { return {1.0, -0.5, 0.3, 0.8, 0.0}; }
  static std::vector<double> exact(double t) {
    const auto x0 = initial();
    auto rot = [t](double a, double w, double p, double q) {
      const double e = std::exp(-a * t), cs = std::cos(w * t), sn = std::sin(w * t);
      return std::pair{e * (p * cs + q * sn), e * (-p * sn + q * cs)};
    };
    const auto [x1, x2] = rot(a1, w1, x0[0], x0[1]);
    const auto [x3, x4] = rot(a2, w2, x0[2], x0[3]);
    return {x1, x2, x3, x4, c + (x0[4] - c) * std::exp(-k * t)};
  }

 private:
  static void set(double* j, int row, int col, double v) { j[col * 5 + row] = v; }
};

CvodeOptions tight(LinearSolverKind ls, bool compiled) {
  CvodeOptions o;
  o.rel_tol = 1e-9;
  o.abs_tol.assign(5, 1e-12);
  o.max_steps = 100000;
  o.linear_solver = ls;
  o.compiled_kernels = compiled;
  return o;
}

struct Outcome {
  std::vector<double> x;
  CvodeStats stats;
};
Outcome integrate(OdeSystem& sys, const CvodeOptions& o, const FixedSizeKernels* k, double t_end) {
  CvodeIntegrator in(sys, LinearFive::initial(), 0.0, o, k);
  for (int s = 1; s * 1e-3 <= t_end + 1e-12; ++s) in.advance_to(s * 1e-3);  // a 1 ms grid
  return {in.state(), in.stats()};
}

// Through the compiled path at N = 5 (fixed-size two-lane kernels with a scalar tail,
// DenseLu<5>): the closed form within the accumulated tolerance (1e-9 relative per step,
// a few thousand steps: 1e-6 of the initial amplitude), and bit for bit the trajectory of
// SUNDIALS' own kernels with Eigen's LU.
TEST(CvodeIntegratorTest, CompiledPathAtFiveStatesFollowsTheClosedFormAndTheLibraryBitForBit) {
  LinearFive sys;
  const double t_end = 0.4;
  const Outcome compiled = integrate(sys, tight(LinearSolverKind::kEigenDense, true), &fixed_size_kernels<5>(), t_end);
  const Outcome library = integrate(sys, tight(LinearSolverKind::kEigenDense, false), &fixed_size_kernels<5>(), t_end);
  const auto exact = LinearFive::exact(t_end);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(compiled.x[static_cast<std::size_t>(i)], exact[static_cast<std::size_t>(i)], 1e-6) << "state " << i;
    EXPECT_TRUE(same_bits(compiled.x[static_cast<std::size_t>(i)], library.x[static_cast<std::size_t>(i)])) << "state " << i;
  }
  EXPECT_GT(compiled.stats.steps, 100);
  EXPECT_EQ(compiled.stats.steps, library.stats.steps);
  EXPECT_EQ(compiled.stats.lin_setups, library.stats.lin_setups);
  // The run-time-length fallback computes the same vector operations (the LU is Eigen's
  // dynamic one): the closed form too.
  const Outcome dynamic = integrate(sys, tight(LinearSolverKind::kEigenDense, true), nullptr, t_end);
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(dynamic.x[static_cast<std::size_t>(i)], exact[static_cast<std::size_t>(i)], 1e-6) << "state " << i;
}

TEST(CvodeIntegratorTest, RejectsKernelsBuiltForAnotherStateCount) {
  LinearFive sys;
  EXPECT_THROW(CvodeIntegrator(sys, LinearFive::initial(), 0.0, tight(LinearSolverKind::kEigenDense, true),
                               &fixed_size_kernels<4>()),
               SolverError);
}

// ---------------------------------------------------------------------------------------------
// The sparse interface.

TEST(SparsityPatternTest, BuildsSortedColumnsWithTheDiagonalAndFindsEntries) {
  std::vector<char> mask(9, 0);
  mask[0 * 3 + 2] = 1;  // (row 2, col 0)
  mask[2 * 3 + 0] = 1;  // (row 0, col 2)
  const SparsityPattern p = SparsityPattern::from_dense_mask(3, mask);
  EXPECT_TRUE(p.well_formed());
  EXPECT_TRUE(p.has_diagonal());
  EXPECT_EQ(p.nonzeros(), 5);
  EXPECT_EQ(p.col_start, (std::vector<int>{0, 2, 3, 5}));
  EXPECT_EQ(p.row_index, (std::vector<int>{0, 2, 1, 0, 2}));
  EXPECT_EQ(p.find(2, 0), 1);
  EXPECT_EQ(p.find(1, 0), -1);
  SparsityPattern bad = p;
  bad.row_index = {2, 0, 1, 0, 2};  // unsorted column
  EXPECT_FALSE(bad.well_formed());
  EXPECT_EQ(SparsityPattern::dense(4).nonzeros(), 16);
}

// KLU on the CSC pattern against the dense LU: the same closed form within the same
// accumulated tolerance (the factorisations round differently, so not bit for bit).
TEST(CvodeIntegratorTest, KluOnTheSparsePatternFollowsTheClosedFormLikeTheDenseLu) {
  if (!klu_available()) GTEST_SKIP() << "built without sunlinsol_klu";
  LinearFive sys;
  const double t_end = 0.4;
  const Outcome klu = integrate(sys, tight(LinearSolverKind::kKlu, true), &fixed_size_kernels<5>(), t_end);
  const Outcome dense = integrate(sys, tight(LinearSolverKind::kEigenDense, true), &fixed_size_kernels<5>(), t_end);
  const auto exact = LinearFive::exact(t_end);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(klu.x[static_cast<std::size_t>(i)], exact[static_cast<std::size_t>(i)], 1e-6) << "state " << i;
    EXPECT_NEAR(klu.x[static_cast<std::size_t>(i)], dense.x[static_cast<std::size_t>(i)], 1e-7) << "state " << i;
  }
  EXPECT_GT(klu.stats.jac_evals, 0);
}

// The compiled sparse-matrix kernels of the KLU path (zero, copy, I - gamma J, clone) with the
// compiled vector kernels reproduce SUNDIALS' own to the bit: same trajectory, same counts.
TEST(CvodeIntegratorTest, KluCompiledKernelsMatchTheLibraryBitForBit) {
  if (!klu_available()) GTEST_SKIP() << "built without sunlinsol_klu";
  LinearFive sys;
  const double t_end = 0.4;
  const Outcome compiled = integrate(sys, tight(LinearSolverKind::kKlu, true), &fixed_size_kernels<5>(), t_end);
  const Outcome library = integrate(sys, tight(LinearSolverKind::kKlu, false), &fixed_size_kernels<5>(), t_end);
  for (int i = 0; i < 5; ++i)
    EXPECT_TRUE(same_bits(compiled.x[static_cast<std::size_t>(i)], library.x[static_cast<std::size_t>(i)])) << "state " << i;
  EXPECT_GT(compiled.stats.lin_setups, 10);
  EXPECT_EQ(compiled.stats.steps, library.stats.steps);
  EXPECT_EQ(compiled.stats.lin_setups, library.stats.lin_setups);
  EXPECT_EQ(compiled.stats.jac_evals, library.stats.jac_evals);
}

// The EHSA model's sparse form is its dense Jacobian restricted to the pattern: at states in
// the free stroke, on both end stops and with the flapper on both nozzles (every value branch)
// and for several parameter sets, every non-zero of the dense dual Jacobian lies in the
// pattern and the sparse values are its entries bit for bit.
TEST(EhsaSparseJacobianTest, SparseValuesAreTheDenseJacobianOnAPatternCoveringEveryBranch) {
  constexpr int N = EhsaModel::kN;
  ehsa::core::Rng rng(21, 4);
  for (int set = 0; set < 3; ++set) {
    EhsaParams p;
    if (set == 1) p.leakage.k2_m3_s_sqrtpa = 1e-10;
    if (set == 2) p.fluid.air_content = 0.0;
    EhsaModel m(p);
    ModelInputs mi;
    mi.held.value[ModelInputs::kHeldCurrent] = {0.001, 0.006};
    mi.aero_stiffness_n_m = -2.0e5;
    m.set_inputs(mi);
    const SparsityPattern pat = m.jacobian_pattern();
    ASSERT_TRUE(pat.well_formed());
    ASSERT_TRUE(pat.has_diagonal());
    EXPECT_LT(pat.nonzeros(), N * N);  // sparse indeed
    const auto rest = m.rest_state(mi.supply_pa, mi.return_pa);
    const auto scale = m.state_scale();
    for (int draw = 0; draw < 60; ++draw) {
      EhsaModel::State x = rest;
      for (int i = 0; i < N; ++i) x[static_cast<std::size_t>(i)] += rng.uniform(-0.5, 0.5) * scale[static_cast<std::size_t>(i)];
      if (draw % 5 == 1) x[EhsaModel::kRodPos] = 0.0262;   // on the + stop
      if (draw % 5 == 2) x[EhsaModel::kRodPos] = -0.0262;  // on the - stop
      if (draw % 5 == 3) x[EhsaModel::kTheta] = 0.0052;    // flapper on nozzle a
      if (draw % 5 == 4) x[EhsaModel::kTheta] = -0.0052;
      double dense[N * N];
      ASSERT_TRUE(m.jacobian(3e-4, x.data(), dense));
      std::vector<double> values(static_cast<std::size_t>(pat.nonzeros()));
      ASSERT_TRUE(m.sparse_jacobian(3e-4, x.data(), values.data()));
      for (int col = 0; col < N; ++col)
        for (int row = 0; row < N; ++row) {
          const double v = dense[col * N + row];
          const int k = pat.find(row, col);
          if (k < 0) {
            EXPECT_EQ(v, 0.0) << "set " << set << " draw " << draw << " (" << row << ", " << col << ") outside the pattern";
          } else {
            EXPECT_TRUE(same_bits(values[static_cast<std::size_t>(k)], v)) << "(" << row << ", " << col << ")";
          }
        }
    }
  }
}

// The EHSA integrated with KLU on its pattern against DenseLu, at a tight tolerance so the
// comparison is about the linear algebra, not the step control: the rod within 1e-8 m.
TEST(EhsaSparseJacobianTest, KluIntegratesTheEhsaLikeTheDenseLu) {
  if (!klu_available()) GTEST_SKIP() << "built without sunlinsol_klu";
  auto run = [](LinearSolverKind ls) {
    EhsaParams p;
    EhsaModel model(p);
    ModelInputs mi;
    model.set_inputs(mi);
    const auto x0 = model.rest_state(mi.supply_pa, mi.return_pa);
    CvodeOptions o;
    o.rel_tol = 1e-8;
    const auto scale = model.state_scale();
    for (double s : scale) o.abs_tol.push_back(s * 1e-8);
    o.max_steps = 100000;
    o.linear_solver = ls;
    CvodeIntegrator in(model, std::vector<double>(x0.begin(), x0.end()), 0.0, o,
                       &fixed_size_kernels<EhsaModel::kStateCount>());
    double i_prev = 0.0;
    for (int k = 0; k < 150; ++k) {
      mi.held.window = SampleWindow{k * 1e-3, 1e-3};
      mi.held.value[ModelInputs::kHeldCurrent] = {i_prev, 0.006};
      i_prev = 0.006;
      model.set_inputs(mi);
      in.advance_to((k + 1) * 1e-3);
    }
    return in.state();
  };
  const auto klu = run(LinearSolverKind::kKlu);
  const auto dense = run(LinearSolverKind::kEigenDense);
  const double rod = klu[EhsaModel::kRodPos] - klu[EhsaModel::kCasePos];
  EXPECT_GT(rod, 5e-3);  // the rod moved about 11 mm (75 mm/s for 150 ms)
  EXPECT_NEAR(rod, dense[EhsaModel::kRodPos] - dense[EhsaModel::kCasePos], 1e-8);
  EXPECT_NEAR(klu[EhsaModel::kP1], dense[EhsaModel::kP1], 1e-6 * 2e7);
}

// ---------------------------------------------------------------------------------------------
// CVodeReInit after a parameter change against a new integrator from the same state: the
// same trajectory and counters, bit for bit (the EHSA model, the plant's settings).

TEST(CvodeIntegratorTest, ReinitAfterAParameterChangeMatchesAFreshIntegratorBitForBit) {
  const EhsaParams p0;
  EhsaParams p1 = p0;
  p1.leakage.k1_m3_s_pa = 2e-13;
  p1.servovalve.magnet_strength = 0.85;
  p1.fluid.air_content = 0.004;
  p1.integrator.rel_tol = 5e-4;  // new options too (set_options before the reinit)
  auto options = [](const EhsaModel& m) {
    const auto s = m.state_scale();
    return make_cvode_options(m.params().integrator, s.data(), EhsaModel::kStateCount);
  };
  auto inputs = [](int k, double i_prev, double i_now) {
    ModelInputs mi;
    mi.held.window = SampleWindow{k * 1e-3, 1e-3};
    mi.held.value[ModelInputs::kHeldCurrent] = {i_prev, i_now};
    mi.held.value[ModelInputs::kHeldAeroForce] = {0.0, 0.0};
    mi.ext_force_n = -5000.0;
    return mi;
  };
  auto command = [](int k) { return 0.006 * std::sin(0.02 * k); };
  const auto* kernels = &fixed_size_kernels<EhsaModel::kStateCount>();

  EhsaModel a(p0);
  a.set_inputs(inputs(0, 0.0, 0.0));
  const auto x0 = a.rest_state(20.7e6, 0.4e6);
  CvodeIntegrator ia(a, std::vector<double>(x0.begin(), x0.end()), 0.0, options(a), kernels);
  for (int k = 0; k < 400; ++k) {
    a.set_inputs(inputs(k, command(k - 1), command(k)));
    ia.advance_to((k + 1) * 1e-3);
  }
  // The parameter change at t = 0.4 s: a reinitialised integrator and a new one from there.
  const std::vector<double> x_mid = ia.state();
  a.set_params(p1);
  ia.set_options(options(a));
  ia.reinit(x_mid, 0.4);
  EhsaModel b(p1);
  b.set_inputs(a.inputs());
  CvodeIntegrator ib(b, x_mid, 0.4, options(b), kernels);
  for (int k = 400; k < 1200; ++k) {
    a.set_inputs(inputs(k, command(k - 1), command(k)));
    b.set_inputs(inputs(k, command(k - 1), command(k)));
    ia.advance_to((k + 1) * 1e-3);
    ib.advance_to((k + 1) * 1e-3);
  }
  for (int i = 0; i < EhsaModel::kN; ++i)
    EXPECT_TRUE(same_bits(ia.state()[static_cast<std::size_t>(i)], ib.state()[static_cast<std::size_t>(i)]))
        << "state " << i << ": " << ia.state()[static_cast<std::size_t>(i)] << " vs " << ib.state()[static_cast<std::size_t>(i)];
  const CvodeStats sa = ia.stats(), sb = ib.stats();
  EXPECT_EQ(sa.steps, sb.steps);  // CVODE's counters restart at the reinit
  EXPECT_EQ(sa.rhs_evals, sb.rhs_evals);
  EXPECT_EQ(sa.lin_setups, sb.lin_setups);
  EXPECT_EQ(sa.jac_evals, sb.jac_evals);
  EXPECT_GT(sa.steps, 500);
}

}  // namespace
