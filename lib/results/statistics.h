// Across-trial statistics (docs/method.md, section 7): mean and standard
// error with ddof = 1, a percentile-bootstrap interval of the mean, a paired
// comparison of two methods across trials, and rliable's aggregates over
// per-(trial, task) scores (interquartile mean, median, probability of
// improvement) with a bootstrap over trials.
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

// --- Aggregates over per-(trial, task) scores (Agarwal et al. 2021, "Deep RL
// at the edge of the statistical precipice"; their library rliable). A score
// is one number per (trial, task) of a method (results.h says which); the
// trials are the independent units (each draws its own tasks and trains its
// own learners), so the bootstrap below resamples whole trials.

// The interquartile mean, rliable's IQM: scipy.stats.trim_mean(v, 0.25).
// Sort v ascending into v_(0) <= ... <= v_(n-1), cut c = int(0.25 n) =
// floor(n / 4) values from each end and average the n - 2c left:
// (v_(c) + ... + v_(n-1-c)) / (n - 2c), summed in ascending order from 0.0
// (numpy's mean sums pairwise, so scipy may differ in the last bits). n = 1,
// 2, 3: the plain mean; n = 4: the middle 2; n = 5: the middle 3; n = 8: the
// middle 4. NaN if v is empty or holds a NaN.
double InterquartileMean(std::vector<double> v);

// The median: v_(n/2) for odd n, 0.5 * (v_(n/2-1) + v_(n/2)) for even n
// (numpy.median). NaN if v is empty or holds a NaN.
double Median(std::vector<double> v);

// The trial bootstrap of the IQM: a percentile interval from resampling the
// trials (clusters) with replacement, each with all its scores. For b =
// 0..B-1 (B = resamples): draw R = clusters.size() indices j =
// rng.UniformInt(R), one after the other, pool the scores of clusters j_1,
// ..., j_R (a cluster drawn twice counts twice) and take m_b =
// InterquartileMean(pool). The interval is BootstrapMeanInterval's rule on
// m_0..m_{B-1}: [m_(k), m_(B-1-k)], k = floor((B - 1)(1 - level) / 2 + 1e-9).
// (rliable's stratified bootstrap resamples runs within each task, its tasks
// being fixed environments; here a trial's tasks are its own random draws
// and share its learners, so the trial is the unit resampled.)
// NaN bounds with fewer than 2 clusters (one trial gives no interval, as
// BootstrapMeanInterval) or any NaN score (then no draws are made). Throws
// std::invalid_argument unless resamples >= 1, 0 < level < 1 and every
// cluster is non-empty.
ConfidenceInterval BootstrapIqmInterval(const std::vector<std::vector<double>>& clusters, Rng& rng,
                                        int resamples, double level);

// rliable's probability of improvement P(X > Y), with one score of each
// method per task: rliable averages over tasks the Mann-Whitney statistic
// P(X_m > Y_n) + 1/2 P(X_m = Y_n) over the pairs of runs (m, n) of a task;
// here a task is a (trial, task) and each method has one run on it, so the
// statistic of task i is S(x_i, y_i) = 1 if x_i > y_i, 1/2 if equal, 0 if
// x_i < y_i, and P(X > Y) = (2 wins + ties) / (2 pairs), the share of tasks
// on which X scores higher, ties counted half. Its complement: P(X > Y) +
// P(Y > X) = 1 (to rounding); identical scores give 1/2.
struct Improvement {
  double p = std::numeric_limits<double>::quiet_NaN();  // NaN with no pairs or a NaN score
  ConfidenceInterval ci;                                // trial bootstrap, below
  int pairs = 0;                                        // (trial, task) pairs
  int wins = 0;                                         // #{x_i > y_i}
  int ties = 0;                                         // #{x_i = y_i}
  int losses = 0;                                       // #{x_i < y_i}
};

// P(X > Y) of paired scores x[r][i], y[r][i] (trial r, task i; x[r] and
// y[r] of equal size, else std::invalid_argument) and its trial bootstrap
// interval: per trial with pairs (trials without are left out) the integers
// s_r = 2 wins_r + ties_r and n_r = pairs_r; for b = 0..B-1 draw R (the
// number of those trials) indices j = rng.UniformInt(R) and take p_b =
// (s_{j_1} + ... + s_{j_R}) / (2 (n_{j_1} + ... + n_{j_R})) (integer sums,
// one division); then BootstrapMeanInterval's percentile rule. p and the
// bounds are NaN with a NaN score (no draws are made); the bounds also with
// fewer than 2 trials with pairs. The
// same stream for (X, Y) and (Y, X) gives the same draws, so their intervals
// mirror: [1 - hi, 1 - lo] (to rounding). Throws std::invalid_argument as
// BootstrapIqmInterval for resamples and level.
Improvement ProbabilityOfImprovement(const std::vector<std::vector<double>>& x,
                                     const std::vector<std::vector<double>>& y, Rng& rng,
                                     int resamples, double level);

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
