// Windows opened by a sync edge, latched one period later (thesis section 5.2.3,
// thesis 5.2.3.2, Fig. 5.11).
#include "cadmus/emulate/synced_pwm_receiver.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "cadmus/error.hpp"

namespace cadmus::emulate {

SyncedPwmReceiver::SyncedPwmReceiver(std::int64_t period_ticks, PwmSyncSource source,
                                     bool initial_input_level, bool initial_sync_level)
    : period_(period_ticks),
      source_(source),
      counter_(initial_input_level),
      sync_level_(initial_sync_level),
      last_tick_(std::numeric_limits<std::int64_t>::min()) {
  if (period_ticks <= 0) {
    throw Error(ErrorCode::invalid_argument,
                "synchronised PWM receiver: period must be a positive number of ticks, got " +
                    std::to_string(period_ticks));
  }
}

bool SyncedPwmReceiver::advance_to(std::int64_t tick) noexcept {
  last_tick_ = std::max(last_tick_, tick);
  if (!open_ || tick < end_) return false;
  latched_high_ = counter_.high_ticks_at(end_);
  open_ = false;
  ++latches_;
  return true;
}

bool SyncedPwmReceiver::accept_time(std::int64_t tick) noexcept {
  if (tick < last_tick_) {
    ++out_of_order_;
    return false;
  }
  return true;
}

void SyncedPwmReceiver::sync(std::int64_t tick) noexcept {
  if (open_) {
    ++ignored_syncs_;
    return;
  }
  open_ = true;
  end_ = tick + period_;
  counter_.restart(tick);
  ++syncs_;
}

bool SyncedPwmReceiver::on_input_edge(std::int64_t tick, bool level) noexcept {
  if (!accept_time(tick)) return false;
  // A window ending at this tick closes before the edge counts toward the next.
  const bool latched = advance_to(tick);
  const bool rising = !counter_.level() && level;
  // Outside a window only the level matters: the next sync restarts the count.
  if (open_) {
    counter_.set_level(tick, level);
  } else {
    counter_ = HighTimeCounter(level, tick);
  }
  if (rising && source_ == PwmSyncSource::input_rising_edge) sync(tick);
  return latched;
}

bool SyncedPwmReceiver::on_sync_edge(std::int64_t tick, bool level) noexcept {
  if (source_ != PwmSyncSource::sync_line_falling_edge) {
    ++ignored_syncs_;
    return false;
  }
  if (!accept_time(tick)) return false;
  const bool latched = advance_to(tick);
  const bool falling = sync_level_ && !level;
  sync_level_ = level;
  if (falling) sync(tick);
  return latched;
}

}  // namespace cadmus::emulate
