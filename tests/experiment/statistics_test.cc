// Across-trial statistics (SPEC section 5, "Statistics"): hand-computable
// cases, invariances, and each rule of statistics.h against an independent
// (brute-force or closed-form) computation.
#include "experiment/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "experiment/results.h"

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
  std::vector<ZeroShotRow> rows_ = {{0, 0, "tadell", -1.0, 0.5},
                                    {0, 0, "pg", -1.5, 0},
                                    {1, 0, "tadell", -0.8, 0.6},
                                    {1, 0, "pg", -1.4, 0}};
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

}  // namespace
}  // namespace tadell
