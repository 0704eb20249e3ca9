// The pwm_receiver models this build has, one per period (CMake's CADMUS_HW_PWM_PERIODS),
// listed by the source src/CMakeLists.txt generates from pwm_models.cpp.in.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "cadmus/emulate/pwm_channel.hpp"

namespace cadmus::verilated {

struct PwmModel {
  std::int64_t period_ticks;
  std::unique_ptr<emulate::PwmChannel> (*make)(std::int64_t period_ticks, std::int64_t phase_ticks);
};

[[nodiscard]] std::span<const PwmModel> pwm_models() noexcept;

}  // namespace cadmus::verilated
