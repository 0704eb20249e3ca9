// A 10-bit value through a PWM generator and receiver (thesis sections 5.2.1 and 5.2.3).
#include "cadmus/emulate/pwm_line.hpp"

#include <string>

#include "cadmus/emulate/pwm_duty.hpp"
#include "cadmus/error.hpp"

namespace cadmus::emulate {
namespace {

std::int64_t checked_phase(std::int64_t period_ticks, std::int64_t phase_ticks) {
  if (period_ticks > 0 && (phase_ticks < 0 || phase_ticks >= period_ticks))
    throw Error(ErrorCode::invalid_argument,
                "PWM line: receiver phase must be in 0.." + std::to_string(period_ticks - 1) +
                    " ticks, got " + std::to_string(phase_ticks));
  return phase_ticks;
}

}  // namespace

// The generator checks the period first (members are built in declaration order).
PwmLine::PwmLine(std::int64_t period_ticks, std::int64_t receiver_phase_ticks)
    : generator_(period_ticks),
      receiver_(period_ticks, checked_phase(period_ticks, receiver_phase_ticks)) {}

std::uint16_t PwmLine::transmit(std::uint16_t value) noexcept {
  const std::int64_t period = generator_.period_ticks();
  for (const PwmEdge& e : generator_.next_period(high_ticks_for_10bit(value, period)))
    (void)receiver_.on_edge(e.tick, e.level);
  (void)receiver_.advance_to(generator_.next_period_start_tick());
  ++periods_;
  return high_ticks_to_10bit(receiver_.high_ticks(), period);
}

}  // namespace cadmus::emulate
