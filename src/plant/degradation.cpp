#include "ehsa/plant/degradation.hpp"

#include <cmath>

#include "ehsa/plant/errors.hpp"

namespace ehsa::plant {

double profile_value(const ParameterProfile& prof, double t_s) {
  if (t_s <= prof.t0_s) return prof.from;
  if (t_s >= prof.t1_s) return prof.to;
  const double s = (t_s - prof.t0_s) / (prof.t1_s - prof.t0_s);
  if (prof.shape == kShapeExp) return prof.from * std::exp(s * std::log(prof.to / prof.from));
  return prof.from + (prof.to - prof.from) * s;
}

void reject_param_value(std::string_view path, double v, const ParamInfo& info) {
  throw ParameterError(std::string(path), v,
                       std::string(std::isfinite(v) ? "" : "finiteness, ") + "range [" +
                           ParameterError::format(info.min) + ", " +
                           ParameterError::format(info.max) + "] " + info.unit);
}

void check_profile_against(const ParameterProfile& prof, const ParamInfo& info) {
  const std::string lim = "range [" + ParameterError::format(info.min) + ", " +
                          ParameterError::format(info.max) + "] " + info.unit;
  for (double v : {prof.from, prof.to})
    if (!std::isfinite(v) || v < info.min || v > info.max)
      throw ParameterError(prof.path, v, "profile value " + lim);
  if (!std::isfinite(prof.t0_s) || !std::isfinite(prof.t1_s) || prof.t1_s < prof.t0_s)
    throw ParameterError(prof.path + ".t1_s", prof.t1_s,
                         "profile time order t1_s >= t0_s = " + ParameterError::format(prof.t0_s));
  if (prof.shape != kShapeLinear && prof.shape != kShapeExp)
    throw ParameterError(prof.path + ".shape", prof.shape, "enum index range [0, 1]");
  if (prof.shape == kShapeExp && !(prof.from > 0.0 && prof.to > 0.0))
    throw ParameterError(prof.path, prof.from <= 0.0 ? prof.from : prof.to,
                         "exp profile needs from > 0 and to > 0");
}

}  // namespace ehsa::plant
