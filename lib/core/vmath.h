// Branch-free sin and cos for double and for GCC vectors of doubles (the lanes of core/lanes.h),
// giving every lane of a vector exactly the bits that lane gets alone as a double.
//
// Why: the lock-step episode loop advances W episodes per vector operation, and std::sin and
// std::cos on a vector are W scalar libm calls each; the cart-pole needs both at every RK4 stage.
// Here a vector takes straight-line SIMD code, and the scalar path runs the same IEEE operations
// in the same order, so the W = 1 reference loop and the lock-step loop agree bitwise.
//
// Method (Sun Microsystems fdlibm 5.3: e_rem_pio2.c, k_sin.c, k_cos.c; the kernels evaluated as
// in FreeBSD msun / musl, Bruce D. Evans' revision):
//   1. a = |x|; k = round(a * 2/pi) by adding and subtracting 0x1.8p52 (exact round to nearest
//      for 0 <= v < 2^51, no call); the low 2 bits of the biased double are k mod 4.
//   2. Cody-Waite reduction r = a - k pi/2 with pi/2 = P1 + P2 + P3 + P3t (fdlibm's pio2_1,
//      pio2_2, pio2_3, pio2_3t; P1, P2, P3 have 31, 32 and 28 significant bits). For k <= 2^20
//      every k Pi is exact, a - k P1 is exact (Sterbenz), and the other two subtractions are
//      Fast2Sums whose errors go to a tail: r = hi + lo to a relative 2^-74 (measured 2^-87 at
//      the doubles nearest k pi/2 for every k <= 2^20; see Reduce). That range of k is the bound:
//        fast path for |x| <= kSinCosFastBound = 2^20 fl(pi/2) = 1647099.33 (then k <= 2^20).
//   3. fdlibm's minimax kernels for |r| <= pi/4 (plus an ulp: k comes from a rounded product):
//      sin r ~ r + S1 r^3 + ... + S6 r^13 (degree 13) and cos r ~ 1 - r^2/2 + r^4 (C1 + ... +
//      C6 r^10) (degree 14), both within 2^-58 and both using the tail lo to first order. In the
//      cosine the rounding error of w = 1 - r^2/2, (1 - w) - r^2/2 (exact), is added back with
//      the small terms (FreeBSD k_cos.c): the max error is 0.78 ulp with it, 0.99 without.
//   4. The quadrant, sin(a), cos(a) = (s, c), (c, -s), (-s, -c), (-c, s) for k mod 4 = 0..3, and
//      the sign of x (sin odd, cos even), by bit operations on the results: a swap where k is
//      odd and sign-bit flips, so sin(-x) = -sin(x) and cos(-x) = cos(x) hold bitwise, with
//      sin(-0) = -0. (GCC's vector ?: would need 64-bit integer compares, which SSE2 lacks: it
//      then selects lane by lane with branches: 19 ns per lane instead of 6.4 for 4 lanes.)
// Inputs beyond the bound, infinities and NaN take std::sin / std::cos (NaN for inf and NaN); a
// vector with any such lane goes lane by lane through the scalar SinCos, so each lane still gets
// the scalar bits. That branch is rare: cart-pole angles are a few radians.
//
// Accuracy, against sin and cos in binary128 (libquadmath), on 2e6 points each of [-10, 10],
// [-pi/4, pi/4] and log-spaced up to the bound, and 2e5 within 3 ulps of multiples of pi/2:
// max error 0.78 ulp for sin and for cos (glibc's: 0.52 and 0.56). Against glibc that is at most
// 1 ulp, and the same bits for 96.5-100% of the inputs (tests/core/vmath_test.cc).
//
// The same bits for double and for lanes hold because every operation is an IEEE-754 double +,
// -, * or compare in round-to-nearest, applied per lane in the same order, and the bit operations
// only move bits. Two things could break it. Contraction of a*b + c into an FMA: impossible in
// the portable x86-64 build (no FMA instruction), but with -march=haswell or native GCC's default
// -ffp-contract=fast (in C++ whatever the -std) may contract the scalar and the vector code
// differently (-ffp-contract=off restores the guarantee). And reassociation (-ffast-math,
// -fassociative-math), which would also fold the rounding trick and the Fast2Sums away.
//
// GCC without AVX warns (-Wpsabi) about every function that takes or returns a 32- or 64-byte
// vector by value, inline or not; so SinCos takes const T& and the helpers write to references.
// Sin and Cos return T: warning-free for double and 16-byte vectors, otherwise they need the
// build's -Wno-psabi.
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace tadell {

// Above this |x| (and for inf, NaN) SinCos calls std::sin / std::cos: k = round(|x| 2/pi) <=
// 2^20 keeps every k * pio2_i of the reduction exact (20 + 33 bits <= 53).
inline constexpr double kSinCosFastBound = 0x1p20 * 1.5707963267948966;

namespace vmath_internal {

// A GCC vector extension type of doubles, e.g. double __attribute__((vector_size(32))).
template <class T>
concept DoubleVector = !std::is_class_v<T> && !std::is_array_v<T> && !std::is_arithmetic_v<T> &&
                       (sizeof(T) == 16 || sizeof(T) == 32 || sizeof(T) == 64) &&
                       std::is_same_v<decltype(std::declval<T&>()[0]), double&>;

template <class T>
inline constexpr int kLanes = static_cast<int>(sizeof(T) / sizeof(double));

// The bits of a double as an unsigned 64-bit integer, or of a vector as a vector of them: what
// |x|, the quadrant's swap and the sign flips work on (pand, pxor, psllq on SSE2; see step 4).
template <class T>
struct BitsOf {
  using Type = std::uint64_t;
};
template <DoubleVector T>
struct BitsOf<T> {
  typedef std::uint64_t Type __attribute__((vector_size(sizeof(T))));
};
template <class T>
using Bits = typename BitsOf<T>::Type;

inline constexpr std::uint64_t kSignBit = 0x8000000000000000;

// True if every lane of a comparison result is true.
inline bool AllLanes(bool m) { return m; }
template <class M>
bool AllLanes(const M& m) {
  std::int64_t all = -1;
  for (int l = 0; l < static_cast<int>(sizeof(M) / sizeof(std::int64_t)); ++l) all &= m[l];
  return all != 0;
}

// fdlibm e_rem_pio2.c: 2/pi, and pi/2 in pieces of at most 33 significant bits plus a tail.
inline constexpr double kTwoOverPi = 6.36619772367581382433e-01;  // 0x3FE45F30 6DC9C883
inline constexpr double kPio2Part1 = 1.57079632673412561417e+00;  // pio2_1  0x3FF921FB 54400000
inline constexpr double kPio2Part2 = 6.07710050630396597660e-11;  // pio2_2  0x3DD0B461 1A600000
inline constexpr double kPio2Part3 = 2.02226624871116645580e-21;  // pio2_3  0x3BA3198A 2E000000
inline constexpr double kPio2Tail = 8.47842766036889956997e-32;   // pio2_3t 0x397B839A 252049C1
// Adding 1.5 * 2^52 to 0 <= v < 2^51 leaves a double with ulp 1, so the sum is rounded to the
// nearest integer (ties to even) and subtracting it back is exact; the integer is also the low
// mantissa bits of the sum.
inline constexpr double kRoundShift = 0x1.8p52;

// fdlibm k_sin.c: sin(r) ~ r + S1 r^3 + ... + S6 r^13 on |r| <= pi/4, relative error < 2^-58.
inline constexpr double kS1 = -1.66666666666666324348e-01;  // 0xBFC55555 55555549
inline constexpr double kS2 = 8.33333333332248946124e-03;   // 0x3F811111 1110F8A6
inline constexpr double kS3 = -1.98412698298579493134e-04;  // 0xBF2A01A0 19C161D5
inline constexpr double kS4 = 2.75573137070700676789e-06;   // 0x3EC71DE3 57B1FE7D
inline constexpr double kS5 = -2.50507602534068634195e-08;  // 0xBE5AE5E6 8A2B9CEB
inline constexpr double kS6 = 1.58969099521155010221e-10;   // 0x3DE5D93A 5ACFD57C
// fdlibm k_cos.c: cos(r) ~ 1 - r^2/2 + C1 r^4 + ... + C6 r^14 on |r| <= pi/4, error < 2^-58.
inline constexpr double kC1 = 4.16666666666666019037e-02;   // 0x3FA55555 5555554C
inline constexpr double kC2 = -1.38888888888741095749e-03;  // 0xBF56C16C 16C15177
inline constexpr double kC3 = 2.48015872894767294178e-05;   // 0x3EFA01A0 19CB1590
inline constexpr double kC4 = -2.75573143513906633035e-07;  // 0xBE927E4F 809C52AD
inline constexpr double kC5 = 2.08757232129817482790e-09;   // 0x3E21EE9E BDB4B1C4
inline constexpr double kC6 = -1.13596475577881948265e-11;  // 0xBDA8FAE9 BE8838D4

// r = hi + lo = a - k pi/2 for 0 <= a <= kSinCosFastBound, and n whose low 2 bits are k mod 4.
//
// Why it is exact enough: k <= 2^20 has at most 20 significant bits and P1, P2, P3 at most 33,
// so the w_i = k P_i are exact. t1 = a - w1 is exact by Sterbenz (a / w1 is in [1/2, 2] for
// k >= 1; t1 = a for k = 0). t1 is a multiple of 2^-53 (ulp(a) >= 2^-53 once k >= 1, lsb(P1) =
// 2^-30) and w2 of 2^-65 (lsb(P2)), so s = t1 - w2 is exact whenever |s| < 2^-12; and if
// |t1| < |w2| (<= 2^20 P2 < 2^-13), then |s| < 2^-12. So the Fast2Sum error e = (t1 - s) - w2
// is exact either way (0 when s is). Likewise s is a multiple of 2^-65 and w3 (<= 2^-48.7) of
// 2^-96, so s2 = s - w3 is exact when |s2| < 2^-43, which covers |s| < |w3|, and e3 =
// (s - s2) - w3 is exact. Hence a - k (P1 + P2 + P3) = s2 + e + e3 exactly. For |r| < 2^-43,
// e = e3 = 0 and tail = -k P3t rounded (error < 2^-137); otherwise tail is e + e3 - k P3t within
// 2^-105 |r|. hi + lo = s2 + tail exactly (Fast2Sum, |tail| << |s2|). With pi/2 - (P1 + P2 + P3 +
// P3t) < 2^-159 (times k: < 2^-139), hi + lo = a - k pi/2 within 2^-136 + 2^-105 |r|. No double
// in range is nearer than 2^-60.5 to a multiple of pi/2 (the nearest, 0x1.6c6cbc45dc8dep+5, to
// 29 pi/2: found by trying the double nearest k pi/2 for every k <= 2^20), so hi + lo is r to a
// relative 2^-74.
template <class T>
void Reduce(const T& a, T& hi, T& lo, Bits<T>& n) {
  const T biased = a * kTwoOverPi + kRoundShift;
  const T k = biased - kRoundShift;
  n = __builtin_bit_cast(Bits<T>, biased);
  const T t1 = a - k * kPio2Part1;
  const T w2 = k * kPio2Part2;
  const T s = t1 - w2;
  const T e = (t1 - s) - w2;
  const T w3 = k * kPio2Part3;
  const T s2 = s - w3;
  const T e3 = (s - s2) - w3;
  const T tail = (e + e3) - k * kPio2Tail;
  hi = s2 + tail;
  lo = (s2 - hi) + tail;
}

// sin(x + y) and cos(x + y) for |x + y| <= pi/4 and |y| <= ulp(x) / 2: fdlibm's __kernel_sin
// (iy = 1 form) and __kernel_cos, with the polynomials split in two halves for instruction
// parallelism (FreeBSD k_sin.c / k_cos.c). sin(x + y) ~ sin(x) + y (1 - x^2/2) and
// cos(x + y) ~ cos(x) - x y carry the tail.
template <class T>
void Kernels(const T& x, const T& y, T& sin_r, T& cos_r) {
  const T z = x * x;
  const T w = z * z;
  const T v = z * x;
  const T rs = kS2 + z * (kS3 + z * kS4) + z * w * (kS5 + z * kS6);
  sin_r = x - ((z * (0.5 * y - v * rs) - y) - v * kS1);
  const T rc = z * (kC1 + z * (kC2 + z * kC3)) + w * w * (kC4 + z * (kC5 + z * kC6));
  const T hz = 0.5 * z;
  const T one_minus_hz = 1.0 - hz;  // rounded; the error, (1 - it) - hz, is exact (Sterbenz)
  cos_r = one_minus_hz + (((1.0 - one_minus_hz) - hz) + (z * rc - x * y));
}

// The fast path, valid per lane for a = |x| <= kSinCosFastBound; sign is the sign bit of x.
template <class T>
void SinCosInRange(const Bits<T>& sign, const T& a, T& s, T& c) {
  T hi, lo;
  Bits<T> n;
  Reduce(a, hi, lo, n);
  T sin_r, cos_r;
  Kernels(hi, lo, sin_r, cos_r);
  // sin(a) = (s, c, -s, -c)[k mod 4] and cos(a) = (c, -s, -c, s)[k mod 4]: swap where k is odd,
  // negate sin where bit 1 of k is set and cos where bit 1 of k + 1 is; sin(x) = sign(x) sin(a).
  const Bits<T> sin_bits = __builtin_bit_cast(Bits<T>, sin_r);
  const Bits<T> cos_bits = __builtin_bit_cast(Bits<T>, cos_r);
  const Bits<T> swap = 0 - (n & 1);  // all ones where k is odd
  const Bits<T> sin_a = (cos_bits & swap) | (sin_bits & ~swap);
  const Bits<T> cos_a = (sin_bits & swap) | (cos_bits & ~swap);
  s = __builtin_bit_cast(T, sin_a ^ ((n << 62) & kSignBit) ^ sign);
  c = __builtin_bit_cast(T, cos_a ^ (((n + 1) << 62) & kSignBit));
}

}  // namespace vmath_internal

// s = sin(x), c = cos(x), per lane, for T = double or a GCC vector of doubles (vector_size 16,
// 32 or 64). Max error 0.78 ulp; lanes of a vector get exactly the bits of the double version.
// s or c may alias x.
template <class T>
void SinCos(const T& x, T& s, T& c) {
  static_assert(std::is_same_v<T, double> || vmath_internal::DoubleVector<T>,
                "SinCos takes double or a GCC vector of doubles");
  using vmath_internal::Bits;
  const T xv = x;  // s or c may be x
  const Bits<T> sign = __builtin_bit_cast(Bits<T>, xv) & vmath_internal::kSignBit;
  const T a = __builtin_bit_cast(T, __builtin_bit_cast(Bits<T>, xv) ^ sign);  // |x|
  if (vmath_internal::AllLanes(a <= kSinCosFastBound)) [[likely]] {
    vmath_internal::SinCosInRange(sign, a, s, c);
  } else if constexpr (std::is_same_v<T, double>) {
    s = std::sin(xv);
    c = std::cos(xv);
  } else {
    // Rare: some lane is beyond the bound, inf or NaN; every lane as the scalar path does it.
    for (int l = 0; l < vmath_internal::kLanes<T>; ++l) {
      double sl, cl;
      SinCos(static_cast<double>(xv[l]), sl, cl);
      s[l] = sl;
      c[l] = cl;
    }
  }
}

template <class T>
T Sin(const T& x) {
  T s, c;
  SinCos(x, s, c);
  return s;
}

template <class T>
T Cos(const T& x) {
  T s, c;
  SinCos(x, s, c);
  return c;
}

}  // namespace tadell
