// Per-unit random streams (STYLE: "every stochastic unit draws from its own
// stream derived from the root seed").
//
// A stream is named by the root seed and a path of integers (trial, kind,
// task, iteration, ...). Its state is a hash of that path, so a unit's random
// numbers never depend on which thread ran it or on what ran before it.
// The generator is xoshiro256** and the normal deviates come from our own
// ziggurat (core/ziggurat.h; until version 0.2.0 a Box-Muller transform), so
// the numbers do not depend on the standard library's distributions
// (std::normal_distribution is implementation-defined).
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string_view>

#include "core/ziggurat.h"

namespace tadell {

// SplitMix64 step: the standard seeding generator for xoshiro.
inline std::uint64_t SplitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// FNV-1a of a label, so stream paths can use readable names.
constexpr std::uint64_t StreamLabel(std::string_view label) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : label) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    std::uint64_t s = seed;
    for (auto& word : s_) word = SplitMix64(s);
  }

  // The stream for `path` under `root`: each element is folded into the hash
  // with a SplitMix64 round, so {1, 2} and {2, 1} are different streams.
  static Rng ForStream(std::uint64_t root, std::initializer_list<std::uint64_t> path) {
    return ForStream(root, path.begin(), path.size());
  }
  // The same for a path held elsewhere (the Python module's stream keys).
  static Rng ForStream(std::uint64_t root, const std::uint64_t* path, std::size_t length) {
    std::uint64_t h = root ^ 0x6a09e667f3bcc909ULL;
    std::uint64_t tmp = h;
    h = SplitMix64(tmp);
    for (std::size_t i = 0; i < length; ++i) {
      tmp = h ^ (path[i] + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
      h = SplitMix64(tmp);
    }
    return Rng(h);
  }

  std::uint64_t NextU64() {
    const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  // Uniform on [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

  // Uniform integer in [0, n), n > 0, without modulo bias (rejection).
  std::uint64_t UniformInt(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t x = NextU64();
    while (x >= limit) x = NextU64();
    return x % n;
  }

  // Standard normal deviate: the 256-layer ziggurat (Marsaglia & Tsang
  // 2000), one NextU64() per draw 99% of the time, no state beyond the
  // generator's (tests/core/normal_test.cc: moments, Kolmogorov-Smirnov).
  double Normal() { return ZigguratNormal(*this); }

 private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  std::uint64_t s_[4];
};

}  // namespace tadell
