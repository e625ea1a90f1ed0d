// The one JSON encoding of doubles that must read back exactly (unit files):
// a finite double is a JSON number (nlohmann writes the shortest text that
// reads back as the same double); NaN and the infinities, which JSON has no
// numbers for, are the strings "nan", "inf" and "-inf" (the spelling of the
// CSV files, core/format.h). summary.json does not use it: there a null
// marks a statistic that is undefined (e.g. a standard error of one trial).
#pragma once

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace tadell {

inline nlohmann::json JsonNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

// Throws std::runtime_error for a string other than the three above, and
// nlohmann's type_error for anything that is neither number nor string.
inline double NumberFromJson(const nlohmann::json& j) {
  if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    throw std::runtime_error("bad number '" + s + "'");
  }
  return j.get<double>();
}

}  // namespace tadell
