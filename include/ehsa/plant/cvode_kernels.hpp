#pragma once
// Compiled N_Vector and dense SUNMatrix kernels and dense SUNLinearSolvers for CvodeIntegrator,
// as templates on the state count: fixed_size_kernels<N>() instantiates them for the N a model
// fixes at compile time (Model::kStateCount); N = 0 is the run-time-length instantiation the
// wrapper uses when it is given none. Include it only where SUNDIALS' and Eigen's headers are
// available (the plant library, its tests and benchmarks); integrator.hpp stays free of both.
//
// Why: Debian's SUNDIALS 6.4.1 is built without optimisation (its objects are -O0: every
// element of every vector operation goes through the stack), so on 15 states CVODE spent about
// 45 % of the plant's instructions in serial vector loops and dense copy/scale (callgrind,
// bench_plant.cpp). The operations below replace the ops-table entries of the state and
// tolerance vectors before CVODE clones them (clones copy the table), and of the Jacobian
// matrix and its clones. Each performs, element by element, exactly the IEEE operations of the
// library routine it replaces, in the same order, including the special cases of N_VLinearSum
// (c (x + y) is not c x + c y) and the sequential order of the weighted sum of squares (the
// compiler may not reassociate: no -ffast-math), so results are bit-identical;
// CvodeKernelsTest (tests/plant/test_plant_speed.cpp) checks it. The fused operations
// reproduce SUNDIALS' generic fallbacks (one scale then linear sums), which is what CVODE
// computes when the serial vector's fused operations are disabled, as they are by default.
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstring>

#include "ehsa/plant/dense_lu.hpp"

namespace ehsa::plant {

// What CvodeIntegrator installs for one state count (n = 0: any length).
struct FixedSizeKernels {
  int n;
  void (*install_vector)(N_Vector);
  void (*install_matrix)(SUNMatrix);
  SUNLinearSolver (*dense_lu)(SUNContext);  ///< DenseLu<n> (compiled_kernels)
  SUNLinearSolver (*eigen_lu)(SUNContext, int rows);  ///< Eigen's PartialPivLU (the reference)
};

namespace cvode_kernels {

inline sunindextype len(N_Vector v) { return NV_LENGTH_S(v); }
inline realtype* dat(N_Vector v) { return NV_DATA_S(v); }

// body(i) for i = 0 .. n-1, in order.
template <class Body>
inline void each(sunindextype n, Body body) {
  for (sunindextype i = 0; i < n; ++i) body(i);
}

// At a fixed length the loops below run as explicit two-lane vector operations plus one scalar
// for an odd length (GCC vector extension: each lane is the same IEEE operation as the scalar
// code; the vectors only alias exactly, z == x or z == y, which load-then-store per pair
// handles). The auto-vectorised run-time-length loops spent as much on alias checks, peeling
// and epilogues as on the arithmetic.
typedef double V2 __attribute__((vector_size(16)));
template <int Fixed, class Body>
inline void each_n(sunindextype n, Body body) {
  if constexpr (Fixed > 0) {
    for (int i = 0; i + 2 <= Fixed; i += 2) body(V2{}, i);
    if constexpr (Fixed % 2 == 1) body(0.0, Fixed - 1);
  } else {
    for (sunindextype i = 0; i < n; ++i) body(0.0, i);
  }
}
template <class T>
inline T ld(const double* p) {  // T = double or V2; unaligned
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class T>
inline void st(double* p, T v) {
  std::memcpy(p, &v, sizeof v);
}
// EACH(dst, expr): dst[i] = expr for every i, where L(p) reads p[i] (lane-wise).
#define EHSA_EACH(expr_dst, expr) \
  each_n<Fixed>(n, [&](auto tag, sunindextype i) { using T = decltype(tag); st<T>(expr_dst + i, expr); })
#define EHSA_L(p) ld<T>(p + i)
template <int Fixed>
inline void linear_sum_n(realtype a, realtype* xd, realtype b, realtype* yd, realtype* zd, bool zy, bool zx,
                         sunindextype n) {
  // Dispatch in the library's order: the first matching case decides the arithmetic.
  if (b == 1.0 && zy) {  // y <- a x + y
    if (a == 1.0) EHSA_EACH(yd, EHSA_L(yd) + EHSA_L(xd));
    else if (a == -1.0) EHSA_EACH(yd, EHSA_L(yd) - EHSA_L(xd));
    else EHSA_EACH(yd, EHSA_L(yd) + a * EHSA_L(xd));
    return;
  }
  if (a == 1.0 && zx) {  // x <- b y + x
    if (b == -1.0) EHSA_EACH(xd, EHSA_L(xd) - EHSA_L(yd));
    else EHSA_EACH(xd, EHSA_L(xd) + b * EHSA_L(yd));
    return;
  }
  if (a == 1.0 && b == 1.0) { EHSA_EACH(zd, EHSA_L(xd) + EHSA_L(yd)); return; }
  if ((a == 1.0 && b == -1.0) || (a == -1.0 && b == 1.0)) {
    const realtype* p = a == 1.0 ? xd : yd;  // the +1 term
    const realtype* m = a == 1.0 ? yd : xd;  // the -1 term
    EHSA_EACH(zd, EHSA_L(p) - EHSA_L(m));
    return;
  }
  if (a == 1.0 || b == 1.0) {
    const realtype c = a == 1.0 ? b : a;
    const realtype* v = a == 1.0 ? yd : xd;
    const realtype* w = a == 1.0 ? xd : yd;
    EHSA_EACH(zd, c * EHSA_L(v) + EHSA_L(w));  // c v + w, w the unit term
    return;
  }
  if (a == -1.0 || b == -1.0) {
    const realtype c = a == -1.0 ? b : a;
    const realtype* v = a == -1.0 ? yd : xd;
    const realtype* w = a == -1.0 ? xd : yd;
    EHSA_EACH(zd, c * EHSA_L(v) - EHSA_L(w));  // c v - w, w the -1 term
    return;
  }
  if (a == b) { EHSA_EACH(zd, a * (EHSA_L(xd) + EHSA_L(yd))); return; }
  if (a == -b) { EHSA_EACH(zd, a * (EHSA_L(xd) - EHSA_L(yd))); return; }
  EHSA_EACH(zd, a * EHSA_L(xd) + b * EHSA_L(yd));
}

template <int Fixed>
inline void scale_n(realtype c, realtype* xd, realtype* zd, bool zx, sunindextype n) {
  if (zx) EHSA_EACH(xd, EHSA_L(xd) * c);
  else if (c == 1.0) EHSA_EACH(zd, EHSA_L(xd));
  else if (c == -1.0) EHSA_EACH(zd, -EHSA_L(xd));
  else EHSA_EACH(zd, c * EHSA_L(xd));
}
#undef EHSA_L
#undef EHSA_EACH

inline void add_in_order(realtype& sum, realtype v) { sum += v; }
inline void add_in_order(realtype& sum, V2 v) {
  sum += v[0];
  sum += v[1];
}

template <int Fixed>
inline realtype wsqr_sum_n(const realtype* xd, const realtype* wd, sunindextype n) {
  realtype sum = 0.0;
  each_n<Fixed>(n, [&](auto tag, sunindextype i) {
    using T = decltype(tag);
    const T p = ld<T>(xd + i) * ld<T>(wd + i);
    add_in_order(sum, p * p);  // squares lane-wise, their sum sequential: the library's order
  });
  return sum;
}

// The ops-table entries. N > 0: the fixed-length loops when the vector has N entries (every
// vector CVODE makes is a clone of the state or tolerance vector), the run-time ones otherwise.
template <int N>
void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const sunindextype n = len(x);
  if (N > 0 && n == N) linear_sum_n<N>(a, dat(x), b, dat(y), dat(z), z == y, z == x, n);
  else linear_sum_n<0>(a, dat(x), b, dat(y), dat(z), z == y, z == x, n);
}

template <int N>
void scale(realtype c, N_Vector x, N_Vector z) {
  const sunindextype n = len(x);
  if (N > 0 && n == N) scale_n<N>(c, dat(x), dat(z), z == x, n);
  else scale_n<0>(c, dat(x), dat(z), z == x, n);
}

template <int N>
realtype wsqr_sum(N_Vector x, N_Vector w) {
  const sunindextype n = len(x);
  return N > 0 && n == N ? wsqr_sum_n<N>(dat(x), dat(w), n) : wsqr_sum_n<0>(dat(x), dat(w), n);
}

template <int N>
realtype wrms_norm(N_Vector x, N_Vector w) {
  const realtype s = wsqr_sum<N>(x, w) / static_cast<realtype>(len(x));
  return s <= 0.0 ? 0.0 : std::sqrt(s);
}

template <int N>
int linear_combination(int nvec, realtype* c, N_Vector* xs, N_Vector z) {
  scale<N>(c[0], xs[0], z);
  for (int i = 1; i < nvec; ++i) linear_sum<N>(c[i], xs[i], 1.0, z, z);
  return 0;
}

template <int N>
int scale_add_multi(int nvec, realtype* a, N_Vector x, N_Vector* ys, N_Vector* zs) {
  for (int i = 0; i < nvec; ++i) linear_sum<N>(a[i], x, 1.0, ys[i], zs[i]);
  return 0;
}

inline void constant(realtype c, N_Vector z) {
  realtype* zd = dat(z);
  each(len(z), [&](sunindextype i) { zd[i] = c; });
}

inline void prod(N_Vector x, N_Vector y, N_Vector z) {
  const realtype* xd = dat(x);
  const realtype* yd = dat(y);
  realtype* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = xd[i] * yd[i]; });
}

inline void div(N_Vector x, N_Vector y, N_Vector z) {
  const realtype* xd = dat(x);
  const realtype* yd = dat(y);
  realtype* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = xd[i] / yd[i]; });
}

inline void abs(N_Vector x, N_Vector z) {
  const realtype* xd = dat(x);
  realtype* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = std::fabs(xd[i]); });
}

inline void inv(N_Vector x, N_Vector z) {
  const realtype* xd = dat(x);
  realtype* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = 1.0 / xd[i]; });
}

inline void add_const(N_Vector x, realtype b, N_Vector z) {
  const realtype* xd = dat(x);
  realtype* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = xd[i] + b; });
}

inline realtype max_norm(N_Vector x) {
  const realtype* xd = dat(x);
  realtype m = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i)
    if (std::fabs(xd[i]) > m) m = std::fabs(xd[i]);
  return m;
}

inline realtype min(N_Vector x) {
  const realtype* xd = dat(x);
  realtype m = xd[0];
  for (sunindextype i = 1, n = len(x); i < n; ++i)
    if (xd[i] < m) m = xd[i];
  return m;
}

template <int N>
void install_vector(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = &linear_sum<N>;
  o->nvconst = &constant;
  o->nvprod = &prod;
  o->nvdiv = &div;
  o->nvscale = &scale<N>;
  o->nvabs = &abs;
  o->nvinv = &inv;
  o->nvaddconst = &add_const;
  o->nvwrmsnorm = &wrms_norm<N>;
  o->nvwsqrsumlocal = &wsqr_sum<N>;
  o->nvmaxnorm = &max_norm;
  o->nvmaxnormlocal = &max_norm;
  o->nvmin = &min;
  o->nvminlocal = &min;
  o->nvlinearcombination = &linear_combination<N>;
  o->nvscaleaddmulti = &scale_add_multi<N>;
}

// Dense SUNMatrix: column-major data of rows x cols, as SUNDenseMatrix lays it out.
inline sunindextype elements(SUNMatrix a) { return SM_LDATA_D(a); }

inline int mat_zero(SUNMatrix a) {
  realtype* d = SM_DATA_D(a);
  for (sunindextype k = 0, n = elements(a); k < n; ++k) d[k] = 0.0;
  return SUNMAT_SUCCESS;
}

inline int mat_copy(SUNMatrix a, SUNMatrix b) {  // b <- a
  if (SM_ROWS_D(a) != SM_ROWS_D(b) || SM_COLUMNS_D(a) != SM_COLUMNS_D(b))
    return SUNMAT_ILL_INPUT;
  const realtype* src = SM_DATA_D(a);
  realtype* dst = SM_DATA_D(b);
  for (sunindextype k = 0, n = elements(a); k < n; ++k) dst[k] = src[k];
  return SUNMAT_SUCCESS;
}

inline int mat_scale_add_i(realtype c, SUNMatrix a) {  // a <- c a + I: the product, then + 1 on the diagonal
  realtype* d = SM_DATA_D(a);
  const sunindextype rows = SM_ROWS_D(a);
  for (sunindextype k = 0, n = elements(a); k < n; ++k) d[k] *= c;
  for (sunindextype j = 0, cols = SM_COLUMNS_D(a); j < cols && j < rows; ++j) d[j * rows + j] += 1.0;
  return SUNMAT_SUCCESS;
}

inline void install_matrix(SUNMatrix a);

inline SUNMatrix mat_clone(SUNMatrix a) {  // CVODE's saved Jacobian is a clone: give it these kernels
  SUNMatrix b = SUNDenseMatrix(SM_ROWS_D(a), SM_COLUMNS_D(a), a->sunctx);
  if (b) install_matrix(b);
  return b;
}

inline void install_matrix(SUNMatrix a) {
  a->ops->zero = &mat_zero;
  a->ops->copy = &mat_copy;
  a->ops->scaleaddi = &mat_scale_add_i;
  a->ops->clone = &mat_clone;
}

// A direct SUNLinearSolver around a factorisation object Lu with
//   bool factor(const double* column_major)   and   void solve(const double* b, double* x).
// It factors the dense SUNMatrix CVODE's linear-solver interface builds, M = I - gamma J.
template <class Lu>
struct DirectLs {
  Lu lu;
  long last_flag = 0;

  template <class... A>
  explicit DirectLs(A... a) : lu(a...) {}
  static DirectLs& self(SUNLinearSolver s) { return *static_cast<DirectLs*>(s->content); }
  static SUNLinearSolver_Type gettype(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
  static SUNLinearSolver_ID getid(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
  static int initialize(SUNLinearSolver) { return SUNLS_SUCCESS; }
  static int setup(SUNLinearSolver s, SUNMatrix a) {
    auto& me = self(s);
    // A zero pivot is a singular iteration matrix: recoverable, CVODE retries smaller steps.
    const int flag = me.lu.factor(SM_DATA_D(a)) ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
    me.last_flag = flag;
    return flag;
  }
  static int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, realtype) {
    auto& me = self(s);
    me.lu.solve(NV_DATA_S(b), NV_DATA_S(x));
    return static_cast<int>(me.last_flag = SUNLS_SUCCESS);
  }
  static sunindextype lastflag(SUNLinearSolver s) { return self(s).last_flag; }
  static int free(SUNLinearSolver s) {
    if (!s) return 0;
    delete static_cast<DirectLs*>(s->content);
    s->content = nullptr;
    SUNLinSolFreeEmpty(s);
    return 0;
  }
  template <class... A>
  static SUNLinearSolver create(SUNContext ctx, A... a) {
    SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
    if (!s) return nullptr;
    s->ops->gettype = &gettype;
    s->ops->getid = &getid;
    s->ops->initialize = &initialize;
    s->ops->setup = &setup;
    s->ops->solve = &solve;
    s->ops->lastflag = &lastflag;
    s->ops->free = &free;
    s->content = new DirectLs(a...);
    return s;
  }
};

// Eigen's partial-pivoting LU (Rows = Eigen::Dynamic or the fixed state count), the reference
// DenseLu reproduces and the fallback at a run-time size.
template <int Rows>
struct EigenLu {
  using Mat = Eigen::Matrix<double, Rows, Rows>;
  using Vec = Eigen::Matrix<double, Rows, 1>;
  explicit EigenLu(int size) : n(size), lu(size) {}
  int n;
  Eigen::PartialPivLU<Mat> lu;
  bool factor(const double* a) {
    const Eigen::Map<const Mat> m(a, n, n);
    lu.compute(m);
    const auto d = lu.matrixLU().diagonal();
    for (int i = 0; i < n; ++i)
      if (d[i] == 0.0 || !std::isfinite(d[i])) return false;
    return true;
  }
  void solve(const double* b, double* x) const {
    Eigen::Map<Vec> xv(x, n);
    const Eigen::Map<const Vec> bv(b, n);
    xv = lu.solve(bv);
  }
};

static_assert(DenseLu<1>::kPanel == EIGEN_TUNE_TRIANGULAR_PANEL_WIDTH,
              "DenseLu reproduces Eigen's triangular-solve panels: keep the widths equal");

template <int N>
SUNLinearSolver make_dense_lu(SUNContext ctx) {
  if constexpr (N > 0) return DirectLs<DenseLu<N>>::create(ctx);
  else return nullptr;  // no fixed size: the integrator uses Eigen's dynamic LU
}

template <int N>
SUNLinearSolver make_eigen_lu(SUNContext ctx, int rows) {
  constexpr int kRows = N > 0 ? N : Eigen::Dynamic;
  return DirectLs<EigenLu<kRows>>::create(ctx, rows);
}

template <int N>
inline const FixedSizeKernels kTable{N, &install_vector<N>, &install_matrix, &make_dense_lu<N>,
                                     &make_eigen_lu<N>};

}  // namespace cvode_kernels

// The kernel table for N states (N >= 1), for CvodeIntegrator's last argument.
template <int N>
const FixedSizeKernels& fixed_size_kernels() {
  static_assert(N > 0, "a fixed state count is positive");
  return cvode_kernels::kTable<N>;
}

// The run-time-length table (what CvodeIntegrator uses when given none).
inline const FixedSizeKernels& dynamic_size_kernels() { return cvode_kernels::kTable<0>; }

}  // namespace ehsa::plant
