// The 32-bit command word an encoder emulator core takes once per period
// (listings B.10, B.19; departure D17, docs/sources.md): bit 31 direction, 30-16 count, 15-0 delay.
#pragma once

#include <cstdint>

namespace cadmus::emulate {

// Largest edge count one word carries (15 bits) and largest inter-edge delay
// in core clock ticks (16 bits).
inline constexpr std::int64_t kMaxCommandEdges = 0x7FFF;
inline constexpr std::int64_t kMaxCommandDelayTicks = 0xFFFF;

// Bit 31 set means the core counts down (counter-clockwise); bits 30-16 are the
// number of edges to emit; bits 15-0 the clock ticks between edges (the first
// edge comes one delay after the word is latched).
inline constexpr std::uint32_t kCommandDirectionBit = 0x8000'0000U;
inline constexpr int kCommandCountShift = 16;

// A word's fields, decoded.
struct EncoderCommand {
  bool count_down = false;
  std::int64_t edge_count = 0;   // 0..kMaxCommandEdges
  std::int64_t delay_ticks = 0;  // 0..kMaxCommandDelayTicks
  // The count with its direction: negative when counting down.
  [[nodiscard]] constexpr std::int64_t signed_edges() const noexcept {
    return count_down ? -edge_count : edge_count;
  }
  friend constexpr bool operator==(const EncoderCommand&, const EncoderCommand&) = default;
};

// The result of packing: the word, the part of the requested signed count that
// did not fit (to be carried into the next word, never dropped), and whether
// the delay had to be clamped into 0..65535.
struct PackedEncoderCommand {
  std::uint32_t word = 0;
  std::int64_t carried_edges = 0;
  bool delay_clamped = false;
};

// Packs a signed edge count (positive = up/clockwise) and a delay. The count
// saturates at 32767 per word with the rest returned as carried_edges (same
// sign); the delay saturates into 0..65535. A zero count packs as direction 0.
[[nodiscard]] constexpr PackedEncoderCommand pack_encoder_command(
    std::int64_t signed_edges, std::int64_t delay_ticks) noexcept {
  const bool down = signed_edges < 0;
  // Magnitude without negating INT64_MIN: the saturation bound is far smaller.
  const std::int64_t magnitude =
      down ? (signed_edges < -kMaxCommandEdges ? kMaxCommandEdges : -signed_edges)
           : (signed_edges > kMaxCommandEdges ? kMaxCommandEdges : signed_edges);
  const std::int64_t sent = down ? -magnitude : magnitude;
  std::int64_t delay = delay_ticks;
  bool clamped = false;
  if (delay < 0) {
    delay = 0;
    clamped = true;
  } else if (delay > kMaxCommandDelayTicks) {
    delay = kMaxCommandDelayTicks;
    clamped = true;
  }
  std::uint32_t word = (static_cast<std::uint32_t>(magnitude) << kCommandCountShift) |
                       static_cast<std::uint32_t>(delay);
  if (down && magnitude != 0) word |= kCommandDirectionBit;
  return {word, signed_edges - sent, clamped};
}

// Every 32-bit word decodes to some command: the fields cannot overlap.
[[nodiscard]] constexpr EncoderCommand unpack_encoder_command(std::uint32_t word) noexcept {
  return {(word & kCommandDirectionBit) != 0,
          static_cast<std::int64_t>((word >> kCommandCountShift) & 0x7FFFU),
          static_cast<std::int64_t>(word & 0xFFFFU)};
}

}  // namespace cadmus::emulate
