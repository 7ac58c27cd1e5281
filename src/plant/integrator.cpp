#include "ehsa/plant/integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#include <string>

#include "ehsa/plant/dense_lu.hpp"

namespace ehsa::plant {

namespace {

std::string flag_name(long flag, bool linear) {
  // Both return a malloc'ed string the caller frees (SUNDIALS 6 documentation).
  char* raw = linear ? CVodeGetLinReturnFlagName(flag) : CVodeGetReturnFlagName(flag);
  std::string name = raw ? raw : "UNKNOWN";
  std::free(raw);
  return name;
}

struct CvodeMemDeleter {
  void operator()(void* mem) const {
    if (mem) CVodeFree(&mem);
  }
};
struct ContextDeleter {
  void operator()(SUNContext ctx) const {
    if (ctx) SUNContext_Free(&ctx);
  }
};
struct NVectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinSolDeleter {
  void operator()(SUNLinearSolver ls) const { SUNLinSolFree(ls); }
};

// Dense direct SUNLinearSolver on Eigen's partial-pivoting LU. It factors the same dense
// SUNMatrix (column-major) CVODE's linear-solver interface builds, M = I - gamma J; for the
// plant's 15 states a fixed-size instantiation lets the compiler unroll and vectorise the
// factorisation and the per-Newton-iteration solves, which SUNDIALS' generic dense routines
// (column-pointer loops) spend most of the step time on.
template <int Rows>
struct EigenDenseLs {
  using Mat = Eigen::Matrix<double, Rows, Rows>;
  using Vec = Eigen::Matrix<double, Rows, 1>;
  explicit EigenDenseLs(int size) : n(size), lu(size) {}
  int n;
  Eigen::PartialPivLU<Mat> lu;
  long last_flag = 0;

  static EigenDenseLs& self(SUNLinearSolver s) { return *static_cast<EigenDenseLs*>(s->content); }
  static SUNLinearSolver_Type gettype(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
  static SUNLinearSolver_ID getid(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
  static int initialize(SUNLinearSolver) { return SUNLS_SUCCESS; }
  static int setup(SUNLinearSolver s, SUNMatrix a) {
    auto& me = self(s);
    const Eigen::Map<const Mat> m(SUNDenseMatrix_Data(a), me.n, me.n);
    me.lu.compute(m);
    // A zero pivot is a singular iteration matrix: recoverable, CVODE retries smaller steps.
    const auto d = me.lu.matrixLU().diagonal();
    for (int i = 0; i < me.n; ++i)
      if (d[i] == 0.0 || !std::isfinite(d[i])) return me.last_flag = SUNLS_LUFACT_FAIL, SUNLS_LUFACT_FAIL;
    return static_cast<int>(me.last_flag = SUNLS_SUCCESS);
  }
  static int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, realtype) {
    auto& me = self(s);
    Eigen::Map<Vec> xv(N_VGetArrayPointer(x), me.n);
    const Eigen::Map<const Vec> bv(N_VGetArrayPointer(b), me.n);
    xv = me.lu.solve(bv);
    return static_cast<int>(me.last_flag = SUNLS_SUCCESS);
  }
  static sunindextype lastflag(SUNLinearSolver s) { return self(s).last_flag; }
  static int free(SUNLinearSolver s) {
    if (!s) return 0;
    delete static_cast<EigenDenseLs*>(s->content);
    s->content = nullptr;
    SUNLinSolFreeEmpty(s);
    return 0;
  }
  static SUNLinearSolver create(SUNContext ctx, int n) {
    SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
    if (!s) return nullptr;
    s->ops->gettype = &gettype;
    s->ops->getid = &getid;
    s->ops->initialize = &initialize;
    s->ops->setup = &setup;
    s->ops->solve = &solve;
    s->ops->lastflag = &lastflag;
    s->ops->free = &free;
    s->content = new EigenDenseLs(n);
    return s;
  }
};

// ---------------------------------------------------------------------------------------------
// Compiled N_Vector and dense SUNMatrix kernels. Debian's SUNDIALS 6.4.1 is built without
// optimisation (its objects are -O0: every element of every vector operation goes through the
// stack), so on 15 states CVODE spent about 45 % of the plant's instructions in serial vector
// loops and dense copy/scale (callgrind, bench_plant.cpp). The operations below replace the
// ops-table entries of the state and tolerance vectors before CVODE clones them (clones copy the
// table), and of the Jacobian matrix and its clones. Each performs, element by element, exactly
// the IEEE operations of the library routine it replaces, in the same order, including the
// special cases of N_VLinearSum (c (x + y) is not c x + c y) and the sequential order of the
// weighted sum of squares (the compiler may not reassociate: no -ffast-math), so results are
// bit-identical; CvodeKernelsTest (tests/plant/test_plant_speed.cpp) checks it. The fused
// operations reproduce SUNDIALS' generic fallbacks (one scale then linear sums), which is what
// CVODE computes when the serial vector's fused operations are disabled, as they are by default.
namespace fast {

inline sunindextype len(N_Vector v) { return NV_LENGTH_S(v); }
inline realtype* dat(N_Vector v) { return NV_DATA_S(v); }

// body(i) for i = 0 .. n-1, in order.
template <class Body>
inline void each(sunindextype n, Body body) {
  for (sunindextype i = 0; i < n; ++i) body(i);
}

// At the plant's 15 states the loops below run as 7 explicit two-lane vector operations and
// one scalar (GCC vector extension: each lane is the same IEEE operation as the scalar code;
// the vectors only alias exactly, z == x or z == y, which load-then-store per pair handles).
// The auto-vectorised run-time-length loops spent as much on alias checks, peeling and
// epilogues as on the arithmetic.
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
#define EACH(expr_dst, expr) \
  each_n<Fixed>(n, [&](auto tag, sunindextype i) { using T = decltype(tag); st<T>(expr_dst + i, expr); })
#define L(p) ld<T>(p + i)
template <int Fixed>
void linear_sum_n(realtype a, realtype* xd, realtype b, realtype* yd, realtype* zd, bool zy, bool zx, sunindextype n) {
  // Dispatch in the library's order: the first matching case decides the arithmetic.
  if (b == 1.0 && zy) {  // y <- a x + y
    if (a == 1.0) EACH(yd, L(yd) + L(xd));
    else if (a == -1.0) EACH(yd, L(yd) - L(xd));
    else EACH(yd, L(yd) + a * L(xd));
    return;
  }
  if (a == 1.0 && zx) {  // x <- b y + x
    if (b == -1.0) EACH(xd, L(xd) - L(yd));
    else EACH(xd, L(xd) + b * L(yd));
    return;
  }
  if (a == 1.0 && b == 1.0) { EACH(zd, L(xd) + L(yd)); return; }
  if ((a == 1.0 && b == -1.0) || (a == -1.0 && b == 1.0)) {
    const realtype* p = a == 1.0 ? xd : yd;  // the +1 term
    const realtype* m = a == 1.0 ? yd : xd;  // the -1 term
    EACH(zd, L(p) - L(m));
    return;
  }
  if (a == 1.0 || b == 1.0) {
    const realtype c = a == 1.0 ? b : a;
    const realtype* v = a == 1.0 ? yd : xd;
    const realtype* w = a == 1.0 ? xd : yd;
    EACH(zd, c * L(v) + L(w));  // c v + w, w the unit term
    return;
  }
  if (a == -1.0 || b == -1.0) {
    const realtype c = a == -1.0 ? b : a;
    const realtype* v = a == -1.0 ? yd : xd;
    const realtype* w = a == -1.0 ? xd : yd;
    EACH(zd, c * L(v) - L(w));  // c v - w, w the -1 term
    return;
  }
  if (a == b) { EACH(zd, a * (L(xd) + L(yd))); return; }
  if (a == -b) { EACH(zd, a * (L(xd) - L(yd))); return; }
  EACH(zd, a * L(xd) + b * L(yd));
}
void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const sunindextype n = len(x);
  if (n == 15) linear_sum_n<15>(a, dat(x), b, dat(y), dat(z), z == y, z == x, n);
  else linear_sum_n<0>(a, dat(x), b, dat(y), dat(z), z == y, z == x, n);
}

void constant(realtype c, N_Vector z) {
  realtype* zd = dat(z);
  each(len(z), [&](sunindextype i) { zd[i] = c; });
}

void prod(N_Vector x, N_Vector y, N_Vector z) {
  const realtype* xd = dat(x);
  const realtype* yd = dat(y);
  realtype* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = xd[i] * yd[i]; });
}

void div(N_Vector x, N_Vector y, N_Vector z) {
  const realtype* xd = dat(x);
  const realtype* yd = dat(y);
  realtype* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = xd[i] / yd[i]; });
}

template <int Fixed>
void scale_n(realtype c, realtype* xd, realtype* zd, bool zx, sunindextype n) {
  if (zx) EACH(xd, L(xd) * c);
  else if (c == 1.0) EACH(zd, L(xd));
  else if (c == -1.0) EACH(zd, -L(xd));
  else EACH(zd, c * L(xd));
}

void scale(realtype c, N_Vector x, N_Vector z) {
  const sunindextype n = len(x);
  if (n == 15) scale_n<15>(c, dat(x), dat(z), z == x, n);
  else scale_n<0>(c, dat(x), dat(z), z == x, n);
}

#undef L
#undef EACH

void abs(N_Vector x, N_Vector z) {
  const realtype* xd = dat(x);
  realtype* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = std::fabs(xd[i]); });
}

void inv(N_Vector x, N_Vector z) {
  const realtype* xd = dat(x);
  realtype* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = 1.0 / xd[i]; });
}

void add_const(N_Vector x, realtype b, N_Vector z) {
  const realtype* xd = dat(x);
  realtype* zd = dat(z);
  each(len(x), [&](sunindextype i) { zd[i] = xd[i] + b; });
}

inline void add_in_order(realtype& sum, realtype v) { sum += v; }
inline void add_in_order(realtype& sum, V2 v) {
  sum += v[0];
  sum += v[1];
}

template <int Fixed>
realtype wsqr_sum_n(const realtype* xd, const realtype* wd, sunindextype n) {
  realtype sum = 0.0;
  each_n<Fixed>(n, [&](auto tag, sunindextype i) {
    using T = decltype(tag);
    const T p = ld<T>(xd + i) * ld<T>(wd + i);
    add_in_order(sum, p * p);  // squares lane-wise, their sum sequential: the library's order
  });
  return sum;
}

realtype wsqr_sum(N_Vector x, N_Vector w) {
  const sunindextype n = len(x);
  return n == 15 ? wsqr_sum_n<15>(dat(x), dat(w), n) : wsqr_sum_n<0>(dat(x), dat(w), n);
}

realtype wrms_norm(N_Vector x, N_Vector w) {
  const realtype s = wsqr_sum(x, w) / static_cast<realtype>(len(x));
  return s <= 0.0 ? 0.0 : std::sqrt(s);
}

realtype max_norm(N_Vector x) {
  const realtype* xd = dat(x);
  realtype m = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i)
    if (std::fabs(xd[i]) > m) m = std::fabs(xd[i]);
  return m;
}

realtype min(N_Vector x) {
  const realtype* xd = dat(x);
  realtype m = xd[0];
  for (sunindextype i = 1, n = len(x); i < n; ++i)
    if (xd[i] < m) m = xd[i];
  return m;
}

int linear_combination(int nvec, realtype* c, N_Vector* xs, N_Vector z) {
  scale(c[0], xs[0], z);
  for (int i = 1; i < nvec; ++i) linear_sum(c[i], xs[i], 1.0, z, z);
  return 0;
}

int scale_add_multi(int nvec, realtype* a, N_Vector x, N_Vector* ys, N_Vector* zs) {
  for (int i = 0; i < nvec; ++i) linear_sum(a[i], x, 1.0, ys[i], zs[i]);
  return 0;
}

void install(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = &linear_sum;
  o->nvconst = &constant;
  o->nvprod = &prod;
  o->nvdiv = &div;
  o->nvscale = &scale;
  o->nvabs = &abs;
  o->nvinv = &inv;
  o->nvaddconst = &add_const;
  o->nvwrmsnorm = &wrms_norm;
  o->nvwsqrsumlocal = &wsqr_sum;
  o->nvmaxnorm = &max_norm;
  o->nvmaxnormlocal = &max_norm;
  o->nvmin = &min;
  o->nvminlocal = &min;
  o->nvlinearcombination = &linear_combination;
  o->nvscaleaddmulti = &scale_add_multi;
}

// Dense SUNMatrix: column-major data of rows x cols, as SUNDenseMatrix lays it out.
inline sunindextype elements(SUNMatrix a) { return SM_LDATA_D(a); }

int mat_zero(SUNMatrix a) {
  realtype* d = SM_DATA_D(a);
  for (sunindextype k = 0, n = elements(a); k < n; ++k) d[k] = 0.0;
  return SUNMAT_SUCCESS;
}

int mat_copy(SUNMatrix a, SUNMatrix b) {  // b <- a
  if (SM_ROWS_D(a) != SM_ROWS_D(b) || SM_COLUMNS_D(a) != SM_COLUMNS_D(b))
    return SUNMAT_ILL_INPUT;
  const realtype* src = SM_DATA_D(a);
  realtype* dst = SM_DATA_D(b);
  for (sunindextype k = 0, n = elements(a); k < n; ++k) dst[k] = src[k];
  return SUNMAT_SUCCESS;
}

int mat_scale_add_i(realtype c, SUNMatrix a) {  // a <- c a + I: the product, then + 1 on the diagonal
  realtype* d = SM_DATA_D(a);
  const sunindextype rows = SM_ROWS_D(a);
  for (sunindextype k = 0, n = elements(a); k < n; ++k) d[k] *= c;
  for (sunindextype j = 0, cols = SM_COLUMNS_D(a); j < cols && j < rows; ++j) d[j * rows + j] += 1.0;
  return SUNMAT_SUCCESS;
}

void install(SUNMatrix a);

SUNMatrix mat_clone(SUNMatrix a) {  // CVODE's saved Jacobian is a clone: give it these kernels
  SUNMatrix b = SUNDenseMatrix(SM_ROWS_D(a), SM_COLUMNS_D(a), a->sunctx);
  if (b) install(b);
  return b;
}

void install(SUNMatrix a) {
  a->ops->zero = &mat_zero;
  a->ops->copy = &mat_copy;
  a->ops->scaleaddi = &mat_scale_add_i;
  a->ops->clone = &mat_clone;
}

}  // namespace fast

static_assert(DenseLu<15>::kPanel == EIGEN_TUNE_TRIANGULAR_PANEL_WIDTH,
              "DenseLu reproduces Eigen's triangular-solve panels: keep the widths equal");

// The same SUNLinearSolver on DenseLu<N>, Eigen's factorisation and solves reproduced with
// compile-time loop bounds (bit-identical, see dense_lu.hpp).
template <int N>
struct FixedDenseLs {
  DenseLu<N> lu;
  long last_flag = 0;

  static FixedDenseLs& self(SUNLinearSolver s) { return *static_cast<FixedDenseLs*>(s->content); }
  static SUNLinearSolver_Type gettype(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
  static SUNLinearSolver_ID getid(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
  static int initialize(SUNLinearSolver) { return SUNLS_SUCCESS; }
  static int setup(SUNLinearSolver s, SUNMatrix a) {
    auto& me = self(s);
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
    delete static_cast<FixedDenseLs*>(s->content);
    s->content = nullptr;
    SUNLinSolFreeEmpty(s);
    return 0;
  }
  static SUNLinearSolver create(SUNContext ctx) {
    SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
    if (!s) return nullptr;
    s->ops->gettype = &gettype;
    s->ops->getid = &getid;
    s->ops->initialize = &initialize;
    s->ops->setup = &setup;
    s->ops->solve = &solve;
    s->ops->lastflag = &lastflag;
    s->ops->free = &free;
    s->content = new FixedDenseLs();
    return s;
  }
};

SUNLinearSolver make_linear_solver(LinearSolverKind kind, N_Vector y, SUNMatrix a, SUNContext ctx,
                                   int n, bool compiled) {
  if (kind == LinearSolverKind::kSundialsDense) return SUNLinSol_Dense(y, a, ctx);
  if (n == 15) {
    if (compiled) return FixedDenseLs<15>::create(ctx);
    return EigenDenseLs<15>::create(ctx, n);
  }
  return EigenDenseLs<Eigen::Dynamic>::create(ctx, n);
}

}  // namespace

struct CvodeIntegrator::Impl {
  // Declaration order = reverse destruction order: CVODE memory first, the context last.
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> ctx;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorDeleter> y;       // view of x_
  std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorDeleter> abstol;  // view of abs_tol_
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> mat;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolDeleter> ls;
  std::unique_ptr<void, CvodeMemDeleter> mem;
  std::string last_message;  // CVODE's own text for the last error, appended to SolverError

  // Every vector CVODE hands back is the serial state vector or one of its clones, and the
  // matrix our dense one or its clone: read their data directly (SUNDIALS' accessor functions
  // are -O0 calls, twice per right-hand side).
  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* sys = static_cast<OdeSystem*>(user);
    return sys->rhs(t, NV_DATA_S(y), NV_DATA_S(ydot)) ? 0 : 1;
  }
  static int jac(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix j, void* user, N_Vector,
                 N_Vector, N_Vector) {
    auto* sys = static_cast<OdeSystem*>(user);
    return sys->jacobian(t, NV_DATA_S(y), SM_DATA_D(j)) ? 0 : 1;
  }
  static void err_handler(int /*code*/, const char* module, const char* function, char* msg,
                          void* data) {
    auto* self = static_cast<Impl*>(data);
    self->last_message = std::string(module) + "/" + function + ": " + msg;
  }
};

void CvodeIntegrator::check(int flag, const char* call) const {
  if (flag >= 0) return;
  std::string name = flag_name(flag, false);
  if (!impl_->last_message.empty()) name += " [" + impl_->last_message + "]";
  throw SolverError(call, flag, name, t_, x_);
}
void CvodeIntegrator::check_ls(int flag, const char* call) const {
  if (flag >= 0) return;
  throw SolverError(call, flag, flag_name(flag, true), t_, x_);
}

CvodeIntegrator::CvodeIntegrator(OdeSystem& sys, const std::vector<double>& x0, double t0,
                                 const CvodeOptions& opt)
    : sys_(sys), x_(x0), abs_tol_(opt.abs_tol), t_(t0), impl_(std::make_unique<Impl>()) {
  const auto n = static_cast<sunindextype>(x_.size());
  if (static_cast<int>(x_.size()) != sys.size() || abs_tol_.size() != x_.size())
    throw SolverError("CvodeIntegrator", -22, "CV_ILL_INPUT (state/tolerance size mismatch)", t0, x0);
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0 || !ctx)
    throw SolverError("SUNContext_Create", -1, "SUNDIALS context creation failed", t0, x0);
  impl_->ctx.reset(ctx);
  impl_->y.reset(N_VMake_Serial(n, x_.data(), ctx));
  impl_->abstol.reset(N_VMake_Serial(n, abs_tol_.data(), ctx));
  if (!impl_->y || !impl_->abstol) throw SolverError("N_VMake_Serial", -20, "CV_MEM_FAIL", t0, x0);
  if (opt.compiled_kernels) {  // before CVodeInit and CVodeSVtolerances clone them
    fast::install(impl_->y.get());
    fast::install(impl_->abstol.get());
  }
  impl_->mem.reset(CVodeCreate(CV_BDF, ctx));
  if (!impl_->mem) throw SolverError("CVodeCreate", -20, "CV_MEM_FAIL", t0, x0);
  void* mem = impl_->mem.get();
  check(CVodeSetErrHandlerFn(mem, &Impl::err_handler, impl_.get()), "CVodeSetErrHandlerFn");
  check(CVodeInit(mem, &Impl::rhs, t0, impl_->y.get()), "CVodeInit");
  check(CVodeSetUserData(mem, &sys_), "CVodeSetUserData");
  impl_->mat.reset(SUNDenseMatrix(n, n, ctx));
  if (!impl_->mat) throw SolverError("SUNDenseMatrix", -20, "CV_MEM_FAIL", t0, x0);
  if (opt.compiled_kernels) fast::install(impl_->mat.get());
  impl_->ls.reset(make_linear_solver(opt.linear_solver, impl_->y.get(), impl_->mat.get(), ctx,
                                     static_cast<int>(n), opt.compiled_kernels));
  if (!impl_->ls) throw SolverError("SUNLinSol_Dense", -20, "CV_MEM_FAIL", t0, x0);
  check_ls(CVodeSetLinearSolver(mem, impl_->ls.get(), impl_->mat.get()), "CVodeSetLinearSolver");
  if (sys_.has_jacobian()) check_ls(CVodeSetJacFn(mem, &Impl::jac), "CVodeSetJacFn");
  set_options(opt);
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::set_options(const CvodeOptions& opt) {
  void* mem = impl_->mem.get();
  if (opt.abs_tol.size() != abs_tol_.size())
    throw SolverError("CVodeSVtolerances", -22, "CV_ILL_INPUT (tolerance size)", t_, x_);
  std::copy(opt.abs_tol.begin(), opt.abs_tol.end(), abs_tol_.begin());  // N_Vector views abs_tol_
  check(CVodeSVtolerances(mem, opt.rel_tol, impl_->abstol.get()), "CVodeSVtolerances");
  check(CVodeSetMaxOrd(mem, opt.max_order), "CVodeSetMaxOrd");
  check(CVodeSetMaxNumSteps(mem, opt.max_steps), "CVodeSetMaxNumSteps");
  check(CVodeSetMaxStep(mem, opt.max_step_s), "CVodeSetMaxStep");
  check(CVodeSetStabLimDet(mem, opt.stab_lim_det ? SUNTRUE : SUNFALSE), "CVodeSetStabLimDet");
  check(CVodeSetDeltaGammaMaxLSetup(mem, opt.dgmax_lsetup), "CVodeSetDeltaGammaMaxLSetup");
}

void CvodeIntegrator::advance_to(double t_stop) {
  void* mem = impl_->mem.get();
  impl_->last_message.clear();
  check(CVodeSetStopTime(mem, t_stop), "CVodeSetStopTime");
  realtype t_ret = t_;
  const int flag = CVode(mem, t_stop, impl_->y.get(), &t_ret, CV_NORMAL);
  t_ = t_ret;
  check(flag, "CVode");
  t_ = t_stop;  // CV_TSTOP_RETURN lands on t_stop exactly
}

void CvodeIntegrator::reinit(const std::vector<double>& x, double t) {
  if (x.size() != x_.size()) throw SolverError("CVodeReInit", -22, "CV_ILL_INPUT (size)", t, x);
  std::copy(x.begin(), x.end(), x_.begin());  // the N_Vector views x_'s buffer
  t_ = t;
  check(CVodeReInit(impl_->mem.get(), t, impl_->y.get()), "CVodeReInit");
}

CvodeStats CvodeIntegrator::stats() const {
  void* mem = impl_->mem.get();
  CvodeStats s;
  long v = 0;
  if (CVodeGetNumSteps(mem, &v) == CV_SUCCESS) s.steps = v;
  if (CVodeGetNumRhsEvals(mem, &v) == CV_SUCCESS) s.rhs_evals = v;
  if (CVodeGetNumJacEvals(mem, &v) == CV_SUCCESS) s.jac_evals = v;
  if (CVodeGetNumLinSolvSetups(mem, &v) == CV_SUCCESS) s.lin_setups = v;
  if (CVodeGetNumLinRhsEvals(mem, &v) == CV_SUCCESS) s.rhs_evals_ls = v;
  if (CVodeGetNumErrTestFails(mem, &v) == CV_SUCCESS) s.error_test_failures = v;
  if (CVodeGetNumNonlinSolvConvFails(mem, &v) == CV_SUCCESS) s.nonlinear_failures = v;
  return s;
}

}  // namespace ehsa::plant
