// Counter-based random numbers: a draw is a pure function of its keys (seed,
// tick or sample, component), so results do not depend on the order or number
// of draws, nothing is stored, and the same keys give the same bits on every
// machine (campaign samples, sensor noise, random pushes).
#pragma once

#include <cstdint>

namespace pb::host {

// splitmix64's finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mix.
inline uint64_t mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Uniform in [0, 1) from the top 53 bits of a mixed key.
inline double unitInterval(uint64_t h) { return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0); }

// Uniform in [0, 1) keyed by (seed, a, b, c).
inline double uniformAt(uint64_t seed, uint64_t a, uint64_t b, uint64_t c = 0) {
  return unitInterval(mix64(mix64(mix64(mix64(seed) ^ a) ^ b) ^ c));
}

}  // namespace pb::host
