// What a pwm register is carried over: a 10-bit value in, the value the receiving end
// measured out, one PWM period per call. emulate::PwmLine is the C++ one; the FPGA
// receiver core as a Verilator model is the other (cadmus/verilated/cores.hpp).
#pragma once

#include <cstdint>

namespace cadmus::emulate {

class PwmChannel {
 public:
  virtual ~PwmChannel() = default;
  // Sends one period carrying `value` (above 1023 is 100 %) and returns what the
  // receiver holds at the period's end.
  [[nodiscard]] virtual std::uint16_t transmit(std::uint16_t value) noexcept = 0;

 protected:
  PwmChannel() = default;
  PwmChannel(const PwmChannel&) = default;
  PwmChannel& operator=(const PwmChannel&) = default;
};

}  // namespace cadmus::emulate
