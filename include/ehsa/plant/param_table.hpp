#pragma once
// The building blocks of a parameter field table (the EHSA's is visit_params() in
// ehsa/params.hpp; the helicopter's will be another): each field is visited as
//     v(std::string_view path, Field& field, const ParamInfo& info)
// with Field one of double, int, bool or ParamEnum (const variants from the const overload),
// and validation, YAML loading, --param overrides and degradation profiles all walk the table.
#include <string_view>

namespace ehsa::plant {

struct ParamInfo {
  double min;        ///< physically valid lower bound (inclusive)
  double max;        ///< physically valid upper bound (inclusive)
  const char* unit;  ///< SI unit string, "-" for dimensionless
  const char* tag;   ///< PHYSICS.md tag: "S", "R", "E" or "D"
};

// An enumerated field: the stored value is an index into names[0..count).
template <class Int>
struct BasicParamEnum {
  Int& value;
  const char* const* names;
  int count;
  const char* name() const { return (value >= 0 && value < count) ? names[value] : "?"; }
  // Index of `n` in names, or -1.
  int find(std::string_view n) const {
    for (int i = 0; i < count; ++i)
      if (n == names[i]) return i;
    return -1;
  }
};
using ParamEnum = BasicParamEnum<int>;
using ConstParamEnum = BasicParamEnum<const int>;

// Whether a field path lies in a group ("fluid." ...): how a model maps a path to what a change
// of it invalidates.
inline bool path_starts_with(std::string_view path, std::string_view prefix) {
  return path.substr(0, prefix.size()) == prefix;
}

namespace detail {

// ParamEnum for a mutable parameter struct P, ConstParamEnum for a const one.
template <class P>
struct EnumOf {
  using type = ParamEnum;
};
template <class P>
struct EnumOf<const P> {
  using type = ConstParamEnum;
};

}  // namespace detail

}  // namespace ehsa::plant
