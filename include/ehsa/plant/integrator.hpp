#pragma once
// RAII wrapper of SUNDIALS CVODE (BDF, Newton, dense linear solver), in the style of the
// SUNDIALS examples and AMICI: one owner for the context and the CVODE memory (unique_ptr with
// a CVodeFree deleter), the state in an owned std::vector seen by CVODE through a non-owning
// serial N_Vector, static C trampolines forwarding to an OdeSystem, and every non-success flag
// turned into SolverError naming the call, the flag, the time and the state.
#include <memory>
#include <vector>

#include "ehsa/plant/errors.hpp"

namespace ehsa::plant {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int size() const = 0;
  // x' = f(t, x). Return false for a recoverable failure (CVODE retries with a smaller step).
  virtual bool rhs(double t, const double* x, double* xdot) = 0;
  // Column-major dense Jacobian df/dx (jac[col * n + row]). Only called if has_jacobian().
  virtual bool jacobian(double t, const double* x, double* jac) = 0;
  virtual bool has_jacobian() const = 0;
};

enum class LinearSolverKind { kEigenDense, kSundialsDense };

struct CvodeOptions {
  double rel_tol = 1.0e-5;
  std::vector<double> abs_tol;   ///< per state; size() entries
  int max_order = 5;
  long max_steps = 500;          ///< per advance_to() call
  double max_step_s = 0.0;       ///< 0 = no limit
  bool stab_lim_det = false;     ///< BDF stability limit detection
  double dgmax_lsetup = 0.3;     ///< relative gamma change that triggers a linear-solver setup
  LinearSolverKind linear_solver = LinearSolverKind::kEigenDense;  ///< both dense direct LU
  // Compiled replacements for the serial N_Vector and dense SUNMatrix kernels (the Debian
  // library is built at -O0) and, for kEigenDense at 15 states, DenseLu<15> in place of Eigen's
  // PartialPivLU: all bit-identical to what they replace; false keeps the library's kernels and
  // Eigen. Read at construction only.
  bool compiled_kernels = true;
};

struct CvodeStats {
  long steps = 0, rhs_evals = 0, jac_evals = 0, lin_setups = 0, rhs_evals_ls = 0;
  long error_test_failures = 0, nonlinear_failures = 0;
};

class CvodeIntegrator {
 public:
  CvodeIntegrator(OdeSystem& sys, const std::vector<double>& x0, double t0,
                  const CvodeOptions& opt);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Integrates to exactly t_stop (CVodeSetStopTime, so CVODE never steps past it).
  void advance_to(double t_stop);
  // Restart from a new state (after a discontinuity): CVodeReInit.
  void reinit(const std::vector<double>& x, double t);
  void set_options(const CvodeOptions& opt);  // tolerances, order, step limits
  const std::vector<double>& state() const { return x_; }
  double time_s() const { return t_; }
  CvodeStats stats() const;

 private:
  struct Impl;
  void check(int flag, const char* call) const;
  void check_ls(int flag, const char* call) const;

  OdeSystem& sys_;
  std::vector<double> x_;
  std::vector<double> abs_tol_;
  double t_ = 0.0;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ehsa::plant
