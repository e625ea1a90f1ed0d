// The branch-free sin / cos (lib/core/vmath.h) against glibc's std::sin / std::cos (< 1 ulp):
// at most 2 ulp, and mostly the same bits, on [-10, 10], on [-pi/4, pi/4], next to multiples of
// pi/2 and log-spaced up to the reduction bound; std's exact values beyond it and for inf / NaN;
// the symmetries and sin^2 + cos^2 = 1; and, what the lock-step rollouts rely on, the same bits
// lane by lane for 2-, 4- and 8-lane vectors as for each double alone, also when some lanes
// leave the fast path.
#include "core/vmath.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"

namespace tadell {
namespace {

using VmathV2 = double __attribute__((vector_size(16)));
using VmathV4 = double __attribute__((vector_size(32)));
using VmathV8 = double __attribute__((vector_size(64)));

constexpr double kVmathInf = std::numeric_limits<double>::infinity();
constexpr double kVmathNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kVmathMaxUlp = 2.0;

std::uint64_t VmathBits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// |got - want| in ulps of want; below 1e-300 in ulps of 1e-300, i.e. an absolute error, so that
// subnormal and zero results are not divided by a vanishing ulp.
double VmathUlpError(double got, double want) {
  const double scale = std::max(std::abs(want), 1e-300);
  const double ulp = std::ldexp(1.0, std::ilogb(scale) - 52);
  return std::abs(got - want) / ulp;
}

struct VmathErrors {
  double sin = 0.0, cos = 0.0;            // max ulp errors
  double sin_at = 0.0, cos_at = 0.0;      // where they are, for the failure message
  double sin_same = 0.0, cos_same = 0.0;  // fractions of results bitwise equal to std's
};

VmathErrors VmathCompareWithStd(const std::vector<double>& xs) {
  VmathErrors e;
  std::size_t sin_same = 0, cos_same = 0;
  for (double x : xs) {
    double s, c;
    SinCos(x, s, c);
    const double want_s = std::sin(x), want_c = std::cos(x);
    sin_same += s == want_s;
    cos_same += c == want_c;
    if (const double u = VmathUlpError(s, want_s); u > e.sin) {
      e.sin = u;
      e.sin_at = x;
    }
    if (const double u = VmathUlpError(c, want_c); u > e.cos) {
      e.cos = u;
      e.cos_at = x;
    }
  }
  e.sin_same = static_cast<double>(sin_same) / static_cast<double>(xs.size());
  e.cos_same = static_cast<double>(cos_same) / static_cast<double>(xs.size());
  return e;
}

// At most 2 ulp from std everywhere, and (min_same > 0) bitwise equal to it on at least that
// fraction of xs. Both being within 1 ulp, the max error alone cannot see a lost half ulp; the
// agreement rate can: 96.5-100% on the sets here (Debian 12's glibc), but 84-93% on one of them
// with the tail of the reduction, one of its Fast2Sum errors or the cosine's compensation
// dropped (measured).
void VmathExpectAccurate(const std::vector<double>& xs, double min_same = 0.95) {
  const VmathErrors e = VmathCompareWithStd(xs);
  EXPECT_LE(e.sin, kVmathMaxUlp) << "sin at x = " << e.sin_at;
  EXPECT_LE(e.cos, kVmathMaxUlp) << "cos at x = " << e.cos_at;
  EXPECT_GE(e.sin_same, min_same);
  EXPECT_GE(e.cos_same, min_same);
}

std::vector<double> VmathUniform(double lo, double hi, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> xs(n);
  for (double& x : xs) x = rng.Uniform(lo, hi);
  return xs;
}

// The doubles within `ulps` of k pi/2 for k = 1, 2, ..., up to the bound (every k up to 2^12,
// then every 61st), where sin or cos is tiny and only an accurate reduction keeps it accurate.
std::vector<double> VmathNearMultiplesOfHalfPi(int ulps) {
  std::vector<double> xs;
  for (std::int64_t k = 1; k <= (std::int64_t{1} << 20); k += (k < 4096 ? 1 : 61)) {
    const double center = static_cast<double>(k) * (std::numbers::pi / 2);
    double up = center, down = center;
    xs.push_back(center);
    for (int i = 0; i < ulps; ++i) {
      up = std::nextafter(up, kVmathInf);
      down = std::nextafter(down, 0.0);
      xs.push_back(up);
      xs.push_back(down);
    }
  }
  // The nearest double to 29 pi/2 is 2^-60.5 from it: no double in range is nearer to a multiple.
  xs.push_back(0x1.6c6cbc45dc8dep+5);
  return xs;
}

// |x| from 2^-1074 (subnormal) to the bound, uniform in log2 |x|, both signs.
std::vector<double> VmathLogSpaced(int n, std::uint64_t seed) {
  Rng rng(seed);
  const double top = std::log2(kSinCosFastBound);
  std::vector<double> xs(n);
  for (double& x : xs) {
    x = std::min(std::exp2(rng.Uniform(-1074.0, top)), kSinCosFastBound);
    if (rng.Uniform() < 0.5) x = -x;
  }
  return xs;
}

TEST(VmathTest, WithinTwoUlpOfStdOnMinusTenToTen) {
  VmathExpectAccurate(VmathUniform(-10.0, 10.0, 1'000'000, 1));
}

TEST(VmathTest, WithinTwoUlpOfStdOnTheKernelInterval) {
  VmathExpectAccurate(VmathUniform(-std::numbers::pi / 4, std::numbers::pi / 4, 200'000, 2));
}

TEST(VmathTest, WithinTwoUlpOfStdNextToMultiplesOfHalfPi) {
  VmathExpectAccurate(VmathNearMultiplesOfHalfPi(3));
}

TEST(VmathTest, WithinTwoUlpOfStdLogSpacedUpToTheBound) {
  VmathExpectAccurate(VmathLogSpaced(200'000, 3));
  VmathExpectAccurate({kSinCosFastBound, -kSinCosFastBound, std::nextafter(kSinCosFastBound, 0.0),
                       std::numeric_limits<double>::denorm_min(),
                       std::numeric_limits<double>::min(), 1e-300, 0x1p-27, 0x1p-26},
                      /*min_same=*/0.0);
}

TEST(VmathTest, ExactValuesAndSymmetries) {
  EXPECT_EQ(VmathBits(Sin(0.0)), VmathBits(0.0));
  EXPECT_EQ(VmathBits(Sin(-0.0)), VmathBits(-0.0));
  EXPECT_EQ(Cos(0.0), 1.0);
  EXPECT_EQ(Cos(-0.0), 1.0);
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(Sin(0x1p-600), 0x1p-600);  // sin x = x below 2^-27 (to the last bit)
  EXPECT_EQ(Sin(tiny), tiny);
  EXPECT_EQ(Sin(-tiny), -tiny);
  for (double x : VmathUniform(-10.0, 10.0, 100'000, 4)) {
    double s, c, sn, cn;
    SinCos(x, s, c);
    SinCos(-x, sn, cn);
    ASSERT_EQ(VmathBits(sn), VmathBits(-s)) << "sin(-x) != -sin(x) at x = " << x;
    ASSERT_EQ(VmathBits(cn), VmathBits(c)) << "cos(-x) != cos(x) at x = " << x;
    ASSERT_LE(std::abs(s * s + c * c - 1.0), 4 * std::numeric_limits<double>::epsilon())
        << "x = " << x;
  }
}

TEST(VmathTest, BeyondTheBoundAndNonFiniteAreStd) {
  const double max = std::numeric_limits<double>::max();
  for (double x : {std::nextafter(kSinCosFastBound, kVmathInf), 2e6, 1e10, 0x1p51, 0x1p52, 1e22,
                   1e300, max, -1e10, -max}) {
    EXPECT_EQ(VmathBits(Sin(x)), VmathBits(std::sin(x))) << "x = " << x;
    EXPECT_EQ(VmathBits(Cos(x)), VmathBits(std::cos(x))) << "x = " << x;
  }
  for (double x : {kVmathInf, -kVmathInf, kVmathNaN, -kVmathNaN}) {
    double s, c;
    SinCos(x, s, c);
    EXPECT_TRUE(std::isnan(s)) << "x = " << x;
    EXPECT_TRUE(std::isnan(c)) << "x = " << x;
  }
}

// Inputs for the lane tests, all on the fast path: ordinary values and special ones.
std::vector<double> VmathLaneInputs() {
  std::vector<double> xs = VmathUniform(-10.0, 10.0, 4096, 5);
  const std::vector<double> near = VmathNearMultiplesOfHalfPi(1);
  xs.insert(xs.end(), near.begin(), near.begin() + 2048);
  const std::vector<double> logs = VmathLogSpaced(2048, 6);
  xs.insert(xs.end(), logs.begin(), logs.end());
  xs.insert(xs.end(), {0.0, -0.0, 1e-310, -1e-310, kSinCosFastBound, -kSinCosFastBound,
                       std::numbers::pi / 4, std::numbers::pi / 2, std::numbers::pi});
  return xs;
}

constexpr double kVmathOutOfRange[] = {kVmathInf, -kVmathInf, kVmathNaN, 1e10, -3e6, 1e300};

// SinCos on vectors of type V filled from xs gives, lane by lane, the bits of SinCos on the
// double; with `outliers`, one lane of every vector (a different one from vector to vector) is
// replaced by an out-of-range value, so the vector takes the lane-by-lane fallback while its other
// lanes are ordinary.
template <class V>
void VmathExpectLanesMatchScalar(const std::vector<double>& xs, bool outliers) {
  constexpr int kW = sizeof(V) / sizeof(double);
  for (std::size_t i = 0; i + kW <= xs.size(); i += kW) {
    V x;
    for (int l = 0; l < kW; ++l) x[l] = xs[i + l];
    if (outliers) x[(i / kW) % kW] = kVmathOutOfRange[(i / kW) % std::size(kVmathOutOfRange)];
    V s, c;
    SinCos(x, s, c);
    V aliased = x;  // the outputs may be the input
    V c2;
    SinCos(aliased, aliased, c2);
    for (int l = 0; l < kW; ++l) {
      double sl, cl;
      SinCos(static_cast<double>(x[l]), sl, cl);
      ASSERT_EQ(VmathBits(s[l]), VmathBits(sl)) << "W = " << kW << ", sin at x = " << x[l];
      ASSERT_EQ(VmathBits(c[l]), VmathBits(cl)) << "W = " << kW << ", cos at x = " << x[l];
      ASSERT_EQ(VmathBits(aliased[l]), VmathBits(sl)) << "W = " << kW << ", x = " << x[l];
      ASSERT_EQ(VmathBits(c2[l]), VmathBits(cl)) << "W = " << kW << ", x = " << x[l];
    }
  }
}

TEST(VmathTest, VectorLanesHaveTheScalarBits) {
  const std::vector<double> xs = VmathLaneInputs();
  VmathExpectLanesMatchScalar<VmathV2>(xs, false);
  VmathExpectLanesMatchScalar<VmathV4>(xs, false);
  VmathExpectLanesMatchScalar<VmathV8>(xs, false);
}

TEST(VmathTest, VectorLanesHaveTheScalarBitsWithLanesOutOfRange) {
  const std::vector<double> xs = VmathLaneInputs();
  VmathExpectLanesMatchScalar<VmathV2>(xs, true);
  VmathExpectLanesMatchScalar<VmathV4>(xs, true);
  VmathExpectLanesMatchScalar<VmathV8>(xs, true);
}

TEST(VmathTest, SinAndCosWrapTheLanesToo) {
  // Sin / Cos return the vector by value, which GCC without AVX flags (-Wpsabi) for 32- and
  // 64-byte vectors; the 16-byte one is enough to check the wrappers.
  const VmathV2 x = {0.5, -2.0};
  const VmathV2 s = Sin(x), c = Cos(x);
  for (int l = 0; l < 2; ++l) {
    EXPECT_EQ(VmathBits(s[l]), VmathBits(Sin(static_cast<double>(x[l]))));
    EXPECT_EQ(VmathBits(c[l]), VmathBits(Cos(static_cast<double>(x[l]))));
  }
}

}  // namespace
}  // namespace tadell
