// The plant's speed work must not change a bit of its output: the compiled vector/matrix
// kernels and DenseLu are compared bitwise with what they replace (SUNDIALS' own kernels,
// Eigen's PartialPivLU), and step() is shown to allocate nothing.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "alloc_counter.hpp"
#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/plant/cvode_kernels.hpp"
#include "ehsa/plant/dense_lu.hpp"
#include "ehsa/plant/ehsa/ehsa_model.hpp"
#include "ehsa/plant/ehsa/ehsa_plant.hpp"
#include "ehsa/plant/integrator.hpp"

using namespace ehsa::plant;

namespace {

constexpr int kN = 15;
using Mat = Eigen::Matrix<double, kN, kN>;
using Vec = Eigen::Matrix<double, kN, 1>;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A Newton matrix like CVODE's, I - gamma J, with J spanning many decades (the plant's spans
// 1e-3 .. 1e9), some exact zeros (structural zeros of the plant's Jacobian) and, every few
// draws, rows of equal magnitude so the first-maximum pivot rule is exercised.
Mat newton_matrix(ehsa::core::Rng& rng, int draw) {
  Mat j;
  for (int c = 0; c < kN; ++c)
    for (int r = 0; r < kN; ++r) {
      const double u = rng.uniform();
      j(r, c) = u < 0.3 ? 0.0 : (rng.uniform() - 0.5) * std::pow(10.0, rng.uniform(-3.0, 9.0));
    }
  if (draw % 3 == 0) j.row(4) = -j.row(2);  // pivot ties in magnitude
  const double gamma = std::pow(10.0, rng.uniform(-6.0, -3.0));
  return Mat::Identity() - gamma * j;
}

TEST(DenseLuTest, MatchesEigenPartialPivLuBitForBit) {
  ehsa::core::Rng rng(7, 1);
  for (int draw = 0; draw < 400; ++draw) {
    const Mat m = newton_matrix(rng, draw);
    const Eigen::PartialPivLU<Mat> ref(m);
    DenseLu<kN> lu;
    ASSERT_TRUE(lu.factor(m.data()));
    const Mat& ref_lu = ref.matrixLU();
    for (int k = 0; k < kN * kN; ++k)
      ASSERT_TRUE(same_bits(lu.lu()[k], ref_lu.data()[k])) << "draw " << draw << " element " << k;
    // Same row permutation: the transpositions applied in order to (0 .. N-1) give Eigen's P.
    Vec order, order_ref;
    for (int i = 0; i < kN; ++i) order(i) = i;
    order_ref = ref.permutationP() * order;
    for (int k = 0; k < kN; ++k) std::swap(order(k), order(lu.pivots()[k]));
    ASSERT_EQ(order, order_ref) << "draw " << draw;
    for (int rhs = 0; rhs < 4; ++rhs) {
      Vec b;
      for (int i = 0; i < kN; ++i) b(i) = (rng.uniform() - 0.5) * std::pow(10.0, rng.uniform(-8.0, 8.0));
      if (rhs == 1) b.head(5).setZero();           // Eigen skips exactly zero entries
      if (rhs == 2) b(kN - 1) = -0.0;              // and -0.0 counts as zero there
      const Vec x_ref = ref.solve(b);
      Vec x;
      lu.solve(b.data(), x.data());
      for (int i = 0; i < kN; ++i)
        ASSERT_TRUE(same_bits(x(i), x_ref(i))) << "draw " << draw << " rhs " << rhs << " row " << i;
    }
  }
}

TEST(DenseLuTest, SolvesToResidualRoundoffAndRejectsASingularMatrix) {
  // Independent of Eigen: the solution satisfies M x = b to a few ulps times cond(M); the
  // draws are diagonally dominant (cond < 10), so 1e-12 relative is far above round-off.
  ehsa::core::Rng rng(11, 2);
  Mat m = Mat::Identity() * 4.0;
  for (int c = 0; c < kN; ++c)
    for (int r = 0; r < kN; ++r) m(r, c) += rng.uniform(-0.2, 0.2);
  Vec b;
  for (int i = 0; i < kN; ++i) b(i) = rng.uniform(-1.0, 1.0);
  DenseLu<kN> lu;
  ASSERT_TRUE(lu.factor(m.data()));
  Vec x;
  lu.solve(b.data(), x.data());
  EXPECT_LT((m * x - b).norm(), 1e-12 * b.norm());
  m.col(6).setZero();  // exactly singular: a zero pivot, reported for CVODE to retry
  EXPECT_FALSE(lu.factor(m.data()));
}

// The plant's model integrated sample by sample, as EhsaPlant does, with a current command
// and gust-like force changing every sample (first-order hold), under the given options.
struct Trajectory {
  std::vector<double> x;
  CvodeStats stats;
};
Trajectory integrate(bool compiled, LinearSolverKind ls,
                     const FixedSizeKernels* kernels = &fixed_size_kernels<EhsaModel::kStateCount>()) {
  EhsaParams p;
  EhsaModel model(p);
  ModelInputs mi;
  model.set_inputs(mi);
  const auto x0 = model.rest_state(mi.supply_pa, mi.return_pa);
  CvodeOptions o;
  o.rel_tol = p.integrator.rel_tol;
  const auto scale = model.state_scale();
  for (double s : scale) o.abs_tol.push_back(s * p.integrator.abs_tol_fraction);
  o.max_order = p.integrator.max_order;
  o.max_steps = p.integrator.max_steps_per_sample;
  o.dgmax_lsetup = p.integrator.lsetup_gamma_tolerance;
  o.linear_solver = ls;
  o.compiled_kernels = compiled;
  CvodeIntegrator in(model, std::vector<double>(x0.begin(), x0.end()), 0.0, o, kernels);
  ehsa::core::Rng rng(3, 4);
  const double dt = 1.0e-3;
  double i_prev = 0.0, f_prev = 0.0;
  for (int k = 0; k < 3000; ++k) {
    mi.held.window = SampleWindow{k * dt, dt};
    mi.held.value[ModelInputs::kHeldCurrent] = {
        i_prev, 0.008 * std::sin(2.0 * 3.14159265358979 * 3.0 * k * dt) + 2e-4 * rng.normal()};
    mi.held.value[ModelInputs::kHeldAeroForce] = {f_prev, 2000.0 * rng.normal()};
    i_prev = mi.held.value[ModelInputs::kHeldCurrent].cur;
    f_prev = mi.held.value[ModelInputs::kHeldAeroForce].cur;
    model.set_inputs(mi);
    in.advance_to((k + 1) * dt);
  }
  return Trajectory{in.state(), in.stats()};
}

void expect_same_run(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.x.size(), b.x.size());
  for (std::size_t i = 0; i < a.x.size(); ++i)
    EXPECT_TRUE(same_bits(a.x[i], b.x[i])) << "state " << i << ": " << a.x[i] << " vs " << b.x[i];
  EXPECT_EQ(a.stats.steps, b.stats.steps);
  EXPECT_EQ(a.stats.rhs_evals, b.stats.rhs_evals);
  EXPECT_EQ(a.stats.lin_setups, b.stats.lin_setups);
  EXPECT_EQ(a.stats.error_test_failures, b.stats.error_test_failures);
}

TEST(CvodeKernelsTest, CompiledKernelsReproduceTheLibraryAndEigenBitForBit) {
  const Trajectory library = integrate(false, LinearSolverKind::kEigenDense);
  const Trajectory compiled = integrate(true, LinearSolverKind::kEigenDense);
  // A trajectory that went nowhere would make the comparison empty: the rod must have moved.
  EXPECT_GT(std::fabs(library.x[EhsaModel::kRodPos]), 1e-5);
  EXPECT_GT(library.stats.steps, 3000);
  expect_same_run(library, compiled);
}

TEST(CvodeKernelsTest, CompiledKernelsReproduceTheLibraryWithSundialsDense) {
  expect_same_run(integrate(false, LinearSolverKind::kSundialsDense),
                  integrate(true, LinearSolverKind::kSundialsDense));
}

TEST(EhsaPlantSpeedTest, StepAllocatesNothingAfterTheFirstSample) {
  // Airborne with gusts and noise (every branch of the per-sample path), truth() read too.
  EhsaPlant plant(EhsaParams{}, 42);
  PlantInputs in;
  in.on_ground = false;
  in.airspeed_m_s = 110.0;
  in.altitude_m = 300.0;
  (void)plant.step(in);  // the first sample: CVODE initialises its linear solver in its first call
  double acc = 0.0;
  ehsa::test::AllocScope scope;
  for (int k = 0; k < 2000; ++k) {
    in.pos_cmd_m = 0.004 * std::sin(0.01 * k);
    in.altitude_m = 300.0 + 0.01 * k;  // the ISA density path
    acc += plant.step(in).value[ehsa::core::kChPos] + plant.truth().q1_m3_s;
  }
  const auto stats = scope.stop();
  EXPECT_EQ(stats.allocations, 0u) << stats.bytes << " bytes";
  EXPECT_TRUE(std::isfinite(acc));
}

}  // namespace

namespace {
// A profile resolved once: the per-sample write, range check and cross-field rules allocate
// nothing either (the string lookup and full validation they replace built strings).
TEST(EhsaPlantSpeedTest, StepWithActiveProfilesAllocatesNothing) {
  EhsaPlant plant(EhsaParams{}, 7);
  plant.set_profiles({{"leakage.k1_m3_s_pa", 4e-15, 4e-13, 0.0, 10.0, kShapeLinear},
                      {"servovalve.magnet_strength", 1.0, 0.9, 0.0, 10.0, kShapeExp},
                      {"fluid.air_content", 0.001, 0.002, 0.0, 10.0, kShapeLinear}});
  PlantInputs in;
  (void)plant.step(in);
  double acc = 0.0;
  ehsa::test::AllocScope scope;
  for (int k = 0; k < 1000; ++k) {
    in.pos_cmd_m = 0.004 * std::sin(0.01 * k);
    acc += plant.step(in).value[ehsa::core::kChPos];
  }
  const auto stats = scope.stop();
  EXPECT_EQ(stats.allocations, 0u) << stats.bytes << " bytes";
  EXPECT_TRUE(std::isfinite(acc));
}
}  // namespace
