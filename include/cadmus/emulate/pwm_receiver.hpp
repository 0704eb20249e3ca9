// Free-running PWM receiver: counts ticks high, latches the count at the end of
// every fixed period and restarts (thesis section 5.2.3.2, listing B.9).
#pragma once

#include <cstdint>

#include "cadmus/emulate/high_time_counter.hpp"

namespace cadmus::emulate {

// Periods are [start + k P, start + (k+1) P) in ticks. The receiver sees edges
// (a tick and the level from then on) in non-decreasing tick order and learns
// that a period has ended when time reaches its end, by an edge or by
// advance_to(). An edge exactly at a period end belongs to the next period.
// Edges before the start tick only set the level. An edge older than the last
// edge or advance_to() time is counted in out_of_order_edges() and ignored.
class PwmReceiver {
 public:
  // Throws cadmus::Error(invalid_argument) for a period that is not positive.
  explicit PwmReceiver(std::int64_t period_ticks, std::int64_t start_tick = 0,
                       bool initial_level = false);

  // The input changes to `level` at `tick`. Returns how many periods ended at
  // or before `tick` (each one a latch; the latest value is kept).
  std::int64_t on_edge(std::int64_t tick, bool level) noexcept;
  // Time has reached `tick` with no edge; returns the periods that ended.
  std::int64_t advance_to(std::int64_t tick) noexcept;

  // The last latched high time and duty = high / period (0 before any latch).
  [[nodiscard]] std::int64_t high_ticks() const noexcept { return latched_high_; }
  [[nodiscard]] double duty() const noexcept {
    return static_cast<double>(latched_high_) / static_cast<double>(period_);
  }
  [[nodiscard]] std::int64_t period_ticks() const noexcept { return period_; }
  // The end of the period being counted now: the next latch happens there.
  [[nodiscard]] std::int64_t next_latch_tick() const noexcept { return next_end_; }
  [[nodiscard]] std::int64_t latches() const noexcept { return latches_; }
  [[nodiscard]] std::int64_t out_of_order_edges() const noexcept { return out_of_order_; }
  [[nodiscard]] bool level() const noexcept { return counter_.level(); }

 private:
  std::int64_t period_;
  std::int64_t start_;
  std::int64_t next_end_;
  std::int64_t last_tick_;
  HighTimeCounter counter_;
  std::int64_t latched_high_ = 0;
  std::int64_t latches_ = 0;
  std::int64_t out_of_order_ = 0;
};

}  // namespace cadmus::emulate
