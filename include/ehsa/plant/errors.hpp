#pragma once
// Typed errors of the plant (ARCHITECTURE.md: plant/sim errors are typed exceptions carrying
// the CVODE flag name or the parameter path). Apps turn them into one message and an exit code.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ehsa::plant {

// A parameter or input that is NaN/Inf, outside its physical range or inconsistent with
// another one. what() names the path, the value and the violated limit.
class ParameterError : public std::runtime_error {
 public:
  ParameterError(std::string path, double value, std::string limit)
      : std::runtime_error("parameter '" + path + "' = " + format(value) + " violates " + limit),
        path_(std::move(path)), value_(value) {}
  const std::string& path() const noexcept { return path_; }
  double value() const noexcept { return value_; }
  static std::string format(double v);

 private:
  std::string path_;
  double value_;
};

// A SUNDIALS call that did not return success. what() names the call, the flag name
// (CVodeGetReturnFlagName), the simulated time and the state vector.
class SolverError : public std::runtime_error {
 public:
  SolverError(std::string call, int flag, std::string flag_name, double time_s,
              std::vector<double> state);
  const std::string& call() const noexcept { return call_; }
  int flag() const noexcept { return flag_; }
  const std::string& flag_name() const noexcept { return flag_name_; }
  double time_s() const noexcept { return time_s_; }
  const std::vector<double>& state() const noexcept { return state_; }

 private:
  std::string call_;
  int flag_;
  std::string flag_name_;
  double time_s_;
  std::vector<double> state_;
};

}  // namespace ehsa::plant
