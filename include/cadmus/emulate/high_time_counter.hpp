// The counter inside a PWM receiver: clock ticks spent high since a restart
// (thesis section 5.2.3.2, Fig. 5.10).
#pragma once

#include <cstdint>

namespace cadmus::emulate {

// A level is held from the tick it is set up to the tick before the next
// change, so the ticks counted between a restart at s and a reading at t are
// those in [s, t) with the input high: exactly what a clocked counter sees.
class HighTimeCounter {
 public:
  explicit HighTimeCounter(bool level = false, std::int64_t since_tick = 0) noexcept
      : level_(level), since_(since_tick) {}

  // Counting starts again from zero at `tick`; the level is kept.
  void restart(std::int64_t tick) noexcept {
    since_ = tick;
    high_ = 0;
  }

  // The input takes `level` from `tick` on (tick >= the last restart or change).
  void set_level(std::int64_t tick, bool level) noexcept {
    high_ = high_ticks_at(tick);
    since_ = tick;
    level_ = level;
  }

  // High ticks in [restart, tick).
  [[nodiscard]] std::int64_t high_ticks_at(std::int64_t tick) const noexcept {
    return high_ + (level_ ? tick - since_ : 0);
  }
  [[nodiscard]] bool level() const noexcept { return level_; }

 private:
  bool level_;
  std::int64_t since_;
  std::int64_t high_ = 0;
};

}  // namespace cadmus::emulate
