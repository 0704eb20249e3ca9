// The five register encodings between raw bits and engineering values (docs/protocols.md,
// "Registers"; listing B.11: the thesis's torques are (raw - 512) x 0.0625 N m).
#pragma once

#include <cstdint>

#include "cadmus/link/register_map.hpp"

namespace cadmus::link {

enum class EncodeStatus { in_range, saturated, not_finite };

struct Encoded {
  std::uint32_t raw = 0;  // 16 bits, or 32 for float32 (high half in bits 31..16)
  EncodeStatus status = EncodeStatus::in_range;
};

// The raw bits that represent `value`, rounded to the nearest raw count (pwm: 0..1023, the
// 10-bit value before it goes on the line). Out of range: the
// nearest end, status saturated. NaN (and infinity for a counter, which has no ends): status
// not_finite, raw 0.
[[nodiscard]] Encoded encode(const RegisterSpec& spec, double value) noexcept;

// The engineering value of raw bits (16, or 32 for float32).
[[nodiscard]] double decode(const RegisterSpec& spec, std::uint32_t raw) noexcept;

// Registers a spec occupies: 2 for float32, else 1.
[[nodiscard]] constexpr int width(Encoding encoding) noexcept {
  return encoding == Encoding::float32 ? 2 : 1;
}

}  // namespace cadmus::link
