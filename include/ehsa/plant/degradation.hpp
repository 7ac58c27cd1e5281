#pragma once
// Progressive degradation (seed 000 section 3: "degradations are simulated by modifying those
// parameters"): a ParameterProfile moves one double field of a model's parameter struct,
// addressed by its field-table path (visit_params), from `from` to `to` over [t0_s, t1_s].
//
// Generic over the parameter struct: the field is found through the struct's own table
// (visit_params(p, v), found by argument-dependent lookup), once, when the profile is set
// (ParamField: a pointer and the field's range); a sampled plant then writes the value every
// sample and checks only that value's range (check_param_value).
#include <cmath>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "ehsa/plant/errors.hpp"
#include "ehsa/plant/param_table.hpp"

namespace ehsa::plant {

enum ProfileShape : int { kShapeLinear = 0, kShapeExp = 1 };
inline constexpr const char* kProfileShapeNames[] = {"linear", "exp"};

struct ParameterProfile {
  std::string path;           ///< visit_params path of a double field, e.g. "leakage.k1_m3_s_pa"
  double from = 0.0;          ///< value until t0_s (field unit)
  double to = 0.0;            ///< value from t1_s on (field unit)
  double t0_s = 0.0;          ///< start of the change (s, plant time)
  double t1_s = 0.0;          ///< end of the change (s), >= t0_s
  int shape = kShapeLinear;   ///< kShapeLinear, or kShapeExp: geometric from -> to (both > 0)
};

// Value of the profile at time t_s.
double profile_value(const ParameterProfile& prof, double t_s);

// A double field of a parameter struct and its table entry.
struct ParamField {
  double* field = nullptr;
  ParamInfo info{0.0, 0.0, "", ""};
};

// Throws the ParameterError of an out-of-range (or NaN) value of `path` (the message is built
// only here, off the per-sample path).
[[noreturn]] void reject_param_value(std::string_view path, double v, const ParamInfo& info);

// Per-sample range check of one field value: !(min <= v <= max) is "NaN or out of range".
inline void check_param_value(std::string_view path, double v, const ParamInfo& info) {
  if (!(v >= info.min && v <= info.max)) reject_param_value(path, v, info);
}

namespace detail {
struct FindDouble {
  std::string_view path;
  ParamField found;
  bool found_other_type = false;
  template <class T>
  void operator()(std::string_view p, T& f, const ParamInfo& i) {
    if (p != path) return;
    if constexpr (std::is_same_v<T, double>) {
      found.field = &f;
      found.info = i;
    } else {
      found_other_type = true;
    }
  }
};
}  // namespace detail

// The double field at `path` in p. Throws ParameterError if there is none or it is not a double.
template <class Params>
ParamField find_double_field(Params& p, std::string_view path) {
  detail::FindDouble finder{path, ParamField{}, false};
  visit_params(p, finder);
  if (finder.found_other_type)
    throw ParameterError(std::string(path), 0.0,
                         "profile target type (only double fields can follow a profile)");
  if (!finder.found.field) throw ParameterError(std::string(path), 0.0, "profile target (no such parameter)");
  return finder.found;
}

// The checks of a profile that need no parameter values: time order, shape, exp sign; and,
// against the field's table entry, from/to in range. Throws ParameterError.
void check_profile_against(const ParameterProfile& prof, const ParamInfo& info);

// check_profile_against() on the field `prof.path` of a Params (found in a default one).
template <class Params>
void check_profile_for(const ParameterProfile& prof) {
  Params scratch{};
  check_profile_against(prof, find_double_field(scratch, prof.path).info);
}

}  // namespace ehsa::plant
