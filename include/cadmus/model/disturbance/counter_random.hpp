// Counter-based pseudo-random numbers for the random disturbance sources (thesis
// section 6.3.1): the draw for step k is a pure hash of (seed, stream, k).
#pragma once

#include <cstdint>

namespace cadmus::model::disturbance_detail {

// Golden-ratio increment of Steele, Lea and Flood's SplitMix64 (2014).
inline constexpr std::uint64_t splitmix_gamma = 0x9e3779b97f4a7c15ULL;

// SplitMix64's output function: a bijection of 64-bit words whose outputs for
// consecutive inputs key + i * gamma pass BigCrush.
[[nodiscard]] constexpr std::uint64_t splitmix_mix(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The key of one stream. Both numbers go through the mixer so that nearby
// seeds or stream ids (0, 1, 2, ...) give unrelated keys; two streams overlap
// only if their keys differ by i * gamma with i below the run length, a chance
// of about run length / 2^64.
[[nodiscard]] constexpr std::uint64_t stream_key(std::uint64_t seed,
                                                 std::uint64_t stream) noexcept {
  return splitmix_mix(splitmix_mix(seed + splitmix_gamma) ^
                      splitmix_mix(stream + 2 * splitmix_gamma));
}

// The 64 random bits of step k: SplitMix64's k-th output for this key.
// Random access in O(1), so sample(k) needs no state.
[[nodiscard]] constexpr std::uint64_t step_bits(std::uint64_t key, std::int64_t step) noexcept {
  return splitmix_mix(key + static_cast<std::uint64_t>(step) * splitmix_gamma);
}

// The top 53 bits as a double strictly inside (0, 1): (i + 1/2) / 2^53, so a
// quantile function never sees 0 or 1.
[[nodiscard]] constexpr double open_unit_interval(std::uint64_t bits) noexcept {
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1p-53;
}

}  // namespace cadmus::model::disturbance_detail
