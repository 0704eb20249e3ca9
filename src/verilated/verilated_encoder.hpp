// rtl/encoder_emulator.v as an EncoderChannel: the core emits each period's edges on
// its A/B outputs, tick by tick, into the controller's 16-bit quadrature counter, in
// place of emulate::EncoderDifference's C++ emulator.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "cadmus/emulate/encoder_channel.hpp"
#include "cadmus/emulate/encoder_emulator.hpp"
#include "cadmus/emulate/quadrature_decoder.hpp"

class VerilatedContext;
class Vcore_encoder;

namespace cadmus::verilated {

class VerilatedEncoder final : public emulate::EncoderChannel {
 public:
  // Throws cadmus::Error(invalid_argument) as EncoderDifference does.
  explicit VerilatedEncoder(std::int64_t pulses_per_revolution);
  ~VerilatedEncoder() override;
  VerilatedEncoder(const VerilatedEncoder&) = delete;
  VerilatedEncoder& operator=(const VerilatedEncoder&) = delete;

  // As EncoderDifference::period; also nullopt for a position more than 2^47 counts
  // from the first, beyond the core's 48-bit position.
  [[nodiscard]] std::optional<std::int32_t> period(double angle_rad) noexcept override;

 private:
  void tick() noexcept;

  // The core takes a count (on the chip, the solver's theta[63:32]): the angle is
  // quantised by the C++ emulator's rule, which is where a count comes from.
  emulate::EncoderEmulator quantiser_;
  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Vcore_encoder> core_;
  emulate::QuadratureDecoder decoder_;
  std::int64_t origin_ = 0;  // the first count: the core's reset count 0 stands for it
  bool started_ = false;
};

}  // namespace cadmus::verilated
