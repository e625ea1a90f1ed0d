// Options structs described once, read, checked and written by visitors.
//
// Every options struct (Ceres' Options: in-class defaults, a comment on every
// field) has
//
//   template <class V> void Visit(V& v) {
//     v("sigma", sigma, "policy noise standard deviation", Positive());
//     v("learner", learner, "base learner", OneOf({"enac", "reinforce"}));
//     v("hessian", hessian, "Hessian form", Choice());  // an enum, core/enum_names.h
//     v("pg", pg, "policy-gradient settings");  // nested options struct
//   }
//
// and the same description drives the YAML reader (types, ranges, unknown
// keys, with file, line and column), the writer of the resolved config and
// the documentation of the keys. See loader.h.
#pragma once

#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/enum_names.h"

namespace tadell::config {

// A numeric range; open ends exclude the bound.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool Contains(double v) const {
    if (std::isnan(v)) return false;
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
  }
  std::string Describe() const {
    std::ostringstream os;
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && has_hi)
      os << "in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    else if (has_lo)
      os << (lo_open ? "> " : ">= ") << lo;
    else if (has_hi)
      os << (hi_open ? "< " : "<= ") << hi;
    else
      os << "finite";
    return os.str();
  }
};

inline Range Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Range NonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
inline Range AtLeast(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), false, false};
}
inline Range Between(double lo, double hi) { return {lo, hi, false, false}; }
inline Range AnyNumber() { return {}; }

// The allowed values of a string option.
struct OneOf {
  std::vector<std::string> values;
  bool Contains(const std::string& v) const {
    for (const auto& a : values)
      if (a == v) return true;
    return false;
  }
  std::string Describe() const {
    std::string out;
    for (const auto& a : values) out += (out.empty() ? "" : ", ") + a;
    return out;
  }
};

// A closed set of choices: the field is an enum with an EnumNames table
// (core/enum_names.h), written and read as its names, with the same checks
// and messages as OneOf of those names. Open sets (registry names, which
// grow with every registration) stay strings with OneOf.
struct Choice {};

// A string with no constraint beyond being a string (names, paths).
struct AnyString {};

// A run's name, which names its results directory results/<name>/: a
// string that RunNameProblem accepts (loader.h), checked where it is read so
// that `validate` and `run` refuse the same names with the same location.
struct RunName {};

// A list of names each of which must be one of `allowed`.
struct EachOneOf {
  std::vector<std::string> values;
};

// A number or the word `auto` (e.g. TaDeLL's rho).
struct AutoNumber {
  bool is_auto = true;
  double value = 0.0;
};

// An options struct: anything with a Visit(visitor) member template.
template <class T>
concept Visitable = requires(T t, int& v) {
  t.Visit(v);
};

}  // namespace tadell::config
