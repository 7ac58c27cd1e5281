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
#include <type_traits>
#include <string>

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

SUNLinearSolver make_linear_solver(LinearSolverKind kind, N_Vector y, SUNMatrix a, SUNContext ctx,
                                   int n) {
  if (kind == LinearSolverKind::kSundialsDense) return SUNLinSol_Dense(y, a, ctx);
  if (n == 15) return EigenDenseLs<15>::create(ctx, n);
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

  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* sys = static_cast<OdeSystem*>(user);
    return sys->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : 1;
  }
  static int jac(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix j, void* user, N_Vector,
                 N_Vector, N_Vector) {
    auto* sys = static_cast<OdeSystem*>(user);
    return sys->jacobian(t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(j)) ? 0 : 1;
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
  impl_->mem.reset(CVodeCreate(CV_BDF, ctx));
  if (!impl_->mem) throw SolverError("CVodeCreate", -20, "CV_MEM_FAIL", t0, x0);
  void* mem = impl_->mem.get();
  check(CVodeSetErrHandlerFn(mem, &Impl::err_handler, impl_.get()), "CVodeSetErrHandlerFn");
  check(CVodeInit(mem, &Impl::rhs, t0, impl_->y.get()), "CVodeInit");
  check(CVodeSetUserData(mem, &sys_), "CVodeSetUserData");
  impl_->mat.reset(SUNDenseMatrix(n, n, ctx));
  if (!impl_->mat) throw SolverError("SUNDenseMatrix", -20, "CV_MEM_FAIL", t0, x0);
  impl_->ls.reset(make_linear_solver(opt.linear_solver, impl_->y.get(), impl_->mat.get(), ctx,
                                     static_cast<int>(n)));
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
