// Lanes: the arithmetic types of the lock-step episode loop (domain_impl.h).
//
// Lanes<W>::V holds one double per episode of a group of W episodes and
// Lanes<W>::M a mask, one per lane (all ones for true): plain double and bool
// for W = 1; a GCC vector extension type for W = 2 and 8 (V2d, V8d); for
// W = 4 a pair of 2-lane vectors (Q2d), because GCC expands a 32-byte vector
// piecewise when the target has no 32-byte registers (the portable SSE2
// build), while two 16-byte vectors are two independent SSE2 chains the CPU
// overlaps. Arithmetic on V is element-wise, so the compiler emits SIMD
// instructions.
//
// The free functions below (Abs, Sqrt, Select, Any, ...) are overloaded for
// double and for every vector type, and do per lane exactly what the scalar
// version does, with the same IEEE operations in the same order. That is what
// makes the lock-step loop give the same bits as the one-episode loop (W = 1)
// for every episode (tests/domains/lockstep_test.cc), and every rollout kernel
// (core/kernel.h) the same bits as the SSE2 one (tests/domains/kernel_test.cc):
// the only differences could come from contracting a*b+c into a fused
// multiply-add, which GCC would do differently in scalar and vector code and
// for different targets; every build passes -ffp-contract=off (CMakeLists.txt).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "core/vmath.h"

namespace tadell {

using V2d = double __attribute__((vector_size(16)));
using V4d = double __attribute__((vector_size(32)));
using V8d = double __attribute__((vector_size(64)));
using V2m = std::int64_t __attribute__((vector_size(16)));
using V4m = std::int64_t __attribute__((vector_size(32)));
using V8m = std::int64_t __attribute__((vector_size(64)));

template <int W>
struct Lanes;
template <>
struct Lanes<1> {
  using V = double;
  using M = bool;
};
template <>
struct Lanes<2> {
  using V = V2d;
  using M = V2m;
};
// Four lanes as two SSE2 vectors (see the top).
struct Q2d {
  V2d lo, hi;
};
static_assert(sizeof(Q2d) == 4 * sizeof(double));
struct Q2m {
  V2m lo, hi;
};
#define TADELL_Q2_BINARY(op)                                                                  \
  inline Q2d operator op(const Q2d& a, const Q2d& b) { return {a.lo op b.lo, a.hi op b.hi}; } \
  inline Q2d operator op(const Q2d& a, double b) { return {a.lo op b, a.hi op b}; }           \
  inline Q2d operator op(double a, const Q2d& b) { return {a op b.lo, a op b.hi}; }           \
  inline Q2d& operator op##=(Q2d& a, const Q2d& b) { return a = a op b; }
TADELL_Q2_BINARY(+)
TADELL_Q2_BINARY(-)
TADELL_Q2_BINARY(*)
TADELL_Q2_BINARY(/)
#undef TADELL_Q2_BINARY
inline Q2d operator-(const Q2d& a) { return {-a.lo, -a.hi}; }
#define TADELL_Q2_COMPARE(op)                                                                 \
  inline Q2m operator op(const Q2d& a, const Q2d& b) { return {a.lo op b.lo, a.hi op b.hi}; } \
  inline Q2m operator op(const Q2d& a, double b) { return {a.lo op b, a.hi op b}; }
TADELL_Q2_COMPARE(<)
TADELL_Q2_COMPARE(>)
TADELL_Q2_COMPARE(<=)
TADELL_Q2_COMPARE(>=)
#undef TADELL_Q2_COMPARE

template <>
struct Lanes<4> {
  using V = Q2d;
  using M = Q2m;
};
template <>
struct Lanes<8> {
  using V = V8d;
  using M = V8m;
};

// The number of lanes of a value type (1 for double).
template <class T>
inline constexpr int kLaneCount = 1;
template <>
inline constexpr int kLaneCount<V2d> = 2;
template <>
inline constexpr int kLaneCount<V4d> = 4;
template <>
inline constexpr int kLaneCount<V8d> = 8;
template <>
inline constexpr int kLaneCount<Q2d> = 4;

// Lanes of any kind, and the GCC vector types among them.
template <class T>
concept LaneVector = (kLaneCount<T> > 1);
template <class T>
concept GccLaneVector = LaneVector<T> && !std::is_class_v<T>;

// The number of lanes of a mask type (1 for bool).
template <class M>
inline constexpr int kMaskLaneCount = 1;
template <>
inline constexpr int kMaskLaneCount<V2m> = 2;
template <>
inline constexpr int kMaskLaneCount<V4m> = 4;
template <>
inline constexpr int kMaskLaneCount<V8m> = 8;
template <>
inline constexpr int kMaskLaneCount<Q2m> = 4;

template <class M>
concept LaneMask = (kMaskLaneCount<M> > 1);
template <class M>
concept GccLaneMask = LaneMask<M> && !std::is_class_v<M>;

// The mask type of a value type: Lanes<W>::M, except for V4d, the 4-lane type of the AVX2
// kernel (core/kernel.h), whose comparisons give V4m.
template <class T>
struct MaskFor {
  using Type = typename Lanes<kLaneCount<T>>::M;
};
template <>
struct MaskFor<V4d> {
  using Type = V4m;
};
template <class T>
using MaskOf = typename MaskFor<T>::Type;

// --- scalar versions (W = 1) ---
inline double Abs(double x) { return std::abs(x); }
inline double Sqrt(double x) { return std::sqrt(x); }
inline double Select(bool m, double a, double b) { return m ? a : b; }
inline bool Any(bool m) { return m; }
inline bool And(bool a, bool b) { return a && b; }
inline bool Or(bool a, bool b) { return a || b; }
inline bool AndNot(bool a, bool b) { return a && !b; }
inline bool Not(bool m) { return !m; }
inline bool Lane(bool m, int) { return m; }
inline double Lane(double v, int) { return v; }
inline void SetLane(double& v, int, double x) { v = x; }
inline void SetLane(bool& m, int, bool x) { m = x; }
// Finite (not NaN, not infinite).
inline bool IsFinite(double x) { return Abs(x) <= std::numeric_limits<double>::max(); }
template <class T>
T Broadcast(double x) {
  if constexpr (std::is_same_v<T, Q2d>) {
    return {Broadcast<V2d>(x), Broadcast<V2d>(x)};
  } else if constexpr (LaneVector<T>) {
    T v;
    for (int l = 0; l < kLaneCount<T>; ++l) v[l] = x;
    return v;
  } else {
    return x;
  }
}

// W doubles from memory, lane l = p[l] (a load, not W lane inserts).
template <class T>
T LoadLanes(const double* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // Q2d is lo then hi: lanes 0-1, 2-3
  return v;
}

// --- vector versions ---
template <GccLaneVector T>
T Abs(T x) {
  // Clears the sign bit, as fabs does (also of NaN and -0.0).
  using M = MaskOf<T>;
  M magnitude;
  for (int l = 0; l < kLaneCount<T>; ++l) magnitude[l] = 0x7fffffffffffffffLL;
  return reinterpret_cast<T>(reinterpret_cast<M>(x) & magnitude);
}
template <GccLaneVector T>
T Sqrt(T x) {
  // With -fno-math-errno (set for the library) this is one sqrtpd per two
  // lanes; the square root is correctly rounded either way.
  T r;
  for (int l = 0; l < kLaneCount<T>; ++l) r[l] = std::sqrt(x[l]);
  return r;
}
template <GccLaneVector T>
T Select(MaskOf<T> m, T a, T b) {
  // Bit operations, not `m ? a : b`: SSE2 has no 64-bit integer compare, so
  // GCC would lower the vector ?: to a branch per lane.
  using M = MaskOf<T>;
  return reinterpret_cast<T>((reinterpret_cast<M>(a) & m) | (reinterpret_cast<M>(b) & ~m));
}
template <GccLaneVector T>
MaskOf<T> IsFinite(T x) {
  return Abs(x) <= std::numeric_limits<double>::max();
}
template <GccLaneMask M>
bool Any(M m) {
  std::int64_t any = 0;
  for (int l = 0; l < kMaskLaneCount<M>; ++l) any |= m[l];
  return any != 0;
}
template <GccLaneMask M>
M And(M a, M b) {
  return a & b;
}
template <GccLaneMask M>
M Or(M a, M b) {
  return a | b;
}
template <GccLaneMask M>
M AndNot(M a, M b) {
  return a & ~b;
}
template <GccLaneMask M>
M Not(M m) {
  return ~m;
}
template <GccLaneMask M>
bool Lane(M m, int l) {
  return m[l] != 0;
}
template <GccLaneVector T>
double Lane(T v, int l) {
  return v[l];
}
template <GccLaneVector T>
void SetLane(T& v, int l, double x) {
  v[l] = x;
}
template <GccLaneMask M>
void SetLane(M& m, int l, bool x) {
  m[l] = x ? -1 : 0;
}

// --- Q2d / Q2m: each half as its 2-lane vector ---
inline Q2d Abs(const Q2d& x) { return {Abs(x.lo), Abs(x.hi)}; }
inline Q2d Sqrt(const Q2d& x) { return {Sqrt(x.lo), Sqrt(x.hi)}; }
inline Q2d Select(const Q2m& m, const Q2d& a, const Q2d& b) {
  return {Select(m.lo, a.lo, b.lo), Select(m.hi, a.hi, b.hi)};
}
inline Q2m IsFinite(const Q2d& x) { return {IsFinite(x.lo), IsFinite(x.hi)}; }
inline bool Any(const Q2m& m) { return Any(V2m(m.lo | m.hi)); }
inline Q2m And(const Q2m& a, const Q2m& b) { return {a.lo & b.lo, a.hi & b.hi}; }
inline Q2m Or(const Q2m& a, const Q2m& b) { return {a.lo | b.lo, a.hi | b.hi}; }
inline Q2m AndNot(const Q2m& a, const Q2m& b) { return {a.lo & ~b.lo, a.hi & ~b.hi}; }
inline Q2m Not(const Q2m& m) { return {~m.lo, ~m.hi}; }
inline bool Lane(const Q2m& m, int l) { return l < 2 ? m.lo[l] != 0 : m.hi[l - 2] != 0; }
inline double Lane(const Q2d& v, int l) { return l < 2 ? v.lo[l] : v.hi[l - 2]; }
inline void SetLane(Q2d& v, int l, double x) {
  if (l < 2)
    v.lo[l] = x;
  else
    v.hi[l - 2] = x;
}
inline void SetLane(Q2m& m, int l, bool x) {
  if (l < 2)
    m.lo[l] = x ? -1 : 0;
  else
    m.hi[l - 2] = x ? -1 : 0;
}
// core/vmath.h's SinCos, half by half (cart-pole).
inline void SinCos(const Q2d& x, Q2d& s, Q2d& c) {
  SinCos(x.lo, s.lo, c.lo);
  SinCos(x.hi, s.hi, c.hi);
}

}  // namespace tadell
