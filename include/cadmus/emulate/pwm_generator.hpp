// PWM transmitter: the edges of one fixed period for a requested high time, as a
// controller's PWM output makes them (thesis section 5.2.3.2).
#pragma once

#include <array>
#include <cstdint>

namespace cadmus::emulate {

// One change of a PWM line: from `tick` on the line is at `level`.
struct PwmEdge {
  std::int64_t tick = 0;
  bool level = false;
};

// The edges of one period, in time order (at most a rise and a fall).
struct PwmPeriodEdges {
  std::array<PwmEdge, 2> edges{};
  int count = 0;
  [[nodiscard]] const PwmEdge* begin() const noexcept { return edges.data(); }
  [[nodiscard]] const PwmEdge* end() const noexcept { return edges.data() + count; }
};

// Period k is [start + k P, start + (k+1) P): high for its first H ticks, low
// for the rest. Only real changes are edges, so a 0 % period after a low one
// has none and a 100 % period after a 100 % one has none.
class PwmGenerator {
 public:
  // Throws cadmus::Error(invalid_argument) for a period that is not positive.
  explicit PwmGenerator(std::int64_t period_ticks, std::int64_t start_tick = 0,
                        bool initial_level = false);

  // The next period's edges for H = high_ticks (clamped into 0..P).
  [[nodiscard]] PwmPeriodEdges next_period(std::int64_t high_ticks) noexcept;
  // The same for a duty (0..1, clamped; NaN is 0): H = round(duty x P).
  [[nodiscard]] PwmPeriodEdges next_period_duty(double duty) noexcept;

  [[nodiscard]] std::int64_t period_ticks() const noexcept { return period_; }
  // Where the next period starts.
  [[nodiscard]] std::int64_t next_period_start_tick() const noexcept { return start_; }
  // The line's level at the end of the last generated period.
  [[nodiscard]] bool level() const noexcept { return level_; }

 private:
  std::int64_t period_;
  std::int64_t start_;
  bool level_;
};

}  // namespace cadmus::emulate
