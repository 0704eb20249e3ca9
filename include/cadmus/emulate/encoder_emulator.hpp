// Incremental quadrature encoder emulator, revised so that no count is ever lost
// (thesis sections 5.2.3.1 and 6.5, listings B.10, B.19).
#pragma once

#include <cstdint>
#include <optional>

#include "cadmus/emulate/encoder_command.hpp"
#include "cadmus/emulate/quadrature_levels.hpp"

namespace cadmus::emulate {

// One transition on the encoder lines: when it happens and the levels after it.
struct EncoderEdge {
  std::int64_t tick = 0;    // absolute clock tick of the transition
  QuadratureLevels levels;  // A and B from this tick on
  std::int64_t count = 0;   // the emulator's edge count after this edge
};

// Turns one shaft position per sampling period into evenly spread A/B edges.
//
// Time is integer ticks of a clock with `ticks_per_period` ticks per sampling
// period. The position is quantised to counts_per_revolution = 4 x pulses per
// revolution by rounding toward minus infinity: count = floor(theta N / 2 pi),
// so bin k is [k, k+1) x 2 pi / N for negative positions too.
//
// The edges still owed are one signed number, pending = quantised count - count
// already emitted; it holds the new change and everything carried from earlier
// periods, and a reversal nets against it. Each period emits up to
// max_edges_per_period() of them, edge i (1-based) at start + i x delay with
// delay = ticks_per_period / n (integer division), so edges never leave the
// nominal period and are never closer than the minimum spacing. Edges whose
// time lies beyond ticks_available (the next command arrived early, or this one
// late) are not sent and stay pending for the next period: never dropped.
class EncoderEmulator {
 public:
  // Throws cadmus::Error(invalid_argument) naming the parameter for a
  // non-positive pulses per revolution or ticks per period, a minimum edge
  // spacing outside 1..ticks_per_period, or an initial position quantise()
  // rejects.
  EncoderEmulator(std::int64_t pulses_per_revolution, std::int64_t ticks_per_period,
                  std::int64_t min_edge_spacing_ticks = 1, double initial_position_rad = 0.0,
                  std::int64_t start_tick = 0);

  // Starts the next period at the end of the previous one with the shaft's new
  // position, and plans its edges. `ticks_available` is how long the period
  // lasts before the next command (nominally ticks_per_period; less when it is
  // cut short, more when the next command is late; negative counts as 0).
  // A non-finite position, or one beyond 2^53 counts, keeps the previous target
  // and is counted in rejected_positions(). Edges of the previous period that
  // were not read are still on the lines: reading is optional, emitting is not.
  void begin_period(double position_rad, std::int64_t ticks_available) noexcept;
  void begin_period(double position_rad) noexcept { begin_period(position_rad, ticks_per_period_); }

  // Puts the shaft at `position_rad` with no edges for getting there, as when an
  // encoder is switched on: the lines take the levels of its count, nothing is
  // owed, and time goes on from where it was. False (and nothing changes) for a
  // position quantise() rejects.
  bool set_position(double position_rad) noexcept;

  // The period's edges in time order, then nullopt. The _until form returns an
  // edge only if it happens at or before `tick`, for a consumer that samples.
  [[nodiscard]] std::optional<EncoderEdge> next_edge() noexcept;
  [[nodiscard]] std::optional<EncoderEdge> next_edge_until(std::int64_t tick) noexcept;

  // The count for a position under this emulator's rounding rule; nullopt for
  // a position begin_period() would reject (not finite, beyond 2^53 counts).
  [[nodiscard]] std::optional<std::int64_t> quantise(double position_rad) const noexcept;

  // The word for a hardware core that emits this period's planned edges
  // (bits as in encoder_command.hpp; delay clamped into 16 bits).
  [[nodiscard]] std::uint32_t command_word() const noexcept;

  [[nodiscard]] std::int64_t counts_per_revolution() const noexcept { return counts_per_rev_; }
  [[nodiscard]] std::int64_t ticks_per_period() const noexcept { return ticks_per_period_; }
  [[nodiscard]] std::int64_t min_edge_spacing_ticks() const noexcept { return min_spacing_; }
  // Edges one period can hold: ticks_per_period / spacing, at most 32767 so
  // that one command word describes a whole period.
  [[nodiscard]] std::int64_t max_edges_per_period() const noexcept { return max_edges_; }

  // The quantised position of the latest accepted command.
  [[nodiscard]] std::int64_t target_count() const noexcept { return target_count_; }
  // The count on the lines at the start of this period and after all of its
  // deliverable edges.
  [[nodiscard]] std::int64_t period_start_count() const noexcept { return start_count_; }
  [[nodiscard]] std::int64_t period_end_count() const noexcept {
    return start_count_ + direction_ * deliverable_;
  }
  // Signed edges still owed after this period: target - period_end_count().
  [[nodiscard]] std::int64_t carried_edges() const noexcept {
    return target_count_ - period_end_count();
  }
  // Edges planned for this period (what the command word asks for), the part
  // that fits in ticks_available, and their spacing (0 when none).
  [[nodiscard]] std::int64_t planned_edges() const noexcept { return planned_; }
  [[nodiscard]] std::int64_t deliverable_edges() const noexcept { return deliverable_; }
  [[nodiscard]] std::int64_t delay_ticks() const noexcept { return delay_; }
  // +1 counting up (clockwise), -1 down; +1 when the period has no edges.
  [[nodiscard]] int direction() const noexcept { return static_cast<int>(direction_); }
  [[nodiscard]] std::int64_t period_start_tick() const noexcept { return start_tick_; }
  [[nodiscard]] std::int64_t period_ticks_available() const noexcept { return available_; }
  // Edges of this period not yet read through next_edge().
  [[nodiscard]] std::int64_t unread_edges() const noexcept { return deliverable_ - next_index_; }
  [[nodiscard]] std::int64_t rejected_positions() const noexcept { return rejected_; }

 private:
  std::int64_t counts_per_rev_;
  std::int64_t ticks_per_period_;
  std::int64_t min_spacing_;
  std::int64_t max_edges_;
  double counts_per_rad_;

  std::int64_t target_count_ = 0;
  std::int64_t start_count_ = 0;
  std::int64_t start_tick_ = 0;
  std::int64_t next_start_tick_ = 0;
  std::int64_t available_ = 0;
  std::int64_t direction_ = 1;
  std::int64_t planned_ = 0;
  std::int64_t deliverable_ = 0;
  std::int64_t delay_ = 0;
  std::int64_t next_index_ = 0;
  std::int64_t rejected_ = 0;
};

}  // namespace cadmus::emulate
