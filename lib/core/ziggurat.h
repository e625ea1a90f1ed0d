// Standard normal deviates by the ziggurat method of Marsaglia & Tsang, "The Ziggurat Method for
// Generating Random Variables", J. Stat. Softw. 5(8), 2000, with 256 layers, for doubles.
//
// The half-density f(x) = exp(-x^2 / 2), x >= 0, is covered by 256 layers of equal area V: layer
// i (1 <= i <= 255) is the rectangle [0, x_i] x [f(x_i), f(x_{i+1})], and layer 0 is the base
// strip [0, R] x [0, f(R)] together with the tail x > R, which is given the virtual width
// x_0 = V / f(R). A draw picks a layer uniformly and a point x = u * x_i in it:
//   - x < x_{i+1}: the point is under f whatever its height; accept (98.5% of tries);
//   - i == 0 (and x >= R): sample the tail by Marsaglia's method (Sec. 2 of the paper);
//   - otherwise x lies in the wedge: draw the height uniformly in [f(x_i), f(x_{i+1})] and
//     accept if it is below f(x); on rejection start again with a fresh layer and point.
// Because every layer has area V and is chosen with probability 1/256, the accepted points are
// uniform under f, so the result is exactly N(0, 1) up to the resolution of the uniforms (and
// of the tables: with the published V the top layer closes to ~1e-9 of its area, a bias of
// ~4e-12 in probability, far below anything a sample can detect).
//
// Bits. The fast path uses ONE 64-bit word b = gen.NextU64():
//   bits 0-7   layer index i (8 bits: 256 layers),
//   bit  8     sign,
//   bits 9-10  unused,
//   bits 11-63 the uniform u = (b >> 11) * 2^-53 in [0, 1), 53 bits, as Rng::Uniform().
// The three fields are disjoint, so the layer and the sign are independent of u. Doornik, "An
// Improved Ziggurat Method to Generate Normal Random Samples" (2005) shows that Marsaglia &
// Tsang's original, which took the layer from the low bits of the same 32-bit integer that
// made the uniform, correlates layer and value and fails chi-squared tests; disjoint fields
// avoid that. With xoshiro256** every output bit is of full quality (the ** scrambler; it is
// xoshiro256+ whose low bits are weak), so taking the layer from the low bits is sound. The
// wedge and the tail (1.5% of tries) call gen.Uniform() for their further uniforms.
//
// Determinism. The fast path is a multiply and a compare, no libm. The tables are built once,
// at first use, with std::exp, std::log and std::sqrt only; sqrt is correctly rounded (IEEE
// 754), and glibc's exp and log are deterministic for a given glibc build (near-correctly
// rounded, < 1 ulp, not guaranteed correctly rounded), so the numbers are reproducible on
// glibc as Rng::Normal's Box-Muller (log, sin, cos) already is, and could differ in the last
// bit with another libm. The wedge test (std::exp) and the tail (std::log) likewise.
//
// This header does not include core/rng.h (Rng::Normal will call it): any generator with
//   std::uint64_t NextU64();  // 64 uniform bits
//   double Uniform();         // uniform in [0, 1) with 53 bits
// will do.
#pragma once

#include <bit>
#include <cmath>
#include <concepts>
#include <cstdint>

namespace tadell {

template <class Gen>
concept ZigguratSource = requires(Gen& gen) {
  { gen.NextU64() } -> std::same_as<std::uint64_t>;
  { gen.Uniform() } -> std::same_as<double>;
};

namespace ziggurat_internal {

inline constexpr int kLayers = 256;
// The 256-layer constants of Marsaglia & Tsang (2000), Sec. 3: the start of the tail, and the
// common area of the layers under the unnormalised f(x) = exp(-x^2 / 2).
inline constexpr double kR = 3.6541528853610088;
// V is the published 0.00492867323399 to more digits, derived from R
// (V = R f(R) + the tail mass sqrt(pi/2) erfc(R / sqrt 2)) in high precision:
// with the 12-digit value the top layer closes only to ~1e-9 of its area.
inline constexpr double kV = 0.004928673233974655;

struct Tables {
  // x[0] = V / f(R) (virtual width of the base layer), x[1] = R > x[2] > ... > x[255],
  // x[256] = 0; layer i spans [0, x[i]] with the next edge x[i + 1] inside it.
  double x[kLayers + 1];
  // f[i] = exp(-x[i]^2 / 2) for i >= 1 (f[256] = 1); f[0] = f(R), the base layer's height.
  double f[kLayers + 1];

  Tables() {
    const double f_r = std::exp(-0.5 * kR * kR);
    x[0] = kV / f_r;
    f[0] = f_r;
    x[1] = kR;
    f[1] = f_r;
    // Layer i has area x_i * (f(x_{i+1}) - f(x_i)) = V, so f(x_{i+1}) = V / x_i + f(x_i).
    for (int i = 1; i < kLayers - 1; ++i) {
      x[i + 1] = std::sqrt(-2.0 * std::log(kV / x[i] + f[i]));
      f[i + 1] = std::exp(-0.5 * x[i + 1] * x[i + 1]);
    }
    // The top layer ends at the mode; computing it by the recursion would take the log of
    // 1 + (rounding error), possibly positive, so it is set exactly.
    x[kLayers] = 0.0;
    f[kLayers] = 1.0;
  }
};

// Built on first use; the initialisation of a function-local static is thread-safe (C++11).
inline const Tables& GetTables() {
  static const Tables tables;
  return tables;
}

// The slow path for a draw in layer i at |x| = x, x >= tables.x[i + 1]: the magnitude of an
// accepted deviate, or -1 if the point is rejected and the caller must start again. Kept out
// of line so the fast path inlines into a few instructions.
template <class Gen>
[[gnu::noinline]] double SlowPath(Gen& gen, const Tables& tables, unsigned i, double x) {
  if (i == 0) {
    // Tail x > R (Marsaglia & Tsang, Sec. 2, after Marsaglia 1964): with E1, E2 standard
    // exponential, R + E1 / R given 2 E2 > (E1 / R)^2 has density proportional to f on
    // (R, inf). 1 - Uniform() is in (0, 1], so the logs are finite.
    double t, e;
    do {
      t = -std::log(1.0 - gen.Uniform()) / kR;
      e = -std::log(1.0 - gen.Uniform());
    } while (2.0 * e < t * t);
    return kR + t;
  }
  // Wedge: a height uniform in [f(x_i), f(x_{i+1})], accepted if under the curve.
  const double y = tables.f[i] + gen.Uniform() * (tables.f[i + 1] - tables.f[i]);
  return y < std::exp(-0.5 * x * x) ? x : -1.0;
}

}  // namespace ziggurat_internal

// One standard normal deviate from `gen` (see the top of this file for the method and the
// bits used). About 1.007 NextU64() calls per deviate on average, plus a Uniform() or two on
// the 1.5% of tries that reach the wedge or the tail.
template <ZigguratSource Gen>
inline double ZigguratNormal(Gen& gen) {
  const ziggurat_internal::Tables& tables = ziggurat_internal::GetTables();
  for (;;) {
    const std::uint64_t bits = gen.NextU64();
    const unsigned i = static_cast<unsigned>(bits & 0xff);         // bits 0-7: layer
    const std::uint64_t sign = (bits << 55) & (1ULL << 63);        // bit 8 -> the sign bit
    const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;  // bits 11-63: u in [0, 1)
    double x = u * tables.x[i];
    if (x >= tables.x[i + 1]) [[unlikely]] {
      x = ziggurat_internal::SlowPath(gen, tables, i, x);
      if (x < 0.0) continue;
    }
    // x >= 0, so setting the sign bit negates it without a branch.
    return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) | sign);
  }
}

}  // namespace tadell
