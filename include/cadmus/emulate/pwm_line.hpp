// One PWM line carrying a 10-bit value: a generator at one end, a free-running receiver
// at the other, on one clock (thesis sections 5.2.1 and 5.2.3.2).
#pragma once

#include <cstdint>

#include "cadmus/emulate/pwm_channel.hpp"
#include "cadmus/emulate/pwm_generator.hpp"
#include "cadmus/emulate/pwm_receiver.hpp"

namespace cadmus::emulate {

// Each transmit() is one PWM period [k P, (k+1) P) on the line, high for
// round(value x P / 1023) ticks. The receiver counts high ticks over its own
// periods [phase + j P, phase + (j+1) P) and latches at each end. After period k
// the latest latch is the window that ended last: with phase 0 it is period k
// itself; with 0 < phase < P it spans the end of period k - 1 and the start of
// period k, as a receiver that is not in step with the sender sees it. The
// result is the 10-bit value nearest to the latched high time / P, so a period
// of fewer than 1023 ticks loses resolution, exactly as the hardware would.
class PwmLine final : public PwmChannel {
 public:
  // Throws cadmus::Error(invalid_argument) for a period that is not positive or a
  // phase outside 0 .. period - 1, naming the value.
  explicit PwmLine(std::int64_t period_ticks, std::int64_t receiver_phase_ticks = 0);

  // Sends one period carrying `value` (above 1023 is 100 %) and returns what the
  // receiver holds at the period's end.
  [[nodiscard]] std::uint16_t transmit(std::uint16_t value) noexcept override;

  [[nodiscard]] std::int64_t period_ticks() const noexcept { return generator_.period_ticks(); }
  [[nodiscard]] std::int64_t periods_sent() const noexcept { return periods_; }

 private:
  PwmGenerator generator_;
  PwmReceiver receiver_;
  std::int64_t periods_ = 0;
};

}  // namespace cadmus::emulate
