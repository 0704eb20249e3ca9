// Synchronised PWM receiver for non-real-time runs: a sync edge opens a window of
// one PWM period whose end latches the count and triggers the step (thesis section 5.2.3.2).
#pragma once

#include <cstdint>

#include "cadmus/emulate/high_time_counter.hpp"

namespace cadmus::emulate {

// What opens a counting window.
enum class PwmSyncSource {
  sync_line_falling_edge,  // a separate (or shared global) sync line falls
  input_rising_edge,       // the PWM input itself rises; needs 0 < duty < 100 %
};

// A sync at tick s opens the window [s, s + P); at s + P the high ticks seen in
// it are latched and that latch is the step trigger. Time between a window's
// end and the next sync is ignored. A sync while a window is open is counted
// in ignored_syncs() and changes nothing, so every accepted sync triggers
// exactly once; a sync exactly at a window's end first closes that window,
// then opens the next (back-to-back periods). With input_rising_edge, a duty
// of 0 or 100 % has no rising edge and so never triggers: the reason the
// thesis asks for a duty strictly inside (0, 100 %) in that mode (section 5.2.3.2).
// Edges come in non-decreasing tick order; an older one is counted in
// out_of_order_edges() and ignored.
class SyncedPwmReceiver {
 public:
  // Throws cadmus::Error(invalid_argument) for a period that is not positive.
  // The sync line idles high (a falling edge marks a period's beginning).
  SyncedPwmReceiver(std::int64_t period_ticks, PwmSyncSource source,
                    bool initial_input_level = false, bool initial_sync_level = true);

  // Each returns true when a window ended at or before `tick`: the step trigger.
  bool on_input_edge(std::int64_t tick, bool level) noexcept;
  // Only used with sync_line_falling_edge; otherwise counted as ignored.
  bool on_sync_edge(std::int64_t tick, bool level) noexcept;
  bool advance_to(std::int64_t tick) noexcept;

  // The last latched high time and duty = high / period (0 before any latch).
  [[nodiscard]] std::int64_t high_ticks() const noexcept { return latched_high_; }
  [[nodiscard]] double duty() const noexcept {
    return static_cast<double>(latched_high_) / static_cast<double>(period_);
  }
  [[nodiscard]] std::int64_t period_ticks() const noexcept { return period_; }
  [[nodiscard]] PwmSyncSource source() const noexcept { return source_; }
  [[nodiscard]] bool window_open() const noexcept { return open_; }
  // Where the open window ends (meaningful while window_open()).
  [[nodiscard]] std::int64_t window_end_tick() const noexcept { return end_; }
  [[nodiscard]] std::int64_t accepted_syncs() const noexcept { return syncs_; }
  [[nodiscard]] std::int64_t latches() const noexcept { return latches_; }
  [[nodiscard]] std::int64_t ignored_syncs() const noexcept { return ignored_syncs_; }
  [[nodiscard]] std::int64_t out_of_order_edges() const noexcept { return out_of_order_; }

 private:
  bool accept_time(std::int64_t tick) noexcept;
  void sync(std::int64_t tick) noexcept;

  std::int64_t period_;
  PwmSyncSource source_;
  HighTimeCounter counter_;
  bool sync_level_;
  bool open_ = false;
  std::int64_t end_ = 0;
  std::int64_t last_tick_;
  std::int64_t latched_high_ = 0;
  std::int64_t syncs_ = 0;
  std::int64_t latches_ = 0;
  std::int64_t ignored_syncs_ = 0;
  std::int64_t out_of_order_ = 0;
};

}  // namespace cadmus::emulate
