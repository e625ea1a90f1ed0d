// Number formatting for result files: the shortest decimal that reads back
// as the same double (std::to_chars), so files are exact, compact and
// byte-identical for identical numbers.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace tadell {

inline void AppendDouble(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
    return;
  }
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, end);
}

// `v` with `digits` decimals ("%.*f"), "nan" for NaN: for tables people read.
inline std::string FormatFixed(double v, int digits) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

inline std::string FormatDouble(double v) {
  std::string s;
  AppendDouble(s, v);
  return s;
}

}  // namespace tadell
