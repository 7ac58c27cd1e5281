#pragma once
// Progressive degradation (seed 000 section 3: "degradations are simulated by modifying those
// parameters"): a ParameterProfile moves one double field of EhsaParams, addressed by its
// visit_params path, from `from` to `to` over [t0_s, t1_s].
#include <string>
#include <vector>

#include "ehsa/plant/params.hpp"

namespace ehsa::plant {

struct ParameterProfile {
  std::string path;           ///< visit_params path of a double field, e.g. "leakage.k1_m3_s_pa"
  double from = 0.0;          ///< value until t0_s (field unit)
  double to = 0.0;            ///< value from t1_s on (field unit)
  double t0_s = 0.0;          ///< start of the change (s, plant time)
  double t1_s = 0.0;          ///< end of the change (s), >= t0_s
  int shape = kShapeLinear;   ///< kShapeLinear, or kShapeExp: geometric from -> to (both > 0)
};
inline constexpr const char* kProfileShapeNames[] = {"linear", "exp"};

// Value of the profile at time t_s.
double profile_value(const ParameterProfile& prof, double t_s);

// Throws ParameterError if the path is unknown or not a double field, the times are not
// ordered, exp is used with non-positive values, or from/to lie outside the field's range.
void check_profile(const ParameterProfile& prof);

// Writes every profile's value at t_s into p (through visit_params). Does not validate p.
void apply_profiles(EhsaParams& p, const std::vector<ParameterProfile>& profiles, double t_s);

}  // namespace ehsa::plant
