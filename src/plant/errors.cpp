#include "ehsa/plant/errors.hpp"

#include <cstdio>

namespace ehsa::plant {

std::string ParameterError::format(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

namespace {
std::string solver_message(const std::string& call, int flag, const std::string& flag_name,
                           double time_s, const std::vector<double>& state) {
  std::string msg = call + " failed with " + flag_name + " (" + std::to_string(flag) +
                    ") at t = " + ParameterError::format(time_s) + " s; state = [";
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (i) msg += ", ";
    msg += ParameterError::format(state[i]);
  }
  return msg + "]";
}
}  // namespace

SolverError::SolverError(std::string call, int flag, std::string flag_name, double time_s,
                         std::vector<double> state)
    : std::runtime_error(solver_message(call, flag, flag_name, time_s, state)),
      call_(std::move(call)), flag_(flag), flag_name_(std::move(flag_name)), time_s_(time_s),
      state_(std::move(state)) {}

}  // namespace ehsa::plant
