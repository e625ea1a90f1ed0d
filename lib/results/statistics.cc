#include "results/statistics.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tadell {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The signed sums s_0 v_0 + ... + s_{m-1} v_{m-1} over [begin, end), for
// every pattern (bit i of the pattern set: s_i = -1), summed left to right.
std::vector<double> HalfSums(const std::vector<double>& d, std::size_t begin, std::size_t end) {
  const std::size_t m = end - begin;
  std::vector<double> out(std::size_t{1} << m);
  for (std::size_t pattern = 0; pattern < out.size(); ++pattern) {
    double sum = 0;
    for (std::size_t i = 0; i < m; ++i) sum += ((pattern >> i) & 1U) ? -d[begin + i] : d[begin + i];
    out[pattern] = sum;
  }
  return out;
}

// Exact count of the patterns with |(A + B) / n| >= thr (thr > 0), see
// statistics.h. For fixed A, f(B) = fl(fl(A + B) / n) is non-decreasing in B
// (rounded addition and division by n > 0 are monotone), so over the sorted
// B the patterns with f >= thr form a suffix and those with f <= -thr a
// prefix; the two are disjoint since thr > 0.
std::int64_t ExactSignFlipCount(const std::vector<double>& d, double thr) {
  const std::size_t n = d.size();
  const std::size_t h = n / 2;
  const std::vector<double> left = HalfSums(d, 0, h);
  std::vector<double> right = HalfSums(d, h, n);
  std::sort(right.begin(), right.end());
  const double dn = static_cast<double>(n);
  std::int64_t count = 0;
  for (double a : left) {
    const auto f = [a, dn](double b) { return (a + b) / dn; };
    // First B with f(B) >= thr.
    const auto upper =
        std::partition_point(right.begin(), right.end(), [&](double b) { return f(b) < thr; });
    count += right.end() - upper;
    // First B with f(B) > -thr: everything before it has f <= -thr.
    const auto lower =
        std::partition_point(right.begin(), right.end(), [&](double b) { return f(b) <= -thr; });
    count += lower - right.begin();
  }
  return count;
}

std::int64_t MonteCarloSignFlipCount(const std::vector<double>& d, double thr, Rng& rng) {
  const std::size_t n = d.size();
  const std::size_t words = (n + 63) / 64;
  std::vector<std::uint64_t> w(words);
  std::int64_t count = 0;
  for (int sample = 0; sample < kSignFlipSamples; ++sample) {
    for (auto& word : w) word = rng.NextU64();
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += ((w[i / 64] >> (i % 64)) & 1U) ? -d[i] : d[i];
    if (std::abs(sum / static_cast<double>(n)) >= thr) ++count;
  }
  return count;
}

// 1 / (1 + d_1 / (1 + d_2 / (1 + ...))), DLMF 8.17(v):
// d_{2m+1} = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1)),
// d_{2m} = m (b - m) x / ((a + 2m - 1)(a + 2m)),
// by the modified Lentz method (b_0 = 0, a_1 = 1, a_{j+1} = d_j, b_j = 1).
double BetaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEps = 1e-16;
  constexpr int kMaxTerms = 100000;
  double f = kTiny, c = f, dd = 0;
  for (int j = 1; j <= kMaxTerms; ++j) {
    double num = 1;
    if (j > 1) {
      const int i = j - 1;
      const double m = static_cast<double>(i / 2);
      num = (i % 2 == 1) ? -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))
                         : m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m));
    }
    dd = 1 + num * dd;
    if (std::abs(dd) < kTiny) dd = kTiny;
    c = 1 + num / c;
    if (std::abs(c) < kTiny) c = kTiny;
    dd = 1 / dd;
    const double delta = c * dd;
    f *= delta;
    if (std::abs(delta - 1) < kEps) return f;
  }
  throw std::runtime_error("RegularizedIncompleteBeta: continued fraction did not converge");
}

// I_x(a, b) given x and y = 1 - x separately (y accurately when x is near 1).
double IncompleteBeta(double a, double b, double x, double y) {
  if (x <= 0) return 0;
  if (y <= 0) return 1;
  // x^a y^b / B(a, b)
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log(y));
  if (x < (a + 1) / (a + b + 2)) return front * BetaContinuedFraction(a, b, x) / a;
  return 1 - front * BetaContinuedFraction(b, a, y) / b;
}

}  // namespace

ConfidenceInterval BootstrapMeanInterval(const std::vector<double>& v, Rng& rng, int resamples,
                                         double level) {
  if (resamples < 1) throw std::invalid_argument("BootstrapMeanInterval: resamples must be >= 1");
  if (!(level > 0 && level < 1))
    throw std::invalid_argument("BootstrapMeanInterval: level must lie in (0, 1)");
  ConfidenceInterval out;
  if (v.size() < 2) return out;
  for (double x : v)
    if (!std::isfinite(x)) return out;
  const std::uint64_t n = v.size();
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (auto& m : means) {
    double sum = 0;
    for (std::uint64_t j = 0; j < n; ++j) sum += v[rng.UniformInt(n)];
    m = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  const auto k = static_cast<std::size_t>(
      std::floor(static_cast<double>(resamples - 1) * (1.0 - level) / 2.0 + 1e-9));
  out.lo = means[k];
  out.hi = means[means.size() - 1 - k];
  return out;
}

namespace {

void CheckResamplesAndLevel(const char* what, int resamples, double level) {
  if (resamples < 1) throw std::invalid_argument(std::string(what) + ": resamples must be >= 1");
  if (!(level > 0 && level < 1))
    throw std::invalid_argument(std::string(what) + ": level must lie in (0, 1)");
}

bool AnyNaN(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); });
}

// The interval [m_(k), m_(B-1-k)] of the resample statistics (sorted here),
// the rule of BootstrapMeanInterval.
ConfidenceInterval PercentileInterval(std::vector<double> m, double level) {
  std::sort(m.begin(), m.end());
  const auto k = static_cast<std::size_t>(
      std::floor(static_cast<double>(m.size() - 1) * (1.0 - level) / 2.0 + 1e-9));
  return {m[k], m[m.size() - 1 - k]};
}

// The IQM of v, sorted in place (InterquartileMean without the copy).
double SortedInterquartileMean(std::vector<double>& v) {
  if (v.empty() || AnyNaN(v)) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t cut = v.size() / 4;  // int(0.25 n): 0.25 n is exact
  double sum = 0;
  for (std::size_t i = cut; i < v.size() - cut; ++i) sum += v[i];
  return sum / static_cast<double>(v.size() - 2 * cut);
}

}  // namespace

double InterquartileMean(std::vector<double> v) { return SortedInterquartileMean(v); }

double Median(std::vector<double> v) {
  if (v.empty() || AnyNaN(v)) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 == 1 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

ConfidenceInterval BootstrapIqmInterval(const std::vector<std::vector<double>>& clusters, Rng& rng,
                                        int resamples, double level) {
  CheckResamplesAndLevel("BootstrapIqmInterval", resamples, level);
  for (const auto& c : clusters)
    if (c.empty()) throw std::invalid_argument("BootstrapIqmInterval: an empty cluster");
  ConfidenceInterval out;
  if (clusters.size() < 2) return out;
  for (const auto& c : clusters)
    if (AnyNaN(c)) return out;
  const std::uint64_t n = clusters.size();
  std::vector<double> iqms(static_cast<std::size_t>(resamples));
  std::vector<double> pool;
  for (auto& m : iqms) {
    pool.clear();
    for (std::uint64_t j = 0; j < n; ++j) {
      const auto& c = clusters[rng.UniformInt(n)];
      pool.insert(pool.end(), c.begin(), c.end());
    }
    m = SortedInterquartileMean(pool);
  }
  return PercentileInterval(std::move(iqms), level);
}

Improvement ProbabilityOfImprovement(const std::vector<std::vector<double>>& x,
                                     const std::vector<std::vector<double>>& y, Rng& rng,
                                     int resamples, double level) {
  CheckResamplesAndLevel("ProbabilityOfImprovement", resamples, level);
  if (x.size() != y.size())
    throw std::invalid_argument("ProbabilityOfImprovement: x and y differ in their trials");
  Improvement out;
  // Per trial with pairs: s_r = 2 wins + ties, n_r = pairs.
  std::vector<std::int64_t> s, n;
  bool nan = false;
  for (std::size_t r = 0; r < x.size(); ++r) {
    if (x[r].size() != y[r].size())
      throw std::invalid_argument("ProbabilityOfImprovement: a trial's x and y differ in size");
    if (x[r].empty()) continue;
    std::int64_t wins = 0, ties = 0, losses = 0;
    for (std::size_t i = 0; i < x[r].size(); ++i) {
      const double a = x[r][i], b = y[r][i];
      if (std::isnan(a) || std::isnan(b)) nan = true;
      wins += a > b;
      ties += a == b;
      losses += a < b;
    }
    out.wins += static_cast<int>(wins);
    out.ties += static_cast<int>(ties);
    out.losses += static_cast<int>(losses);
    out.pairs += static_cast<int>(x[r].size());
    s.push_back(2 * wins + ties);
    n.push_back(static_cast<std::int64_t>(x[r].size()));
  }
  if (nan || out.pairs == 0) return out;
  out.p = static_cast<double>(2 * out.wins + out.ties) / static_cast<double>(2 * out.pairs);
  if (s.size() < 2) return out;
  const std::uint64_t trials = s.size();
  std::vector<double> p(static_cast<std::size_t>(resamples));
  for (auto& pb : p) {
    std::int64_t s_sum = 0, n_sum = 0;
    for (std::uint64_t j = 0; j < trials; ++j) {
      const std::uint64_t r = rng.UniformInt(trials);
      s_sum += s[r];
      n_sum += n[r];
    }
    pb = static_cast<double>(s_sum) / static_cast<double>(2 * n_sum);
  }
  out.ci = PercentileInterval(std::move(p), level);
  return out;
}

PairedTest PairedCompare(const std::vector<double>& a, const std::vector<double>& b, Rng& rng) {
  if (a.size() != b.size()) throw std::invalid_argument("PairedCompare: a and b differ in size");
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  PairedTest out;
  const MeanSe s = ComputeMeanSe(d);
  out.n = s.n;
  out.mean = s.mean;
  out.se = s.se;
  for (double x : d) {
    if (x > 0) ++out.wins;
    if (x < 0) ++out.losses;
  }
  if (out.se > 0 && std::isfinite(out.se)) {
    out.t = out.mean / out.se;
    out.t_p = StudentTTwoSidedP(out.t, out.n - 1);
  }
  if (d.empty() || !std::isfinite(out.mean)) return out;
  const double thr = std::abs(out.mean) - kSignFlipTolerance;
  out.sign_flip_exact = out.n <= kSignFlipExactMaxN;
  if (out.sign_flip_exact) {
    out.sign_flip_patterns = std::int64_t{1} << out.n;
    const std::int64_t count = thr <= 0 ? out.sign_flip_patterns : ExactSignFlipCount(d, thr);
    out.sign_flip_p = static_cast<double>(count) / static_cast<double>(out.sign_flip_patterns);
  } else {
    out.sign_flip_patterns = kSignFlipSamples;
    const std::int64_t count = thr <= 0 ? kSignFlipSamples : MonteCarloSignFlipCount(d, thr, rng);
    out.sign_flip_p = static_cast<double>(1 + count) / static_cast<double>(kSignFlipSamples + 1);
  }
  return out;
}

PairedTest PairedCompare(const std::vector<double>& a, const std::vector<double>& b) {
  Rng rng = Rng::ForStream(0, {StreamLabel("sign_flip")});
  return PairedCompare(a, b, rng);
}

double RegularizedIncompleteBeta(double a, double b, double x) {
  if (!(a > 0 && b > 0))
    throw std::invalid_argument("RegularizedIncompleteBeta: a and b must be > 0");
  if (!(x >= 0 && x <= 1))
    throw std::invalid_argument("RegularizedIncompleteBeta: x must lie in [0, 1]");
  return IncompleteBeta(a, b, x, 1 - x);
}

double StudentTTwoSidedP(double t, double df) {
  if (!(df > 0)) throw std::invalid_argument("StudentTTwoSidedP: df must be > 0");
  if (std::isnan(t)) return kNaN;
  if (std::isinf(t)) return 0;
  const double t2 = t * t;
  return IncompleteBeta(df / 2, 0.5, df / (df + t2), t2 / (df + t2));
}

}  // namespace tadell
