// core: seeded random numbers. Every random draw in orangesim goes through an Rng made from an
// explicit seed, so the same seed gives the same results on the same machine.
#pragma once

#include <cstdint>
#include <random>

namespace orangesim {

using Rng = std::mt19937_64;

// An independent stream for item `index` of a run seeded with `seed` (SplitMix64 mixing), so
// parallel or resumed work draws the same numbers as a serial run.
inline Rng streamRng(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return Rng(z ^ (z >> 31));
}

inline double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline int uniformInt(Rng& rng, int lo, int hi_inclusive) {
  return std::uniform_int_distribution<int>(lo, hi_inclusive)(rng);
}

}  // namespace orangesim
