#pragma once
// Fixed-size dense LU with partial pivoting for CVODE's Newton matrix M = I - gamma J, written
// to perform exactly the IEEE operations of Eigen 3.4's PartialPivLU<Matrix<double, N, N>>
// (unblocked_lu for N <= 16, then the permuted unit-lower and upper triangular_solve_vector
// with their 8-wide panels and the column-major matrix-vector product between panels, or for
// N <= 8 Eigen's completely unrolled fixed-size triangular solves), in the same order, so the plant's trajectory does not change by a bit when it replaces Eigen; the
// tests DenseLuTest.* check it at several N. Eigen's general code spends most of its time on
// dynamic blocking and dispatch at N = 15 (3 LU + 1.7 solve kinstructions per sample,
// callgrind); these loops have compile-time bounds.
//
// Any N >= 1. Above kUnblockedMax = 16 Eigen factors in blocks (its blocked_lu), so there the
// factorisation is the same unblocked algorithm with run-time step bounds (one instantiation
// per step would grow the code as N^2), correct to round-off but no longer Eigen's bits; the
// solves are Eigen's at every N. A sparse model (the helicopter's ~140 states) uses KLU.
//
// Column-major storage a[col * N + row], as SUNDIALS' dense matrix.
#include <cmath>
#include <cstring>
#include <type_traits>

// The triangular solves are fully unrolled up to N = 16 (unrolling changes no operation or its
// order; it makes every trip count a constant).
#define EHSA_DENSE_LU_UNROLL _Pragma("GCC unroll 16")

namespace ehsa::plant {

template <int N>
class DenseLu {
 public:
  static_assert(N > 0, "a dense LU of at least one row");
  static constexpr int kPanel = 8;  // Eigen's EIGEN_TUNE_TRIANGULAR_PANEL_WIDTH (checked in cvode_kernels.hpp)
  static constexpr int kUnblockedMax = 16;  // Eigen's unblocked_lu limit: bit-identical up to here
  static constexpr int kUnrolledSolveMax = 8;  // Eigen unrolls fixed-size triangular solves up to 8

  // Factors a copy of m (column-major). Returns false if a pivot is exactly zero or not finite
  // (a singular iteration matrix: CVODE retries with a smaller step).
  bool factor(const double* m) {
    for (int k = 0; k < N * N; ++k) lu_[k] = m[k];
    if constexpr (N <= kUnblockedMax) {
      eliminate<0>();
    } else {
      for (int k = 0; k < N - 1; ++k) step(k);
    }
    piv_[N - 1] = N - 1;
    for (int i = 0; i < N; ++i) {
      const double d = at(i, i);
      if (d == 0.0 || !std::isfinite(d)) return false;
    }
    return true;
  }

  // x = M^-1 b (x may alias b).
  void solve(const double* b, double* x) const {
    double v[N];
    EHSA_DENSE_LU_UNROLL
    for (int i = 0; i < N; ++i) v[i] = b[i];
    EHSA_DENSE_LU_UNROLL
    for (int k = 0; k < N; ++k) {  // row transpositions in order = Eigen's permutation P b
      const int p = piv_[k];
      if (p != k) {
        const double t = v[k];
        v[k] = v[p];
        v[p] = t;
      }
    }
    if constexpr (N <= kUnrolledSolveMax) {
      lower_unit_unrolled<0>(v);
      upper_unrolled<0>(v);
    } else {
      lower_unit(v);
      upper(v);
    }
    EHSA_DENSE_LU_UNROLL
    for (int i = 0; i < N; ++i) x[i] = v[i];
  }

  const double* lu() const { return lu_; }
  const int* pivots() const { return piv_; }

 private:
  double& at(int row, int col) { return lu_[col * N + row]; }
  double at(int row, int col) const { return lu_[col * N + row]; }

  // Elimination step K, one instantiation per step so every loop bound is a constant (half
  // the instructions of the same loops with run-time bounds).
  template <int K>
  void eliminate() {
    if constexpr (K < N - 1) {
      step(std::integral_constant<int, K>{});
      eliminate<K + 1>();
    }
  }

  // One elimination step; KT is std::integral_constant (a compile-time K) or int. Inlined into
  // eliminate<K> so its loop bounds are constants there.
  template <class KT>
  __attribute__((always_inline)) inline void step(KT k_step) {
    const int K = k_step;
    // Pivot: the first row with the largest |a_iK| (Eigen's maxCoeff keeps the first maximum).
    int p = K;
    double biggest = std::fabs(at(K, K));
    for (int i = K + 1; i < N; ++i) {
      const double s = std::fabs(at(i, K));
      if (s > biggest) {
        biggest = s;
        p = i;
      }
    }
    piv_[K] = p;
    if (biggest != 0.0) {
      if (p != K)
        for (int j = 0; j < N; ++j) {
          const double t = at(K, j);
          at(K, j) = at(p, j);
          at(p, j) = t;
        }
      const double d = at(K, K);
      for (int i = K + 1; i < N; ++i) at(i, K) /= d;  // a division, as Eigen's /=
    }
    // Rank-1 update of the trailing block, column by column: a_ij -= u_Kj * l_iK.
    for (int j = K + 1; j < N; ++j) {
      const double u = at(K, j);
      for (int i = K + 1; i < N; ++i) at(i, j) -= u * at(i, K);
    }
  }

  // Eigen's completely unrolled triangular solve (fixed-size right-hand sides of at most 8
  // entries, SolveTriangular.h's triangular_solver_unroller): row by row, the row's dot product
  // with the solved entries summed as Eigen's unrolled reduction does, halves first
  // (redux_novec_unroller: sum[s, s + n) = sum[s, s + n/2) + sum[s + n/2, s + n)), no skipping
  // of zero entries.
  template <int Start, int Len>
  double tree_dot(int row, const double* v) const {
    if constexpr (Len == 1) {
      return at(row, Start) * v[Start];
    } else {
      return tree_dot<Start, Len / 2>(row, v) + tree_dot<Start + Len / 2, Len - Len / 2>(row, v);
    }
  }
  template <int I>
  void lower_unit_unrolled(double* v) const {
    if constexpr (I < N) {
      if constexpr (I > 0) v[I] -= tree_dot<0, I>(I, v);
      lower_unit_unrolled<I + 1>(v);
    }
  }
  template <int Loop>
  void upper_unrolled(double* v) const {
    if constexpr (Loop < N) {
      constexpr int i = N - Loop - 1;
      if constexpr (Loop > 0) v[i] -= tree_dot<i + 1, Loop>(i, v);
      v[i] /= at(i, i);
      upper_unrolled<Loop + 1>(v);
    }
  }

  // Panels of kPanel rows: substitution inside the panel (skipped for an exactly zero entry, as
  // Eigen does), then the rows below get  r_i + (-(sum_j L_ij v_j))  with the sum accumulated
  // from 0 in column order (Eigen's column-major gemv with alpha = -1).
  void lower_unit(double* v) const {
    EHSA_DENSE_LU_UNROLL
    for (int pi = 0; pi < N; pi += kPanel) {
      const int width = N - pi < kPanel ? N - pi : kPanel;
      const int end = pi + width;
      EHSA_DENSE_LU_UNROLL
      for (int k = 0; k < width; ++k) {
        const int i = pi + k;
        if (v[i] != 0.0)
          EHSA_DENSE_LU_UNROLL
          for (int s = i + 1; s < end; ++s) v[s] -= v[i] * at(s, i);
      }
      sub_product(end, N, pi, end, v);
    }
  }

  void upper(double* v) const {
    EHSA_DENSE_LU_UNROLL
    for (int pi = N; pi > 0; pi -= kPanel) {
      const int width = pi < kPanel ? pi : kPanel;
      const int start = pi - width;
      EHSA_DENSE_LU_UNROLL
      for (int k = 0; k < width; ++k) {
        const int i = pi - k - 1;
        if (v[i] != 0.0) {
          v[i] /= at(i, i);
          EHSA_DENSE_LU_UNROLL
          for (int s = start; s < i; ++s) v[s] -= v[i] * at(s, i);
        }
      }
      sub_product(0, start, start, pi, v);
    }
  }

  // v[r] += -(sum_j a(r, j) v[j]) for rows [r0, r1), columns [j0, j1): each row's sum from 0 in
  // column order, as Eigen's column-major gemv with alpha = -1; two rows at a time in a
  // two-lane vector (GCC vector extension, lane-wise the same operations).
  void sub_product(int r0, int r1, int j0, int j1, double* v) const {
    typedef double V2 __attribute__((vector_size(16)));
    int r = r0;
    EHSA_DENSE_LU_UNROLL
    for (; r + 2 <= r1; r += 2) {
      V2 c = {0.0, 0.0};
      EHSA_DENSE_LU_UNROLL
      for (int j = j0; j < j1; ++j) {
        V2 a;
        std::memcpy(&a, &lu_[j * N + r], sizeof a);
        c += a * v[j];
      }
      V2 x;
      std::memcpy(&x, v + r, sizeof x);
      x += -c;
      std::memcpy(v + r, &x, sizeof x);
    }
    if (r < r1) {
      double c = 0.0;
      EHSA_DENSE_LU_UNROLL
      for (int j = j0; j < j1; ++j) c += at(r, j) * v[j];
      v[r] += -c;
    }
  }

  double lu_[N * N] = {};
  int piv_[N] = {};
};

}  // namespace ehsa::plant

#undef EHSA_DENSE_LU_UNROLL
