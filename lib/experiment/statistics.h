// Across-trial statistics (SPEC section 5): mean and standard error with
// ddof = 1.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

namespace tadell {

struct MeanSe {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double se = std::numeric_limits<double>::quiet_NaN();  // NaN with fewer than 2 values
  int n = 0;
};

inline MeanSe ComputeMeanSe(const std::vector<double>& v) {
  MeanSe out;
  out.n = static_cast<int>(v.size());
  if (v.empty()) return out;
  double sum = 0;
  for (double x : v) sum += x;
  out.mean = sum / static_cast<double>(v.size());
  if (v.size() >= 2) {
    double ss = 0;
    for (double x : v) ss += (x - out.mean) * (x - out.mean);
    out.se = std::sqrt(ss / static_cast<double>(v.size() - 1)) / std::sqrt(static_cast<double>(v.size()));
  }
  return out;
}

}  // namespace tadell
