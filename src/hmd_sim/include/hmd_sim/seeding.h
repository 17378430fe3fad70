#pragma once

#include <cstdint>

namespace hmd_sim {

//! SplitMix64's output function: spreads nearby inputs over the whole 64-bit range.
inline uint64_t splitMix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

//! A seed for item `index` (trajectory, episode, stream) of a run seeded with `seed`, decorrelated
//! from its neighbours.
inline uint64_t mixSeed(uint64_t seed, uint64_t index) {
  return splitMix64(seed * 0x9E3779B97F4A7C15ULL + index + 0x632BE59BD9B4E019ULL);
}

}  // namespace hmd_sim
