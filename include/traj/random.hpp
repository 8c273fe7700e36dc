#pragma once
// Counter-based random numbers: every draw is a pure function of
// (seed, sample index, stream), so sample i of a run is the same whichever
// shard, thread or order computes it. SplitMix64 (Steele, Lea & Flood 2014)
// is the mixing function; normals come from Box-Muller on two such draws.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "traj/api.hpp"

namespace traj TRAJ_API {

// The SplitMix64 finaliser: a bijective 64-bit mix.
constexpr std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// 64 random bits for (seed, sample, stream).
constexpr std::uint64_t counter_bits(std::uint64_t seed, std::uint64_t sample, std::uint64_t stream) {
  return splitmix64(splitmix64(splitmix64(seed) ^ sample) ^ stream);
}

// Uniform on (0, 1]: 53 random bits, never 0 (so log() is finite).
inline double counter_uniform(std::uint64_t seed, std::uint64_t sample, std::uint64_t stream) {
  return static_cast<double>((counter_bits(seed, sample, stream) >> 11) + 1) * 0x1.0p-53;
}

// Standard normal for (seed, sample, parameter): Box-Muller on streams 2p and 2p+1.
inline double counter_normal(std::uint64_t seed, std::uint64_t sample, std::uint64_t parameter) {
  const double u1 = counter_uniform(seed, sample, 2 * parameter);
  const double u2 = counter_uniform(seed, sample, 2 * parameter + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace traj
