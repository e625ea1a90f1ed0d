// The ziggurat normal generator (lib/core/ziggurat.h) against the exact N(0, 1): the tables'
// equal-area construction, the first four moments, the Kolmogorov-Smirnov distance to Phi over
// 10^6 draws, the frequencies beyond 3 and beyond the tail start R, the tail sampler alone, the
// sign, and determinism. Every bound is 5 standard errors (or the 1% KS critical value) of a
// correct generator, so with the fixed seeds below a correct generator passes deterministically
// while a wrong table, wedge, tail or sign bit fails.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "core/ziggurat.h"

namespace tadell {
namespace {

constexpr std::uint64_t kZigSeed = 20000508;  // any fixed seed
constexpr int kZigN = 1'000'000;

// The exact standard normal CDF, Phi(x) = erfc(-x / sqrt 2) / 2, and its upper tail.
double ZigPhi(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }
double ZigTwoSidedTail(double a) { return std::erfc(a / std::numbers::sqrt2); }

// The 10^6 draws shared by the distribution tests (drawn once, so the file stays well under 1 s).
const std::vector<double>& ZigSample() {
  static const std::vector<double> sample = [] {
    Rng rng(kZigSeed);
    std::vector<double> v(kZigN);
    for (double& z : v) z = ZigguratNormal(rng);
    return v;
  }();
  return sample;
}

// Exact one-sample KS statistic D = sup |F_n - F| of a sorted sample: the sup is attained at a
// sample point, just before (i / n) or at ((i + 1) / n) the jump.
template <class Cdf>
double ZigKolmogorovD(const std::vector<double>& sorted, Cdf cdf) {
  const double n = static_cast<double>(sorted.size());
  double d = 0.0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const double f = cdf(sorted[i]);
    d = std::max({d, (static_cast<double>(i) + 1.0) / n - f, f - static_cast<double>(i) / n});
  }
  return d;
}

// Count of |z| > a and its check against the binomial(n, p) with p = P(|Z| > a).
void ZigExpectTailFrequency(const std::vector<double>& sample, double a) {
  const double n = static_cast<double>(sample.size());
  const double p = ZigTwoSidedTail(a);
  const auto count =
      std::count_if(sample.begin(), sample.end(), [a](double z) { return std::abs(z) > a; });
  const double se = std::sqrt(n * p * (1.0 - p));
  std::printf("P(|z| > %.16g): count %ld, expected %.1f, s.e. %.1f\n", a, static_cast<long>(count),
              n * p, se);
  EXPECT_NEAR(static_cast<double>(count), n * p, 5.0 * se) << "a = " << a;
}

TEST(ZigguratNormalTest, TablesHaveEqualAreasAndClose) {
  using namespace ziggurat_internal;
  const Tables& t = GetTables();
  EXPECT_EQ(t.x[1], kR);
  EXPECT_EQ(t.x[kLayers], 0.0);
  EXPECT_EQ(t.f[kLayers], 1.0);
  for (int i = 0; i < kLayers; ++i) EXPECT_GT(t.x[i], t.x[i + 1]) << i;
  // Layers 1..254 have area V by construction, up to rounding.
  for (int i = 1; i < kLayers - 1; ++i) {
    EXPECT_NEAR(t.x[i] * (t.f[i + 1] - t.f[i]), kV, 1e-12 * kV) << i;
    EXPECT_EQ(t.f[i], std::exp(-0.5 * t.x[i] * t.x[i])) << i;
  }
  // The top layer [0, x_255] x [f(x_255), 1] has area V only if R and V agree: with the
  // published 12-digit V it closes to ~1e-9. A typo in either constant breaks this.
  const double top = t.x[kLayers - 1] * (1.0 - t.f[kLayers - 1]);
  EXPECT_NEAR(top, kV, 1e-12 * kV);
  // The base layer: V = R f(R) + the tail mass sqrt(pi / 2) erfc(R / sqrt 2).
  const double tail = std::sqrt(std::numbers::pi / 2.0) * ZigTwoSidedTail(kR);
  EXPECT_NEAR(t.x[0] * t.f[0], kV, 1e-15);
  EXPECT_NEAR(kR * t.f[0] + tail, kV, 1e-13 * kV);
}

TEST(ZigguratNormalTest, MomentsMatchStandardNormal) {
  const std::vector<double>& s = ZigSample();
  const double n = static_cast<double>(s.size());
  double sum = 0.0;
  for (double z : s) sum += z;
  const double mean = sum / n;
  double m2 = 0.0, m3 = 0.0, m4 = 0.0;
  for (double z : s) {
    const double d = z - mean;
    m2 += d * d;
    m3 += d * d * d;
    m4 += d * d * d * d;
  }
  m2 /= n;
  m3 /= n;
  m4 /= n;
  const double skew = m3 / std::pow(m2, 1.5);
  const double excess_kurtosis = m4 / (m2 * m2) - 3.0;
  std::printf("mean %.6f var %.6f skew %.6f excess kurtosis %.6f (n = %d)\n", mean, m2, skew,
              excess_kurtosis, kZigN);
  // Standard errors for N(0, 1): 1/sqrt(n), sqrt(2/n), sqrt(6/n), sqrt(24/n).
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(m2, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(skew, 0.0, 5.0 * std::sqrt(6.0 / n));
  EXPECT_NEAR(excess_kurtosis, 0.0, 5.0 * std::sqrt(24.0 / n));
}

TEST(ZigguratNormalTest, KolmogorovSmirnovAgainstPhi) {
  std::vector<double> sorted = ZigSample();
  std::sort(sorted.begin(), sorted.end());
  const double d = ZigKolmogorovD(sorted, ZigPhi);
  const double critical = 1.63 / std::sqrt(static_cast<double>(sorted.size()));  // 1% level
  std::printf("KS D = %.6g (1%% critical value %.6g), sqrt(n) D = %.4f\n", d, critical,
              d * std::sqrt(static_cast<double>(sorted.size())));
  EXPECT_LT(d, critical);
}

TEST(ZigguratNormalTest, TailFrequencies) {
  ZigExpectTailFrequency(ZigSample(), 3.0);
  // Beyond R every value comes from the tail sampler of layer 0.
  ZigExpectTailFrequency(ZigSample(), ziggurat_internal::kR);
}

// The frequency beyond R does not depend on the tail sampler's values (only on how often layer
// 0 lands past R), so the sampler is checked alone, with enough draws for a sharp KS test
// against the conditional law P(Z <= x | Z > R) = 1 - erfc(x / sqrt 2) / erfc(R / sqrt 2).
TEST(ZigguratNormalTest, TailSamplerMatchesConditionalNormal) {
  using namespace ziggurat_internal;
  Rng rng(kZigSeed + 1);
  std::vector<double> tail(100'000);
  for (double& x : tail) x = SlowPath(rng, GetTables(), 0, kR);
  std::sort(tail.begin(), tail.end());
  EXPECT_GT(tail.front(), kR);
  const double tail_mass = ZigTwoSidedTail(kR);
  const double d =
      ZigKolmogorovD(tail, [tail_mass](double x) { return 1.0 - ZigTwoSidedTail(x) / tail_mass; });
  const double critical = 1.63 / std::sqrt(static_cast<double>(tail.size()));
  std::printf("tail KS D = %.6g (1%% critical value %.6g)\n", d, critical);
  EXPECT_LT(d, critical);
}

// The sign bit must be fair and independent of the magnitude (Doornik 2005: a sign or layer
// taken from the uniform's bits correlates them), so the positive fraction is checked overall
// and within bands of |z|, the first of which lies inside the top layer.
TEST(ZigguratNormalTest, SignIsSymmetricInEveryBand) {
  const std::vector<double>& s = ZigSample();
  const double bands[] = {0.0, 0.2, 0.5, 1.0, 2.0, std::numeric_limits<double>::infinity()};
  long total_positive = 0;
  for (int b = 0; b + 1 < static_cast<int>(std::size(bands)); ++b) {
    long in_band = 0, positive = 0;
    for (double z : s) {
      if (std::abs(z) >= bands[b] && std::abs(z) < bands[b + 1]) {
        ++in_band;
        if (!std::signbit(z)) ++positive;
      }
    }
    total_positive += positive;
    ASSERT_GT(in_band, 0);
    EXPECT_NEAR(static_cast<double>(positive), 0.5 * static_cast<double>(in_band),
                5.0 * 0.5 * std::sqrt(static_cast<double>(in_band)))
        << "|z| in [" << bands[b] << ", " << bands[b + 1] << ")";
  }
  const double n = static_cast<double>(s.size());
  std::printf("positive draws %ld of %d\n", total_positive, kZigN);
  EXPECT_NEAR(static_cast<double>(total_positive), 0.5 * n, 5.0 * 0.5 * std::sqrt(n));
}

TEST(ZigguratNormalTest, SameSeedSameValues) {
  Rng a(kZigSeed), b(kZigSeed), other(kZigSeed + 1);
  bool any_differs = false;
  for (int k = 0; k < 1000; ++k) {
    const double za = ZigguratNormal(a);
    ASSERT_TRUE(std::isfinite(za)) << k;
    ASSERT_EQ(za, ZigguratNormal(b)) << k;
    any_differs = any_differs || za != ZigguratNormal(other);
  }
  EXPECT_TRUE(any_differs);
  // The shared sample starts with the same values.
  Rng c(kZigSeed);
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(ZigguratNormal(c), ZigSample()[k]) << k;
}

}  // namespace
}  // namespace tadell
