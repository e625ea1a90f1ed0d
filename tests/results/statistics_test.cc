// Across-trial statistics (docs/method.md, section 7): hand-computable
// cases, invariances, and each rule of statistics.h against an independent
// (brute-force or closed-form) computation.
#include "results/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "results/summary.h"

namespace tadell {
namespace {

Rng Stream(std::uint64_t k) { return Rng::ForStream(123, {StreamLabel("statistics_test"), k}); }

std::vector<double> RandomData(std::uint64_t k, int n) {
  Rng rng = Stream(1000 + k);
  std::vector<double> v(static_cast<std::size_t>(n));
  for (auto& x : v) x = rng.Normal() * 0.7 - 1.3;
  return v;
}

ConfidenceInterval Bootstrap(const std::vector<double>& v, std::uint64_t k, int resamples = 2000,
                             double level = 0.95) {
  Rng rng = Stream(k);
  return BootstrapMeanInterval(v, rng, resamples, level);
}

TEST(MeanSeTest, HandComputed) {
  const MeanSe s = ComputeMeanSe({1, 2, 3, 4});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  // Sample variance (ddof = 1) = (2.25 + 0.25 + 0.25 + 2.25) / 3.
  EXPECT_DOUBLE_EQ(s.se, std::sqrt(5.0 / 3.0) / 2.0);
  EXPECT_TRUE(std::isnan(ComputeMeanSe({7}).se));
  EXPECT_TRUE(std::isnan(ComputeMeanSe({}).mean));
}

TEST(BootstrapTest, AllEqualDataGiveAZeroWidthIntervalAtTheMean) {
  const std::vector<double> v(5, 0.1);
  const ConfidenceInterval ci = Bootstrap(v, 1);
  EXPECT_EQ(ci.lo, ci.hi);
  EXPECT_EQ(ci.lo, ComputeMeanSe(v).mean);  // the same sum in the same order
}

TEST(BootstrapTest, FewerThanTwoOrNonFiniteValuesGiveNaN) {
  for (const std::vector<double>& v :
       {std::vector<double>{}, std::vector<double>{1.0}, std::vector<double>{1.0, std::nan("")},
        std::vector<double>{1.0, INFINITY}}) {
    const ConfidenceInterval ci = Bootstrap(v, 2);
    EXPECT_TRUE(std::isnan(ci.lo) && std::isnan(ci.hi)) << v.size();
  }
}

TEST(BootstrapTest, RejectsInvalidArguments) {
  Rng rng = Stream(3);
  EXPECT_THROW(BootstrapMeanInterval({1, 2}, rng, 0, 0.95), std::invalid_argument);
  EXPECT_THROW(BootstrapMeanInterval({1, 2}, rng, 100, 1.0), std::invalid_argument);
  EXPECT_THROW(BootstrapMeanInterval({1, 2}, rng, 100, 0.0), std::invalid_argument);
}

// With two values each resample mean is x1 (prob. 1/4), the midpoint (1/2)
// or x2 (1/4); both extremes are far more likely than 2.5%.
TEST(BootstrapTest, TwoValuesGiveTheirRange) {
  const ConfidenceInterval ci = Bootstrap({3.0, 1.0}, 4);
  EXPECT_EQ(ci.lo, 1.0);
  EXPECT_EQ(ci.hi, 3.0);
}

// The documented rule, re-done by hand from a copy of the same stream.
TEST(BootstrapTest, FollowsTheDocumentedPercentileRule) {
  const std::vector<double> v = RandomData(5, 7);
  for (const auto& [resamples, level] :
       {std::pair{2000, 0.95}, std::pair{1, 0.95}, std::pair{101, 0.8}}) {
    Rng rng = Stream(5);
    std::vector<double> means;
    for (int b = 0; b < resamples; ++b) {
      double sum = 0;
      for (std::size_t j = 0; j < v.size(); ++j) sum += v[rng.UniformInt(v.size())];
      means.push_back(sum / static_cast<double>(v.size()));
    }
    std::sort(means.begin(), means.end());
    // floor((B - 1)(1 - level) / 2) in exact arithmetic.
    const std::size_t k = resamples == 2000 ? 49 : resamples == 1 ? 0 : 10;
    const ConfidenceInterval ci = Bootstrap(v, 5, resamples, level);
    EXPECT_EQ(ci.lo, means[k]) << resamples;
    EXPECT_EQ(ci.hi, means[means.size() - 1 - k]) << resamples;
  }
}

// Against the exact bootstrap distribution: all 4^4 resamples of 4 values
// are equally likely; the Monte Carlo quantiles (B = 20000) must lie between
// the exact 1.5% and 3.5% (96.5% and 98.5%) quantiles.
TEST(BootstrapTest, AgreesWithTheExactBootstrapDistribution) {
  const std::vector<double> v = {0.0, 1.0, 3.0, 7.0};
  std::vector<double> all;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 4; ++c)
        for (int d = 0; d < 4; ++d) all.push_back((v[a] + v[b] + v[c] + v[d]) / 4);
  std::sort(all.begin(), all.end());
  const auto q = [&all](double p) { return all[static_cast<std::size_t>(p * (all.size() - 1))]; };
  const ConfidenceInterval ci = Bootstrap(v, 6, 20000);
  EXPECT_GE(ci.lo, q(0.015));
  EXPECT_LE(ci.lo, q(0.035));
  EXPECT_GE(ci.hi, q(0.965));
  EXPECT_LE(ci.hi, q(0.985));
}

TEST(BootstrapTest, ContainsTheMean) {
  for (std::uint64_t k = 0; k < 20; ++k) {
    const std::vector<double> v = RandomData(k, 2 + static_cast<int>(k % 9));
    const ConfidenceInterval ci = Bootstrap(v, 7 + k);
    const double mean = ComputeMeanSe(v).mean;
    EXPECT_LE(ci.lo, mean) << k;
    EXPECT_GE(ci.hi, mean) << k;
    EXPECT_LT(ci.lo, ci.hi) << k;
  }
}

// Same draws on transformed data. Shifting dyadic data by a power of two and
// scaling by 2 are exact in floating point, and so is negation (which swaps
// the bounds, the rule being symmetric in k).
TEST(BootstrapTest, ShiftScaleAndNegationCarryOverExactly) {
  const std::vector<double> dyadic = {0, 1, 2, 5, 7, 8, 11, 13};  // n = 8: sums / 8 exact
  std::vector<double> shifted = dyadic;
  for (auto& x : shifted) x += 1024;
  const ConfidenceInterval a = Bootstrap(dyadic, 8), b = Bootstrap(shifted, 8);
  EXPECT_EQ(b.lo, a.lo + 1024);
  EXPECT_EQ(b.hi, a.hi + 1024);

  const std::vector<double> v = RandomData(9, 7);
  std::vector<double> doubled = v, negated = v, general_shift = v;
  for (auto& x : doubled) x *= 2;
  for (auto& x : negated) x = -x;
  for (auto& x : general_shift) x += 0.37;
  const ConfidenceInterval c = Bootstrap(v, 9), d = Bootstrap(doubled, 9),
                           e = Bootstrap(negated, 9), f = Bootstrap(general_shift, 9);
  EXPECT_EQ(d.lo, 2 * c.lo);
  EXPECT_EQ(d.hi, 2 * c.hi);
  EXPECT_EQ(e.lo, -c.hi);
  EXPECT_EQ(e.hi, -c.lo);
  EXPECT_NEAR(f.lo, c.lo + 0.37, 1e-12);  // only rounding differs
  EXPECT_NEAR(f.hi, c.hi + 0.37, 1e-12);
}

TEST(BootstrapTest, ReproducibleFromItsStream) {
  const std::vector<double> v = RandomData(10, 7);
  const ConfidenceInterval a = Bootstrap(v, 10), b = Bootstrap(v, 10), c = Bootstrap(v, 11);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_TRUE(a.lo != c.lo || a.hi != c.hi);
}

// ---- rliable's aggregates ----

// scipy.stats.trim_mean(v, 0.25) cuts int(0.25 n) values from each end: 0 for
// n < 4 (the plain mean), 1 for n = 4..7, 2 for n = 8..11.
TEST(InterquartileMeanTest, HandComputedLikeTrimMean) {
  EXPECT_EQ(InterquartileMean({5}), 5.0);
  EXPECT_EQ(InterquartileMean({1, 3}), 2.0);
  EXPECT_EQ(InterquartileMean({3, 1, 8}), 4.0);                         // n = 3: no cut
  EXPECT_EQ(InterquartileMean({4, 1, 3, 2}), 2.5);                      // (2 + 3) / 2
  EXPECT_EQ(InterquartileMean({5, 1, 4, 2, 3}), 3.0);                   // (2 + 3 + 4) / 3
  EXPECT_EQ(InterquartileMean({6, 1, 5, 2, 4, 3}), 3.5);                // (2 + 3 + 4 + 5) / 4
  EXPECT_EQ(InterquartileMean({100, 1, 2, 3, 4, 5, 6}), 4.0);           // (2 + ... + 6) / 5
  EXPECT_EQ(InterquartileMean({1000, 1, 2, 3, 4, 5, 6, 7}), 4.5);       // (3 + 4 + 5 + 6) / 4
  EXPECT_EQ(InterquartileMean({9, -50, 1, 2, 3, 4, 5, 6, 7}), 4.0);     // n = 9: (2 + ... + 6) / 5
  EXPECT_EQ(InterquartileMean({1, 2, 3, 4, 5, 6, 7, 8, 9, 1e6}), 5.5);  // n = 10: (3 + ... + 8) / 6
  // n = 11, cut 2: the sorted middle 7 of these, summed in ascending order.
  const std::vector<double> v = {0.1, 0.2, 0.7, -3.0, 2.5, 1.25, 0.5, 0.3, -0.4, 9.0, 0.05};
  EXPECT_EQ(InterquartileMean(v),
            (((((((0.0 + 0.05) + 0.1) + 0.2) + 0.3) + 0.5) + 0.7) + 1.25) / 7);
  EXPECT_TRUE(std::isnan(InterquartileMean({})));
  EXPECT_TRUE(std::isnan(InterquartileMean({1.0, std::nan(""), 2.0})));
}

TEST(MedianTest, HandComputed) {
  EXPECT_EQ(Median({3}), 3.0);
  EXPECT_EQ(Median({3, 1}), 2.0);
  EXPECT_EQ(Median({9, 1, 5}), 5.0);
  EXPECT_EQ(Median({9, 1, 5, 2}), 3.5);
  EXPECT_TRUE(std::isnan(Median({})));
  EXPECT_TRUE(std::isnan(Median({std::nan("")})));
}

// Trials of `tasks` random scores each.
std::vector<std::vector<double>> RandomClusters(std::uint64_t k, int trials, int tasks) {
  std::vector<std::vector<double>> out;
  for (int r = 0; r < trials; ++r) out.push_back(RandomData(100 * k + r, tasks));
  return out;
}

std::vector<double> Pooled(const std::vector<std::vector<double>>& clusters) {
  std::vector<double> all;
  for (const auto& c : clusters) all.insert(all.end(), c.begin(), c.end());
  return all;
}

ConfidenceInterval IqmBootstrap(const std::vector<std::vector<double>>& clusters, std::uint64_t k,
                                int resamples = 2000) {
  Rng rng = Stream(k);
  return BootstrapIqmInterval(clusters, rng, resamples, 0.95);
}

TEST(BootstrapIqmTest, ContainsTheIqm) {
  for (std::uint64_t k = 0; k < 20; ++k) {
    const auto clusters =
        RandomClusters(k, 2 + static_cast<int>(k % 7), 1 + static_cast<int>(k % 5));
    const ConfidenceInterval ci = IqmBootstrap(clusters, 50 + k);
    const double iqm = InterquartileMean(Pooled(clusters));
    EXPECT_LE(ci.lo, iqm) << k;
    EXPECT_GE(ci.hi, iqm) << k;
    EXPECT_LT(ci.lo, ci.hi) << k;
  }
}

// The documented rule, re-done by hand from a copy of the same stream.
TEST(BootstrapIqmTest, FollowsTheDocumentedRuleAndIsReproducible) {
  const auto clusters = RandomClusters(3, 5, 4);
  Rng rng = Stream(60);
  std::vector<double> iqms;
  for (int b = 0; b < 2000; ++b) {
    std::vector<double> pool;
    for (std::size_t j = 0; j < clusters.size(); ++j) {
      const auto& c = clusters[rng.UniformInt(clusters.size())];
      pool.insert(pool.end(), c.begin(), c.end());
    }
    iqms.push_back(InterquartileMean(pool));
  }
  std::sort(iqms.begin(), iqms.end());
  const ConfidenceInterval a = IqmBootstrap(clusters, 60), b = IqmBootstrap(clusters, 60),
                           c = IqmBootstrap(clusters, 61);
  EXPECT_EQ(a.lo, iqms[49]);
  EXPECT_EQ(a.hi, iqms[1950]);
  EXPECT_EQ(a.lo, b.lo);  // deterministic for a stream
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_TRUE(a.lo != c.lo || a.hi != c.hi);
}

// One trial: no interval (null in summary.json), as BootstrapMeanInterval;
// equal scores: a zero-width interval at the IQM; more trials: narrower.
TEST(BootstrapIqmTest, DegeneratesAndShrinksSensibly) {
  const ConfidenceInterval one = IqmBootstrap({{1.0, 2.0, 3.0}}, 62);
  EXPECT_TRUE(std::isnan(one.lo) && std::isnan(one.hi));
  const ConfidenceInterval equal =
      IqmBootstrap({{0.375, 0.375}, {0.375}, {0.375, 0.375, 0.375}}, 63);
  EXPECT_EQ(equal.lo, 0.375);  // dyadic: every pooled mean is exact
  EXPECT_EQ(equal.hi, 0.375);
  const ConfidenceInterval nan = IqmBootstrap({{1.0}, {std::nan("")}}, 64);
  EXPECT_TRUE(std::isnan(nan.lo) && std::isnan(nan.hi));
  double few = 0, many = 0;
  for (std::uint64_t k = 0; k < 5; ++k) {
    const ConfidenceInterval a = IqmBootstrap(RandomClusters(10 + k, 4, 5), 65 + k);
    const ConfidenceInterval b = IqmBootstrap(RandomClusters(20 + k, 64, 5), 70 + k);
    few += a.hi - a.lo;
    many += b.hi - b.lo;
  }
  EXPECT_LT(many, 0.5 * few);  // width ~ 1 / sqrt(trials): about 1/4
}

TEST(BootstrapIqmTest, RejectsInvalidArguments) {
  Rng rng = Stream(66);
  EXPECT_THROW(BootstrapIqmInterval({{1}, {2}}, rng, 0, 0.95), std::invalid_argument);
  EXPECT_THROW(BootstrapIqmInterval({{1}, {2}}, rng, 10, 1.0), std::invalid_argument);
  EXPECT_THROW(BootstrapIqmInterval({{1}, {}}, rng, 10, 0.95), std::invalid_argument);
}

Improvement Poi(const std::vector<std::vector<double>>& x,
                const std::vector<std::vector<double>>& y, std::uint64_t k = 80) {
  Rng rng = Stream(k);
  return ProbabilityOfImprovement(x, y, rng, 2000, 0.95);
}

TEST(ProbabilityOfImprovementTest, HandComputed) {
  // Trial 0: 1 > 0, 2 = 2, 3 < 4; trial 1: 4 = 4, 5 < 6.
  const Improvement p = Poi({{1, 2, 3}, {4, 5}}, {{0, 2, 4}, {4, 6}});
  EXPECT_EQ(p.pairs, 5);
  EXPECT_EQ(p.wins, 1);
  EXPECT_EQ(p.ties, 2);
  EXPECT_EQ(p.losses, 2);
  EXPECT_EQ(p.p, 0.4);  // (2 * 1 + 2) / (2 * 5)
  // The bootstrap by hand: s = (2 + 1, 1), n = (3, 2).
  Rng rng = Stream(80);
  std::vector<double> ps;
  for (int b = 0; b < 2000; ++b) {
    std::int64_t s = 0, n = 0;
    for (int j = 0; j < 2; ++j) {
      const std::uint64_t r = rng.UniformInt(2);
      s += r == 0 ? 3 : 1;
      n += r == 0 ? 3 : 2;
    }
    ps.push_back(static_cast<double>(s) / static_cast<double>(2 * n));
  }
  std::sort(ps.begin(), ps.end());
  EXPECT_EQ(p.ci.lo, ps[49]);
  EXPECT_EQ(p.ci.hi, ps[1950]);
}

TEST(ProbabilityOfImprovementTest, AllGreaterIsOneAndIdenticalIsOneHalf) {
  const auto x = RandomClusters(30, 4, 3);
  auto higher = x;
  for (auto& c : higher)
    for (auto& v : c) v += 0.01;
  const Improvement up = Poi(higher, x), down = Poi(x, higher), same = Poi(x, x);
  EXPECT_EQ(up.p, 1.0);
  EXPECT_EQ(up.ci.lo, 1.0);
  EXPECT_EQ(up.ci.hi, 1.0);
  EXPECT_EQ(up.wins, 12);
  EXPECT_EQ(down.p, 0.0);
  EXPECT_EQ(down.losses, 12);
  EXPECT_EQ(same.p, 0.5);
  EXPECT_EQ(same.ties, 12);
  EXPECT_EQ(same.ci.lo, 0.5);
  EXPECT_EQ(same.ci.hi, 0.5);
}

// P(X > Y) + P(Y > X) = 1, and with the same stream the intervals mirror.
TEST(ProbabilityOfImprovementTest, SwappingTheMethodsGivesTheComplement) {
  for (std::uint64_t k = 0; k < 10; ++k) {
    auto x = RandomClusters(40 + k, 3 + static_cast<int>(k % 4), 4);
    const auto y = RandomClusters(60 + k, 3 + static_cast<int>(k % 4), 4);
    x[0][0] = y[0][0];  // a tie
    const Improvement a = Poi(x, y, 90 + k), b = Poi(y, x, 90 + k);
    EXPECT_DOUBLE_EQ(a.p + b.p, 1.0) << k;
    EXPECT_DOUBLE_EQ(a.ci.lo, 1.0 - b.ci.hi) << k;
    EXPECT_DOUBLE_EQ(a.ci.hi, 1.0 - b.ci.lo) << k;
    EXPECT_EQ(a.wins, b.losses);
    EXPECT_EQ(a.ties, b.ties);
    EXPECT_GE(a.ties, 1);
  }
}

TEST(ProbabilityOfImprovementTest, DegenerateAndInvalidInputs) {
  const Improvement one = Poi({{1, 2}}, {{0, 3}});  // one trial: p, no interval
  EXPECT_EQ(one.p, 0.5);
  EXPECT_TRUE(std::isnan(one.ci.lo) && std::isnan(one.ci.hi));
  // A trial without pairs is left out: the same as without it.
  const Improvement with_empty = Poi({{1, 2}, {}, {3}}, {{0, 3}, {}, {1}}, 81);
  const Improvement without = Poi({{1, 2}, {3}}, {{0, 3}, {1}}, 81);
  EXPECT_EQ(with_empty.p, without.p);
  EXPECT_EQ(with_empty.ci.lo, without.ci.lo);
  EXPECT_EQ(with_empty.ci.hi, without.ci.hi);
  EXPECT_TRUE(std::isnan(Poi({}, {}).p));
  EXPECT_TRUE(std::isnan(Poi({{1.0}, {std::nan("")}}, {{0.0}, {0.0}}).p));
  Rng rng = Stream(82);
  EXPECT_THROW(ProbabilityOfImprovement({{1}}, {{1}, {2}}, rng, 10, 0.95), std::invalid_argument);
  EXPECT_THROW(ProbabilityOfImprovement({{1, 2}}, {{1}}, rng, 10, 0.95), std::invalid_argument);
  EXPECT_THROW(ProbabilityOfImprovement({{1}}, {{1}}, rng, 0, 0.95), std::invalid_argument);
}

TEST(PairedCompareTest, ThreePositiveDifferences) {
  const PairedTest p = PairedCompare({2, 3, 4}, {1, 1, 1});  // d = 1, 2, 3
  EXPECT_EQ(p.n, 3);
  EXPECT_EQ(p.wins, 3);
  EXPECT_EQ(p.losses, 0);
  EXPECT_DOUBLE_EQ(p.mean, 2.0);
  EXPECT_DOUBLE_EQ(p.se, 1.0 / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(p.t, 2.0 * std::sqrt(3.0));
  // df = 2: P(|T| >= t) = 1 - t / sqrt(2 + t^2).
  EXPECT_NEAR(p.t_p, 1 - 2 * std::sqrt(3.0) / std::sqrt(14.0), 1e-13);
  // Only (+,+,+) and (-,-,-) reach |mean| = 2 (the next is 4/3).
  EXPECT_EQ(p.sign_flip_p, 2.0 / 8.0);
  EXPECT_TRUE(p.sign_flip_exact);
  EXPECT_EQ(p.sign_flip_patterns, 8);
}

TEST(PairedCompareTest, EqualDifferencesAndZeroDifferences) {
  const PairedTest same = PairedCompare({1.5, 2.5, 0.5}, {0.5, 1.5, -0.5});  // d = 1, 1, 1
  EXPECT_EQ(same.sign_flip_p, 2.0 / 8.0);
  EXPECT_EQ(same.se, 0.0);
  EXPECT_TRUE(std::isnan(same.t) && std::isnan(same.t_p));  // t undefined with se = 0

  const PairedTest zero = PairedCompare({1, 2, 3, 4}, {1, 2, 3, 4});
  EXPECT_EQ(zero.sign_flip_p, 1.0);  // every pattern is as extreme as 0
  EXPECT_EQ(zero.wins + zero.losses, 0);
  EXPECT_EQ(zero.mean, 0.0);
}

TEST(PairedCompareTest, SmallAndDegenerateSizes) {
  EXPECT_EQ(PairedCompare({3}, {1}).sign_flip_p, 1.0);  // both patterns reach |2|
  EXPECT_TRUE(std::isnan(PairedCompare({}, {}).sign_flip_p));
  EXPECT_THROW(PairedCompare({1, 2}, {1}), std::invalid_argument);
}

TEST(PairedCompareTest, SwappingTheMethodsFlipsTheSignsOnly) {
  const std::vector<double> a = RandomData(20, 9), b = RandomData(21, 9);
  const PairedTest ab = PairedCompare(a, b), ba = PairedCompare(b, a);
  EXPECT_EQ(ab.mean, -ba.mean);
  EXPECT_EQ(ab.se, ba.se);
  EXPECT_EQ(ab.wins, ba.losses);
  EXPECT_EQ(ab.sign_flip_p, ba.sign_flip_p);
  EXPECT_EQ(ab.t_p, ba.t_p);
}

// The half-sum enumeration against a brute force over all 2^n patterns:
// with integer differences in exact integer arithmetic (many exact ties),
// and with random differences summed directly.
TEST(PairedCompareTest, ExactSignFlipAgreesWithBruteForce) {
  const auto brute = [](const std::vector<double>& d, bool integer) {
    const std::size_t n = d.size();
    double observed = 0;
    long long observed_int = 0;
    for (double x : d) {
      observed += x;
      observed_int += static_cast<long long>(x);
    }
    observed = std::abs(observed / static_cast<double>(n));
    long long count = 0;
    for (std::uint64_t s = 0; s < (std::uint64_t{1} << n); ++s) {
      double sum = 0;
      long long sum_int = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const bool neg = (s >> i) & 1U;
        sum += neg ? -d[i] : d[i];
        sum_int += neg ? -static_cast<long long>(d[i]) : static_cast<long long>(d[i]);
      }
      if (integer ? std::llabs(sum_int) >= std::llabs(observed_int)
                  : std::abs(sum / static_cast<double>(n)) >= observed - kSignFlipTolerance)
        ++count;
    }
    return static_cast<double>(count) / static_cast<double>(std::uint64_t{1} << n);
  };
  const std::vector<std::vector<double>> integer_cases = {{1, 2, 3, 4, -2, 5},
                                                          {1, -1, 2, -2, 3},
                                                          {3, 3, 3, -3, 1, 1, 0, 2},
                                                          {5, -1, -1, -1, -1, -1, 4, 2, -3, 1, 1}};
  for (const auto& d : integer_cases) {
    const std::vector<double> zeros(d.size(), 0.0);
    EXPECT_EQ(PairedCompare(d, zeros).sign_flip_p, brute(d, true)) << d.size();
  }
  for (int n = 1; n <= 13; ++n) {
    const std::vector<double> a = RandomData(30 + static_cast<std::uint64_t>(n), n);
    const std::vector<double> b = RandomData(60 + static_cast<std::uint64_t>(n), n);
    std::vector<double> d(a.size());
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = a[i] - b[i];
    EXPECT_EQ(PairedCompare(a, b).sign_flip_p, brute(d, false)) << n;
  }
}

// n = 25 > kSignFlipExactMaxN: Monte Carlo. With 15 differences +1 and 10
// differences -1, s_i d_i are independent fair signs, so the exact p is
// P(|S| >= 5) for S a sum of 25 fair signs = 2 P(Binomial(25, 1/2) <= 10).
TEST(PairedCompareTest, MonteCarloSignFlipAgreesWithTheBinomialTail) {
  std::vector<double> a(25, 0.0), b(25, 0.0);
  for (int i = 0; i < 15; ++i) a[static_cast<std::size_t>(i)] = 1;
  for (int i = 15; i < 25; ++i) a[static_cast<std::size_t>(i)] = -1;
  double tail = 0;
  for (int k = 0; k <= 10; ++k) {
    double c = 1;  // C(25, k)
    for (int j = 1; j <= k; ++j) c = c * (25 - k + j) / j;
    tail += c;
  }
  const double exact = 2 * tail / std::pow(2.0, 25);
  Rng rng = Stream(40), rng2 = Stream(40);
  const PairedTest p = PairedCompare(a, b, rng);
  EXPECT_FALSE(p.sign_flip_exact);
  EXPECT_EQ(p.sign_flip_patterns, kSignFlipSamples);
  // s.d. of the estimate about sqrt(p (1 - p) / 10^4) = 0.005.
  EXPECT_NEAR(p.sign_flip_p, exact, 0.02);
  EXPECT_EQ(PairedCompare(a, b, rng2).sign_flip_p, p.sign_flip_p);  // reproducible from its stream
  // A strong effect: no random pattern reaches the observed one.
  std::vector<double> up(25);
  for (std::size_t i = 0; i < up.size(); ++i) up[i] = 1.0 + 0.1 * static_cast<double>(i);
  EXPECT_EQ(PairedCompare(up, b).sign_flip_p, 1.0 / (kSignFlipSamples + 1));
}

TEST(IncompleteBetaTest, ClosedForms) {
  for (double x : {0.0, 0.01, 0.3, 0.5, 0.77, 0.999, 1.0}) {
    EXPECT_NEAR(RegularizedIncompleteBeta(1, 1, x), x, 1e-14);
    EXPECT_NEAR(RegularizedIncompleteBeta(3.5, 1, x), std::pow(x, 3.5), 1e-14);
    EXPECT_NEAR(RegularizedIncompleteBeta(1, 2.5, x), 1 - std::pow(1 - x, 2.5), 1e-14);
    EXPECT_NEAR(RegularizedIncompleteBeta(2.5, 4, x) + RegularizedIncompleteBeta(4, 2.5, 1 - x),
                1.0, 1e-14);
  }
  for (double a : {0.5, 1.0, 3.0, 17.5})
    EXPECT_NEAR(RegularizedIncompleteBeta(a, a, 0.5), 0.5, 1e-14);
  EXPECT_THROW(RegularizedIncompleteBeta(0, 1, 0.5), std::invalid_argument);
  EXPECT_THROW(RegularizedIncompleteBeta(1, 1, 1.5), std::invalid_argument);
}

// Closed forms of Student's t for 1, 2 and 3 degrees of freedom, and the
// normal limit.
TEST(StudentTTest, ClosedForms) {
  const double pi = std::numbers::pi;
  for (double t : {0.0, 0.1, 0.9, -1.7, 3.0, 12.0, 150.0}) {
    const double u = std::abs(t);
    EXPECT_NEAR(StudentTTwoSidedP(t, 1), 1 - 2 * std::atan(u) / pi, 1e-13) << t;
    EXPECT_NEAR(StudentTTwoSidedP(t, 2), 1 - u / std::sqrt(2 + u * u), 1e-13) << t;
    const double th = std::atan(u / std::sqrt(3.0));
    EXPECT_NEAR(StudentTTwoSidedP(t, 3), 1 - 2 / pi * (th + std::sin(th) * std::cos(th)), 1e-13)
        << t;
  }
  EXPECT_NEAR(StudentTTwoSidedP(1.959963984540054, 1e7), 0.05, 1e-6);
  EXPECT_EQ(StudentTTwoSidedP(0, 4), 1.0);
  EXPECT_EQ(StudentTTwoSidedP(INFINITY, 4), 0.0);
  EXPECT_TRUE(std::isnan(StudentTTwoSidedP(std::nan(""), 4)));
}

// summary.json from Summary: a tiny hand-made set of curves.
class SummaryTest : public ::testing::Test {
 protected:
  // values[trial][task][iteration] = base + trial + 0.1 task + 0.01 iteration.
  static CurveSet Curves(const std::string& phase, const std::string& method, double base) {
    CurveSet c{phase, method, {}};
    for (int r = 0; r < 4; ++r) {
      c.values.emplace_back();
      for (int t = 0; t < 2; ++t) {
        c.values.back().emplace_back();
        for (int i = 0; i < 3; ++i) c.values.back().back().push_back(base + r + 0.1 * t + 0.01 * i);
      }
    }
    return c;
  }
  std::vector<CurveSet> curves_ = {Curves("learning", "pg", 0), Curves("learning", "tadell", 1),
                                   Curves("learning", "go_mtl", 0.5), Curves("warm_start", "pg", 0),
                                   Curves("warm_start", "tadell", 2)};
  // {method, trial, task, reward, jumpstart, unstable}
  std::vector<ZeroShotScore> rows_ = {{"tadell", 0, 0, -1.0, 0.5, false},
                                      {"pg", 0, 0, -1.5, 0, true},
                                      {"tadell", 1, 0, -0.8, 0.6, true},
                                      {"pg", 1, 0, -1.4, 0, true}};
};

TEST_F(SummaryTest, IntervalsBesideEveryMeanAndSe) {
  const nlohmann::json s = Summary("x", "sm", 4, curves_, rows_, 7);
  EXPECT_EQ(s["bootstrap"]["resamples"], kSummaryBootstrapResamples);
  EXPECT_EQ(s["bootstrap"]["seed"], 7);
  EXPECT_FALSE(s["bootstrap"].contains("seed_provisional"));
  const nlohmann::json& e = s["phases"]["learning"]["tadell"];
  ASSERT_EQ(e["curve"]["ci_lo"].size(), 3u);
  ASSERT_EQ(e["curve"]["ci_hi"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(e["curve"]["ci_lo"][i].get<double>(), e["curve"]["mean"][i].get<double>());
    EXPECT_GE(e["curve"]["ci_hi"][i].get<double>(), e["curve"]["mean"][i].get<double>());
  }
  // first and last are iterations 0 and 2 of the curve, intervals included.
  EXPECT_EQ(e["first"]["ci"][0], e["curve"]["ci_lo"][0]);
  EXPECT_EQ(e["last"]["ci"][1], e["curve"]["ci_hi"][2]);
  EXPECT_EQ(s["zero_shot"]["tadell"]["reward"]["n"], 2);
  EXPECT_EQ(s["zero_shot"]["tadell"]["reward"]["ci"].size(), 2u);
  // pg's jumpstart is 0 in every trial.
  EXPECT_EQ(s["zero_shot"]["pg"]["jumpstart"]["ci"], nlohmann::json::array({0.0, 0.0}));
  // Another seed, other resamples.
  EXPECT_NE(
      Summary("x", "sm", 4, curves_, rows_, 8)["phases"]["learning"]["tadell"]["curve"]["ci_lo"],
      e["curve"]["ci_lo"]);
}

TEST_F(SummaryTest, ComparisonsCoverEveryPairInOrder) {
  const nlohmann::json s = Summary("x", "sm", 4, curves_, rows_, 7);
  const nlohmann::json& c = s["comparisons"];
  // learning: 3 pairs x (first, last, auc); warm_start: 1 pair x 3; zero-shot: 1.
  ASSERT_EQ(c.size(), 13u);
  const std::vector<std::pair<std::string, std::string>> learning = {
      {"pg", "tadell"}, {"pg", "go_mtl"}, {"tadell", "go_mtl"}};
  for (std::size_t p = 0; p < 3; ++p)
    for (std::size_t k = 0; k < 3; ++k) {
      const nlohmann::json& x = c[3 * p + k];
      EXPECT_EQ(x["phase"], "learning");
      EXPECT_EQ(x["a"], learning[p].first);
      EXPECT_EQ(x["b"], learning[p].second);
      EXPECT_EQ(x["statistic"], std::vector<std::string>({"first", "last", "auc"})[k]);
      EXPECT_EQ(x["n"], 4);
    }
  EXPECT_EQ(c[0]["iteration"], 0);
  EXPECT_EQ(c[1]["iteration"], 2);
  EXPECT_TRUE(c[2]["iteration"].is_null());
  // pg - tadell = -1 in every trial, at every iteration.
  EXPECT_NEAR(c[2]["mean"].get<double>(), -1.0, 1e-12);
  EXPECT_EQ(c[2]["losses"], 4);
  EXPECT_EQ(c[2]["sign_flip_p"], 2.0 / 16.0);
  EXPECT_EQ(c[9]["phase"], "warm_start");
  EXPECT_EQ(c[12]["phase"], "zero_shot");
  EXPECT_EQ(c[12]["a"], "tadell");  // first-seen order of the rows
  EXPECT_EQ(c[12]["b"], "pg");
  EXPECT_NEAR(c[12]["mean"].get<double>(), 0.55, 1e-12);
  EXPECT_EQ(c[12]["wins"], 2);
}

// The auc cell's aggregates are over the 8 (trial, task) scores
// base + r + 0.1 t + 0.01 (the mean over iterations 0, 1, 2 of 0.01 i).
TEST_F(SummaryTest, AucAndZeroShotCellsHoldTheAggregatesOfTheirTaskScores) {
  const nlohmann::json s = Summary("x", "sm", 4, curves_, rows_, 7);
  const nlohmann::json& auc = s["phases"]["learning"]["tadell"]["auc"];
  EXPECT_EQ(auc["n_scores"], 8);
  // Sorted 1.01, 1.11, 2.01, 2.11, 3.01, 3.11, 4.01, 4.11; int(0.25 * 8) = 2 cut each end.
  EXPECT_NEAR(auc["iqm"].get<double>(), 2.56, 1e-12);
  EXPECT_NEAR(auc["median"].get<double>(), 2.56, 1e-12);
  EXPECT_LE(auc["iqm_ci"][0].get<double>(), auc["iqm"].get<double>());
  EXPECT_GE(auc["iqm_ci"][1].get<double>(), auc["iqm"].get<double>());
  EXPECT_FALSE(s["phases"]["learning"]["tadell"]["last"].contains("iqm"));  // auc only
  const nlohmann::json& zs = s["zero_shot"]["tadell"];
  EXPECT_EQ(zs["reward"]["n_scores"], 2);
  EXPECT_NEAR(zs["reward"]["iqm"].get<double>(), -0.9, 1e-12);  // n = 2: the mean
  EXPECT_NEAR(zs["reward"]["median"].get<double>(), -0.9, 1e-12);
  EXPECT_FALSE(zs["jumpstart"].contains("iqm"));
  EXPECT_EQ(zs["unstable_fraction"], 0.5);                    // one of two flagged
  EXPECT_EQ(s["zero_shot"]["pg"]["unstable_fraction"], 1.0);  // both flagged
  // Another seed: other draws, the same points.
  const nlohmann::json other = Summary("x", "sm", 4, curves_, rows_, 8);
  EXPECT_EQ(other["phases"]["learning"]["tadell"]["auc"]["iqm"], auc["iqm"]);
  EXPECT_EQ(Summary("x", "sm", 4, curves_, rows_, 7), s);  // deterministic
}

TEST_F(SummaryTest, ProbabilityOfImprovementForEveryOrderedPair) {
  const nlohmann::json s = Summary("x", "sm", 4, curves_, rows_, 7);
  const nlohmann::json& p = s["probability_of_improvement"];
  // learning: 3 methods, 6 ordered pairs; warm_start: 2; zero-shot: 2.
  ASSERT_EQ(p.size(), 10u);
  const std::vector<std::pair<std::string, std::string>> learning = {
      {"pg", "tadell"},     {"pg", "go_mtl"}, {"tadell", "pg"},
      {"tadell", "go_mtl"}, {"go_mtl", "pg"}, {"go_mtl", "tadell"}};
  for (std::size_t k = 0; k < learning.size(); ++k) {
    EXPECT_EQ(p[k]["phase"], "learning");
    EXPECT_EQ(p[k]["score"], "auc");
    EXPECT_EQ(p[k]["a"], learning[k].first);
    EXPECT_EQ(p[k]["b"], learning[k].second);
    EXPECT_EQ(p[k]["direction"], learning[k].first + " > " + learning[k].second);
    EXPECT_EQ(p[k]["pairs"], 8);
  }
  // tadell's scores are pg's + 1 on every (trial, task).
  EXPECT_EQ(p[0]["p"], 0.0);
  EXPECT_EQ(p[2]["p"], 1.0);
  EXPECT_EQ(p[2]["ci"], nlohmann::json::array({1.0, 1.0}));
  EXPECT_EQ(p[6]["phase"], "warm_start");
  EXPECT_EQ(p[8]["phase"], "zero_shot");
  EXPECT_EQ(p[8]["score"], "reward");
  EXPECT_EQ(p[8]["direction"], "tadell > pg");  // first-seen order of the rows
  EXPECT_EQ(p[8]["p"], 1.0);
  EXPECT_EQ(p[9]["p"], 0.0);
  EXPECT_EQ(p[8]["pairs"], 2);
  EXPECT_TRUE(s["aggregates"].contains("probability_of_improvement"));
}

}  // namespace
}  // namespace tadell
