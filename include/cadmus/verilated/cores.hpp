// The FPGA cores of hw/rtl as Verilator models behind the emulators' interfaces, so that
// a scenario's `emulator: {verilated: ...}` runs the logic that goes into the chip
// (hw/README.md "In a scenario"). A build without Verilator (CADMUS_BUILD_HW off, or
// Verilator not installed) has none, and says so instead of falling back to C++.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cadmus/emulate/encoder_channel.hpp"
#include "cadmus/emulate/pwm_channel.hpp"

namespace cadmus::verilated {

enum class Core {
  encoder,       // rtl/encoder_emulator.v in place of emulate::EncoderDifference's emulator
  pwm_receiver,  // rtl/pwm_receiver.v in place of emulate::PwmLine's receiver
};

struct CoreName {
  std::string_view name;  // as a scenario writes it
  Core core;
};
inline constexpr std::array<CoreName, 2> core_names{{{"encoder", Core::encoder},
                                                     {"pwm_receiver", Core::pwm_receiver}}};

// Whether this build has the models.
[[nodiscard]] bool built() noexcept;
// The PWM periods in clock ticks the pwm_receiver model is built for (the core's
// PERIOD_TICKS is fixed at Verilation: CMake's CADMUS_HW_PWM_PERIODS); empty without models.
[[nodiscard]] std::vector<std::int64_t> pwm_periods();
// Empty when `core` can run a line of this period here; otherwise why not and how to
// build it, as a sentence.
[[nodiscard]] std::string unavailable(Core core, std::int64_t pwm_period_ticks);

// The models, each with its own Verilator context. Both throw cadmus::Error
// (invalid_argument) with unavailable()'s sentence, or for the C++ class's bad arguments.
[[nodiscard]] std::unique_ptr<emulate::EncoderChannel> encoder(std::int64_t pulses_per_revolution);
[[nodiscard]] std::unique_ptr<emulate::PwmChannel> pwm_line(std::int64_t period_ticks,
                                                             std::int64_t receiver_phase_ticks);

}  // namespace cadmus::verilated
