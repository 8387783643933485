#pragma once
// SplitMix64 (Steele, Lea & Flood, OOPSLA 2014): the seeding mixer behind every seeded Monte Carlo here, so a case
// can be rerun from (seed, index) alone whatever the thread count.
#include <cstdint>

namespace dtes {

// Stateless: the SplitMix64 output for state z (one step from z).
inline constexpr std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
// The generator form: returns the next output and advances the state.
inline std::uint64_t splitmix64_next(std::uint64_t& state) {
  const std::uint64_t out = splitmix64(state);
  state += 0x9E3779B97F4A7C15ULL;
  return out;
}

}  // namespace dtes
