#pragma once
// Test rig: the servo-valve component alone, its load ports held at fixed pressures and its
// amplifier input a function of time, integrated by the plant's own CVODE wrapper.
#include <cmath>
#include <functional>
#include <vector>

#include "ehsa/plant/components/servovalve.hpp"
#include "ehsa/plant/ehsa/params.hpp"
#include "ehsa/plant/integrator.hpp"

namespace ehsa::plant::test {

class ValveRig : public OdeSystem {
 public:
  explicit ValveRig(const ServoValveParams& s, double ps = 20.7e6, double pr = 0.4e6,
                    double temp_k = 313.15) {
    FluidParams f;
    fs_ = make_fluid_state(f, temp_k, 0.5 * (ps + pr));
    c_ = make_servovalve_const(s, fs_, ps, pr, temp_k);
    ps_ = ps;
    pr_ = pr;
    p1_ = p2_ = 0.5 * (ps + pr);
  }
  void set_ports(double p1, double p2) { p1_ = p1; p2_ = p2; }
  void set_current(std::function<double(double)> i) { current_ = std::move(i); }
  const ServoValveConst& constants() const { return c_; }
  const FluidState& fluid() const { return fs_; }
  double supply_pa() const { return ps_; }
  double return_pa() const { return pr_; }

  int size() const override { return ServoValveState::kCount; }
  bool rhs(double t, const double* x, double* dx) override {
    ServoValveFlows<double> f;
    servovalve_rhs(c_, current_(t), x, ps_, pr_, p1_, p2_, dx, f);
    return true;
  }
  bool jacobian(double, const double*, double*) override { return false; }
  bool has_jacobian() const override { return false; }
  ServoValveFlows<double> flows(double t, const std::vector<double>& x) const {
    double dx[ServoValveState::kCount];
    ServoValveFlows<double> f;
    servovalve_rhs(c_, current_(t), x.data(), ps_, pr_, p1_, p2_, dx, f);
    return f;
  }

  // Valve at null, pilot pressures balanced.
  std::vector<double> null_state() const {
    std::vector<double> x(ServoValveState::kCount, 0.0);
    x[ServoValveState::kPa] = x[ServoValveState::kPb] = pilot_null_pressure_pa(c_, ps_, pr_);
    return x;
  }
  static CvodeOptions tight() {
    CvodeOptions o;
    o.abs_tol = {1e-12, 1e-12, 1e-9, 1e-2, 1e-2, 1e-13, 1e-10};
    o.rel_tol = 1e-9;
    o.max_steps = 1000000;
    return o;
  }

 private:
  FluidState fs_;
  ServoValveConst c_;
  double ps_ = 0.0, pr_ = 0.0, p1_ = 0.0, p2_ = 0.0;
  std::function<double(double)> current_ = [](double) { return 0.0; };
};

}  // namespace ehsa::plant::test
