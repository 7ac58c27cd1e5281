#include "ehsa/plant/degradation.hpp"

#include <cmath>
#include <type_traits>

#include "ehsa/plant/errors.hpp"

namespace ehsa::plant {

double profile_value(const ParameterProfile& prof, double t_s) {
  if (t_s <= prof.t0_s) return prof.from;
  if (t_s >= prof.t1_s) return prof.to;
  const double s = (t_s - prof.t0_s) / (prof.t1_s - prof.t0_s);
  if (prof.shape == kShapeExp) return prof.from * std::exp(s * std::log(prof.to / prof.from));
  return prof.from + (prof.to - prof.from) * s;
}

namespace {
// Finds the double field at `path`; returns its info through `info_out`.
struct FindDouble {
  std::string_view path;
  double* field = nullptr;
  ParamInfo info{0.0, 0.0, "", ""};
  bool found_other_type = false;
  template <class T>
  void operator()(std::string_view p, T& f, const ParamInfo& i) {
    if (p != path) return;
    if constexpr (std::is_same_v<T, double>) {
      field = &f;
      info = i;
    } else {
      found_other_type = true;
    }
  }
};
}  // namespace

void check_profile(const ParameterProfile& prof) {
  EhsaParams scratch;
  FindDouble finder{prof.path};
  visit_params(scratch, finder);
  if (finder.found_other_type)
    throw ParameterError(prof.path, 0.0, "profile target type (only double fields can follow a profile)");
  if (!finder.field) throw ParameterError(prof.path, 0.0, "profile target (no such parameter)");
  const std::string lim = "range [" + ParameterError::format(finder.info.min) + ", " +
                          ParameterError::format(finder.info.max) + "] " + finder.info.unit;
  for (double v : {prof.from, prof.to})
    if (!std::isfinite(v) || v < finder.info.min || v > finder.info.max)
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

void apply_profiles(EhsaParams& p, const std::vector<ParameterProfile>& profiles, double t_s) {
  for (const auto& prof : profiles) {
    FindDouble finder{prof.path};
    visit_params(p, finder);
    if (!finder.field) throw ParameterError(prof.path, 0.0, "profile target (no such parameter)");
    *finder.field = profile_value(prof, t_s);
  }
}

}  // namespace ehsa::plant
