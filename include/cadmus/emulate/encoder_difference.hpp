// The spindle's speed measurement (thesis section 5.2.1): an encoder emulator
// on the shaft angle, a quadrature counter on its A/B lines, and the counter's change
// over each sampling period.
#pragma once

#include <cstdint>
#include <optional>

#include "cadmus/emulate/encoder_channel.hpp"
#include "cadmus/emulate/encoder_emulator.hpp"
#include "cadmus/emulate/quadrature_decoder.hpp"

namespace cadmus::emulate {

// The counter is 16 bits wide, as a hardware quadrature counter is: the
// difference is taken modulo 2^16 as a signed number, so it is right across the
// counter's wrap as long as fewer than 32768 counts pass in one period. The
// emulator spreads a period's edges over kMaxCommandEdges ticks, one tick apart
// at the least: up to 32767 edges a period reach the counter, any more are
// carried into the next period (never lost). Only the edge order matters here;
// their timing inside the period is not observed.
class EncoderDifference final : public EncoderChannel {
 public:
  // Throws cadmus::Error(invalid_argument) for pulses per revolution outside
  // 1..2^31 (the encoder emulator's rule).
  explicit EncoderDifference(std::int64_t pulses_per_revolution);

  // The period that ends with the shaft at `angle_rad`: its edges go through the
  // decoder, and the result is the counter's change since the previous call. The
  // first call only sets where the shaft starts and gives 0. A non-finite angle
  // gives nullopt and changes nothing.
  [[nodiscard]] std::optional<std::int32_t> period(double angle_rad) noexcept override;

  // The decoder's 16-bit counter, as the controller's hardware would hold it.
  [[nodiscard]] std::uint16_t counter() const noexcept {
    return static_cast<std::uint16_t>(decoder_.count());
  }
  [[nodiscard]] std::int64_t illegal_transitions() const noexcept {
    return decoder_.illegal_transitions();
  }
  [[nodiscard]] std::int64_t counts_per_revolution() const noexcept {
    return emulator_.counts_per_revolution();
  }

 private:
  EncoderEmulator emulator_;
  QuadratureDecoder decoder_;
  bool started_ = false;
};

}  // namespace cadmus::emulate
