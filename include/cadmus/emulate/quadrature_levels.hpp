// The two quadrature channels of an incremental encoder as a function of its
// edge count (thesis section 5.2.3.1): A = c0 xor c1, B = c1.
#pragma once

#include <cstdint>

namespace cadmus::emulate {

// Levels of channels A and B at one instant.
struct QuadratureLevels {
  bool a = false;
  bool b = false;
  friend constexpr bool operator==(QuadratureLevels, QuadratureLevels) = default;
};

// The levels for an edge count, from its two low bits c (two's complement, so
// negative counts continue the same cycle). Counting up gives AB = 00, 10, 11,
// 01, 00, ...: A leads B by a quarter cycle, which is clockwise rotation.
[[nodiscard]] constexpr QuadratureLevels levels_for_count(std::int64_t count) noexcept {
  const auto c = static_cast<std::uint64_t>(count) & 3U;
  const bool c0 = (c & 1U) != 0;
  const bool c1 = (c & 2U) != 0;
  return {c0 != c1, c1};
}

// The inverse: the count modulo 4 (0..3) that the levels encode.
[[nodiscard]] constexpr int phase_of(QuadratureLevels levels) noexcept {
  return (levels.b ? 2 : 0) + (levels.a != levels.b ? 1 : 0);
}

}  // namespace cadmus::emulate
