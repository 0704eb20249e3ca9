// What a pwm sensor with an encoder carries: the change of the controller's
// quadrature counter over each period, for the shaft angle at the period's end.
// emulate::EncoderDifference is the C++ one; the FPGA encoder core as a Verilator
// model is the other (cadmus/verilated/cores.hpp).
#pragma once

#include <cstdint>
#include <optional>

namespace cadmus::emulate {

class EncoderChannel {
 public:
  virtual ~EncoderChannel() = default;
  // The period that ends with the shaft at `angle_rad`: the counter's change since the
  // previous call; the first call only sets where the shaft starts and gives 0.
  // nullopt (and nothing changes) for an angle the emulator cannot take.
  [[nodiscard]] virtual std::optional<std::int32_t> period(double angle_rad) noexcept = 0;

 protected:
  EncoderChannel() = default;
  EncoderChannel(const EncoderChannel&) = default;
  EncoderChannel& operator=(const EncoderChannel&) = default;
};

}  // namespace cadmus::emulate
