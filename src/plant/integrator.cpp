#include "ehsa/plant/integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#ifdef EHSA_PLANT_HAVE_KLU
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <vector>

#include "ehsa/plant/cvode_kernels.hpp"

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

#ifdef EHSA_PLANT_HAVE_KLU
// Compiled replacements for the three sparse-matrix kernels CVODE's linear-solver interface
// calls per setup (zero, copy to and from the saved Jacobian, I - gamma J), installed on the
// KLU path's matrix and its clones like the dense ones (Debian's SUNDIALS is built at -O0: they
// were 14 % of BM_PlantHelicopter, perf). The same IEEE operations in the same order as
// sunmatrix_sparse.c of SUNDIALS 6.4, so every value is bit-identical; a copy into a smaller
// matrix and a scale-add on a pattern without its full diagonal fall back to the library's
// (which reallocate).
int sparse_zero(SUNMatrix a) {
  const sunindextype nnz = SM_NNZ_S(a), np = SM_NP_S(a);
  realtype* x = SM_DATA_S(a);
  sunindextype* iv = SM_INDEXVALS_S(a);
  sunindextype* ip = SM_INDEXPTRS_S(a);
  for (sunindextype i = 0; i < nnz; ++i) {
    x[i] = 0.0;
    iv[i] = 0;
  }
  for (sunindextype i = 0; i <= np; ++i) ip[i] = 0;
  return SUNMAT_SUCCESS;
}
int sparse_copy(SUNMatrix a, SUNMatrix b) {
  const sunindextype np = SM_NP_S(a), nz = SM_INDEXPTRS_S(a)[np];
  if (SM_NNZ_S(b) < nz || SM_NP_S(b) != np || SM_SPARSETYPE_S(a) != SM_SPARSETYPE_S(b)) return SUNMatCopy_Sparse(a, b);
  sparse_zero(b);
  const realtype* ax = SM_DATA_S(a);
  const sunindextype* ai = SM_INDEXVALS_S(a);
  const sunindextype* ap = SM_INDEXPTRS_S(a);
  realtype* bx = SM_DATA_S(b);
  sunindextype* bi = SM_INDEXVALS_S(b);
  sunindextype* bp = SM_INDEXPTRS_S(b);
  for (sunindextype i = 0; i < nz; ++i) {
    bx[i] = ax[i];
    bi[i] = ai[i];
  }
  for (sunindextype i = 0; i <= np; ++i) bp[i] = ap[i];
  return SUNMAT_SUCCESS;
}
int sparse_scale_add_i(realtype c, SUNMatrix a) {
  const sunindextype np = SM_NP_S(a);
  const sunindextype* ai = SM_INDEXVALS_S(a);
  const sunindextype* ap = SM_INDEXPTRS_S(a);
  realtype* ax = SM_DATA_S(a);
  const sunindextype diag = std::min(SM_ROWS_S(a), SM_COLUMNS_S(a));
  for (sunindextype j = 0; j < diag; ++j) {
    bool found = false;
    for (sunindextype i = ap[j]; i < ap[j + 1] && !found; ++i) found = ai[i] == j;
    if (!found) return SUNMatScaleAddI_Sparse(c, a);
  }
  for (sunindextype j = 0; j < np; ++j)
    for (sunindextype i = ap[j]; i < ap[j + 1]; ++i) {
      ax[i] *= c;
      if (ai[i] == j) ax[i] += 1.0;
    }
  return SUNMAT_SUCCESS;
}
void install_sparse(SUNMatrix a);
SUNMatrix sparse_clone(SUNMatrix a) {
  SUNMatrix b = SUNSparseMatrix(SM_ROWS_S(a), SM_COLUMNS_S(a), SM_NNZ_S(a), SM_SPARSETYPE_S(a), a->sunctx);
  if (b) install_sparse(b);
  return b;
}
void install_sparse(SUNMatrix a) {
  a->ops->zero = &sparse_zero;
  a->ops->copy = &sparse_copy;
  a->ops->scaleaddi = &sparse_scale_add_i;
  a->ops->clone = &sparse_clone;
}
#endif

SUNLinearSolver make_linear_solver(LinearSolverKind kind, N_Vector y, SUNMatrix a, SUNContext ctx,
                                   int n, bool compiled, const FixedSizeKernels& k) {
  if (kind == LinearSolverKind::kSundialsDense) return SUNLinSol_Dense(y, a, ctx);
#ifdef EHSA_PLANT_HAVE_KLU
  if (kind == LinearSolverKind::kKlu) return SUNLinSol_KLU(y, a, ctx);
#endif
  if (compiled && k.n == n) return k.dense_lu(ctx);
  // The reference: Eigen's LU at the table's fixed size (n = 0: dynamic).
  return k.eigen_lu(ctx, n);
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
  OdeSystem* sys = nullptr;
  SparsityPattern pattern;   // kKlu: the system's CSC pattern, written into the matrix per call

  // Every vector CVODE hands back is the serial state vector or one of its clones, and the
  // matrix our dense one or its clone: read their data directly (SUNDIALS' accessor functions
  // are -O0 calls, twice per right-hand side).
  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* sys = static_cast<Impl*>(user)->sys;
    return sys->rhs(t, NV_DATA_S(y), NV_DATA_S(ydot)) ? 0 : 1;
  }
  static int jac(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix j, void* user, N_Vector,
                 N_Vector, N_Vector) {
    auto* sys = static_cast<Impl*>(user)->sys;
    return sys->jacobian(t, NV_DATA_S(y), SM_DATA_D(j)) ? 0 : 1;
  }
#ifdef EHSA_PLANT_HAVE_KLU
  // CVODE zeroes the sparse matrix (values and indices) before every call: write the pattern,
  // then the values in its order.
  static int jac_sparse(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix j, void* user,
                        N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(user);
    const SparsityPattern& p = self->pattern;
    sunindextype* ptr = SM_INDEXPTRS_S(j);
    sunindextype* idx = SM_INDEXVALS_S(j);
    for (int c = 0; c <= p.n; ++c) ptr[c] = p.col_start[static_cast<std::size_t>(c)];
    for (int k = 0, nnz = p.nonzeros(); k < nnz; ++k) idx[k] = p.row_index[static_cast<std::size_t>(k)];
    return self->sys->sparse_jacobian(t, NV_DATA_S(y), SM_DATA_S(j)) ? 0 : 1;
  }
#endif
  static void err_handler(int /*code*/, const char* module, const char* function, char* msg,
                          void* data) {
    auto* self = static_cast<Impl*>(data);
    self->last_message = std::string(module) + "/" + function + ": " + msg;
  }
};

bool klu_available() {
#ifdef EHSA_PLANT_HAVE_KLU
  return true;
#else
  return false;
#endif
}

int SparsityPattern::find(int row, int col) const {
  if (col < 0 || col >= n) return -1;
  const auto c = static_cast<std::size_t>(col);
  for (int k = col_start[c]; k < col_start[c + 1]; ++k)
    if (row_index[static_cast<std::size_t>(k)] == row) return k;
  return -1;
}

bool SparsityPattern::well_formed() const {
  if (n <= 0 || col_start.size() != static_cast<std::size_t>(n) + 1 || col_start[0] != 0) return false;
  if (row_index.size() != static_cast<std::size_t>(nonzeros())) return false;
  for (std::size_t c = 0; c < static_cast<std::size_t>(n); ++c) {
    if (col_start[c + 1] < col_start[c]) return false;
    for (int k = col_start[c]; k < col_start[c + 1]; ++k) {
      const int r = row_index[static_cast<std::size_t>(k)];
      if (r < 0 || r >= n) return false;
      if (k > col_start[c] && r <= row_index[static_cast<std::size_t>(k) - 1]) return false;
    }
  }
  return true;
}

bool SparsityPattern::has_diagonal() const {
  for (int i = 0; i < n; ++i)
    if (find(i, i) < 0) return false;
  return true;
}

SparsityPattern SparsityPattern::from_dense_mask(int n, const std::vector<char>& mask) {
  SparsityPattern p;
  p.n = n;
  p.col_start.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < n; ++r)
      if (r == c || mask[static_cast<std::size_t>(c) * static_cast<std::size_t>(n) + static_cast<std::size_t>(r)])
        p.row_index.push_back(r);
    p.col_start[static_cast<std::size_t>(c) + 1] = static_cast<int>(p.row_index.size());
  }
  return p;
}

SparsityPattern SparsityPattern::dense(int n) {
  return from_dense_mask(n, std::vector<char>(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 1));
}

CvodeOptions make_cvode_options(const IntegratorParams& g, const double* state_scale, int n) {
  CvodeOptions o;
  o.rel_tol = g.rel_tol;
  o.abs_tol.assign(state_scale, state_scale + n);
  for (auto& v : o.abs_tol) v *= g.abs_tol_fraction;
  o.max_order = g.max_order;
  o.max_steps = g.max_steps_per_sample;
  o.max_step_s = g.max_step_s;
  o.stab_lim_det = g.stability_limit_detection;
  o.dgmax_lsetup = g.lsetup_gamma_tolerance;
  o.linear_solver = g.linear_solver == kLinSolSundialsDense ? LinearSolverKind::kSundialsDense
                                                            : LinearSolverKind::kEigenDense;
  return o;
}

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
                                 const CvodeOptions& opt, const FixedSizeKernels* fixed)
    : sys_(sys), x_(x0), abs_tol_(opt.abs_tol), t_(t0), kind_(opt.linear_solver),
      impl_(std::make_unique<Impl>()) {
  const auto n = static_cast<sunindextype>(x_.size());
  if (static_cast<int>(x_.size()) != sys.size() || abs_tol_.size() != x_.size())
    throw SolverError("CvodeIntegrator", -22, "CV_ILL_INPUT (state/tolerance size mismatch)", t0, x0);
  if (fixed && fixed->n != sys.size())
    throw SolverError("CvodeIntegrator", -22,
                      "CV_ILL_INPUT (kernels for " + std::to_string(fixed->n) + " states, system has " +
                          std::to_string(sys.size()) + ")",
                      t0, x0);
  const FixedSizeKernels& kernels = fixed ? *fixed : dynamic_size_kernels();
  impl_->sys = &sys_;
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0 || !ctx)
    throw SolverError("SUNContext_Create", -1, "SUNDIALS context creation failed", t0, x0);
  impl_->ctx.reset(ctx);
  impl_->y.reset(N_VMake_Serial(n, x_.data(), ctx));
  impl_->abstol.reset(N_VMake_Serial(n, abs_tol_.data(), ctx));
  if (!impl_->y || !impl_->abstol) throw SolverError("N_VMake_Serial", -20, "CV_MEM_FAIL", t0, x0);
  if (opt.compiled_kernels) {  // before CVodeInit and CVodeSVtolerances clone them
    kernels.install_vector(impl_->y.get());
    kernels.install_vector(impl_->abstol.get());
  }
  impl_->mem.reset(CVodeCreate(CV_BDF, ctx));
  if (!impl_->mem) throw SolverError("CVodeCreate", -20, "CV_MEM_FAIL", t0, x0);
  void* mem = impl_->mem.get();
  check(CVodeSetErrHandlerFn(mem, &Impl::err_handler, impl_.get()), "CVodeSetErrHandlerFn");
  check(CVodeInit(mem, &Impl::rhs, t0, impl_->y.get()), "CVodeInit");
  check(CVodeSetUserData(mem, impl_.get()), "CVodeSetUserData");
  if (opt.linear_solver == LinearSolverKind::kKlu) {
#ifdef EHSA_PLANT_HAVE_KLU
    if (!sys_.has_sparse_jacobian())
      throw SolverError("SUNLinSol_KLU", -22, "CV_ILL_INPUT (KLU needs the system's sparse Jacobian)", t0, x0);
    impl_->pattern = sys_.jacobian_pattern();
    const SparsityPattern& p = impl_->pattern;
    if (p.n != sys.size() || !p.well_formed() || !p.has_diagonal())
      throw SolverError("SUNSparseMatrix", -22,
                        "CV_ILL_INPUT (Jacobian pattern: n x n CSC, sorted rows, full diagonal)", t0, x0);
    impl_->mat.reset(SUNSparseMatrix(n, n, p.nonzeros(), CSC_MAT, ctx));
    if (!impl_->mat) throw SolverError("SUNSparseMatrix", -20, "CV_MEM_FAIL", t0, x0);
    if (opt.compiled_kernels) install_sparse(impl_->mat.get());
#else
    throw SolverError("SUNLinSol_KLU", -22, "CV_ILL_INPUT (built without sunlinsol_klu)", t0, x0);
#endif
  } else {
    impl_->mat.reset(SUNDenseMatrix(n, n, ctx));
    if (!impl_->mat) throw SolverError("SUNDenseMatrix", -20, "CV_MEM_FAIL", t0, x0);
    if (opt.compiled_kernels) kernels.install_matrix(impl_->mat.get());
  }
  impl_->ls.reset(make_linear_solver(opt.linear_solver, impl_->y.get(), impl_->mat.get(), ctx,
                                     static_cast<int>(n), opt.compiled_kernels, kernels));
  if (!impl_->ls) throw SolverError("SUNLinSol", -20, "CV_MEM_FAIL", t0, x0);
  check_ls(CVodeSetLinearSolver(mem, impl_->ls.get(), impl_->mat.get()), "CVodeSetLinearSolver");
#ifdef EHSA_PLANT_HAVE_KLU
  if (opt.linear_solver == LinearSolverKind::kKlu)
    check_ls(CVodeSetJacFn(mem, &Impl::jac_sparse), "CVodeSetJacFn");
  else
#endif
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
  if (flag < 0) {
    // Name the state that limits the step: the largest weighted local error estimate
    // (CVodeGetEstLocalErrors x CVodeGetErrWeights) and the last step size, so a failure report
    // points at a component, not only at a time. The failure path may allocate.
    const sunindextype n = static_cast<sunindextype>(x_.size());
    std::vector<double> ele(x_.size()), ewt(x_.size());
    N_Vector ve = N_VMake_Serial(n, ele.data(), impl_->ctx.get());
    N_Vector vw = N_VMake_Serial(n, ewt.data(), impl_->ctx.get());
    realtype h_last = 0.0;
    if (ve && vw && CVodeGetEstLocalErrors(mem, ve) == CV_SUCCESS && CVodeGetErrWeights(mem, vw) == CV_SUCCESS &&
        CVodeGetLastStep(mem, &h_last) == CV_SUCCESS) {
      std::size_t worst = 0;
      for (std::size_t i = 1; i < ele.size(); ++i)
        if (std::fabs(ele[i] * ewt[i]) > std::fabs(ele[worst] * ewt[worst])) worst = i;
      char buf[160];
      std::snprintf(buf, sizeof buf, "; last step %.3g s, largest weighted local error at state %zu (%.3g)",
                    h_last, worst, ele[worst] * ewt[worst]);
      impl_->last_message += buf;
    }
    if (ve) N_VDestroy(ve);
    if (vw) N_VDestroy(vw);
  }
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
