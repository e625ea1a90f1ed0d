// Across-trial statistics (SPEC section 5, "Statistics"): mean and standard
// error with ddof = 1, a percentile-bootstrap interval of the mean, and a
// paired comparison of two methods across trials.
//
// Every rule below is stated exactly (order of summation included) because
// scripts/check_summary.py re-implements it in pure Python and must get the
// same doubles: sums run left to right from 0.0, nothing is reassociated.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/rng.h"

namespace tadell {

struct MeanSe {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double se = std::numeric_limits<double>::quiet_NaN();  // NaN with fewer than 2 values
  int n = 0;
};

// mean = (sum_i v_i) / n; se = sqrt(sum_i (v_i - mean)^2 / (n - 1)) / sqrt(n).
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
    out.se = std::sqrt(ss / static_cast<double>(v.size() - 1)) /
             std::sqrt(static_cast<double>(v.size()));
  }
  return out;
}

// (Not domains/domain.h's Interval, which is a parameter range.)
struct ConfidenceInterval {
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
};

// Percentile bootstrap of the mean. For b = 0..B-1 (B = resamples): draw n
// indices j = rng.UniformInt(n), one after the other, and take
// m_b = (v[j_1] + ... + v[j_n]) / n (summed in draw order from 0.0). Sort
// m_0..m_{B-1} ascending into m_(0) <= ... <= m_(B-1); with
// k = floor((B - 1) * (1 - level) / 2 + 1e-9) (in doubles, in that order; the
// 1e-9 keeps e.g. B = 101, level = 0.8 at k = 10 despite 1 - 0.8 < 0.2), the
// interval is [m_(k), m_(B-1-k)]: the k-th smallest and k-th largest
// resample mean (B = 2000, level 0.95: k = 49, [m_(49), m_(1950)]).
// Symmetric in k, so negating the data negates and swaps the bounds exactly.
// NaN bounds with fewer than 2 values or any non-finite value (then no draws
// are made). Throws std::invalid_argument unless resamples >= 1 and
// 0 < level < 1.
ConfidenceInterval BootstrapMeanInterval(const std::vector<double>& v, Rng& rng, int resamples,
                                         double level);

// Up to this many pairs the sign-flip p-value enumerates all 2^n patterns.
inline constexpr int kSignFlipExactMaxN = 20;
// Random sign patterns of the Monte Carlo sign-flip test (n > kSignFlipExactMaxN).
inline constexpr int kSignFlipSamples = 10000;
// Absolute tolerance of "as extreme as observed" in the sign-flip test, so
// patterns tied with the observed one in exact arithmetic count as ties.
inline constexpr double kSignFlipTolerance = 1e-12;

// A paired comparison of a and b across trials, on d_i = a_i - b_i.
struct PairedTest {
  int n = 0;                                               // pairs
  double mean = std::numeric_limits<double>::quiet_NaN();  // mean of d (ComputeMeanSe)
  double se = std::numeric_limits<double>::quiet_NaN();    // s.e. of d, ddof = 1
  double t = std::numeric_limits<double>::quiet_NaN();     // mean / se; NaN unless se > 0
  double t_p = std::numeric_limits<double>::quiet_NaN();   // two-sided Student-t p, df = n - 1
  int wins = 0;                                            // #{d_i > 0}
  int losses = 0;                                          // #{d_i < 0}
  double sign_flip_p = std::numeric_limits<double>::quiet_NaN();  // two-sided; NaN if n = 0
  bool sign_flip_exact = true;          // all 2^n patterns (else Monte Carlo)
  std::int64_t sign_flip_patterns = 0;  // patterns counted: 2^n, or kSignFlipSamples
};

// d_i = a_i - b_i (a and b of equal size, else std::invalid_argument).
// Sign-flip permutation test of mean(d) = 0, two-sided. With
// thr = |mean(d)| - kSignFlipTolerance, a pattern s in {+1,-1}^n counts when
// |mean_s| >= thr (every pattern counts if thr <= 0, e.g. all d_i = 0).
//  - n <= kSignFlipExactMaxN (exact): p = #{counting patterns} / 2^n over all
//    2^n patterns, the observed one included. With h = floor(n / 2), a
//    pattern's mean is mean_s = (A + B) / n, A = s_0 d_0 + ... + s_{h-1} d_{h-1}
//    and B = s_h d_h + ... + s_{n-1} d_{n-1}, each summed left to right from
//    0.0 (so the 2^n count is a sort and binary searches over the 2^h and
//    2^(n-h) half sums, not 2^n sums).
//  - n > kSignFlipExactMaxN (Monte Carlo, from `rng`): M = kSignFlipSamples
//    patterns; each draws ceil(n / 64) words w_0, w_1, ... = rng.NextU64()
//    and s_i = -1 iff bit (i mod 64) of w_{floor(i / 64)} is set;
//    mean_s = (s_0 d_0 + ... + s_{n-1} d_{n-1}) / n summed left to right;
//    p = (1 + #{counting patterns}) / (M + 1).
// The overload without an Rng uses Rng::ForStream(0, {StreamLabel("sign_flip")}).
PairedTest PairedCompare(const std::vector<double>& a, const std::vector<double>& b, Rng& rng);
PairedTest PairedCompare(const std::vector<double>& a, const std::vector<double>& b);

// The regularised incomplete beta function I_x(a, b), a, b > 0, 0 <= x <= 1
// (the continued fraction of DLMF section 8.17(v), evaluated by the modified
// Lentz method; the symmetry I_x(a, b) = 1 - I_{1-x}(b, a) where that
// converges faster).
double RegularizedIncompleteBeta(double a, double b, double x);

// Two-sided p-value of Student's t with df > 0 degrees of freedom:
// P(|T| >= |t|) = I_{df / (df + t^2)}(df / 2, 1 / 2). NaN if t is NaN.
double StudentTTwoSidedP(double t, double df);

}  // namespace tadell
