// The free-running PWM receiver's latching (thesis section 5.2.3.2).
#include "cadmus/emulate/pwm_receiver.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "cadmus/error.hpp"

namespace cadmus::emulate {

PwmReceiver::PwmReceiver(std::int64_t period_ticks, std::int64_t start_tick, bool initial_level)
    : period_(period_ticks),
      start_(start_tick),
      next_end_(start_tick + period_ticks),
      last_tick_(std::numeric_limits<std::int64_t>::min()),
      counter_(initial_level, start_tick) {
  if (period_ticks <= 0) {
    throw Error(ErrorCode::invalid_argument,
                "PWM receiver: period must be a positive number of ticks, got " +
                    std::to_string(period_ticks));
  }
}

std::int64_t PwmReceiver::advance_to(std::int64_t tick) noexcept {
  // An edge may not go back behind a time already reached.
  last_tick_ = std::max(last_tick_, tick);
  if (tick < next_end_) return 0;
  // The period being counted ends first; every later whole period before
  // `tick` held one level throughout, so they need no loop.
  latched_high_ = counter_.high_ticks_at(next_end_);
  const std::int64_t ended = 1 + (tick - next_end_) / period_;
  if (ended > 1) latched_high_ = counter_.level() ? period_ : 0;
  next_end_ += ended * period_;
  counter_.restart(next_end_ - period_);
  latches_ += ended;
  return ended;
}

std::int64_t PwmReceiver::on_edge(std::int64_t tick, bool level) noexcept {
  if (tick < last_tick_) {
    ++out_of_order_;
    return 0;
  }
  last_tick_ = tick;
  const std::int64_t ended = advance_to(tick);
  counter_.set_level(std::max(tick, start_), level);
  return ended;
}

}  // namespace cadmus::emulate
