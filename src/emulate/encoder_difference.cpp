// Encoder counts per period through the emulator and a 16-bit quadrature counter.
#include "cadmus/emulate/encoder_difference.hpp"

#include <cmath>

#include "cadmus/emulate/quadrature_levels.hpp"

namespace cadmus::emulate {

EncoderDifference::EncoderDifference(std::int64_t pulses_per_revolution)
    : emulator_(pulses_per_revolution, kMaxCommandEdges) {}

std::optional<std::int32_t> EncoderDifference::period(double angle_rad) noexcept {
  const auto count = emulator_.quantise(angle_rad);
  if (!count) return std::nullopt;
  if (!started_) {
    // The lines start at the shaft's first position: no edges for getting there.
    (void)emulator_.set_position(angle_rad);  // quantise() accepted it above
    decoder_ = QuadratureDecoder(levels_for_count(*count), *count);
    started_ = true;
    return 0;
  }
  const std::uint16_t before = counter();
  emulator_.begin_period(angle_rad);
  while (const auto edge = emulator_.next_edge()) (void)decoder_.on_edge(*edge);
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(counter() - before));
}

}  // namespace cadmus::emulate
