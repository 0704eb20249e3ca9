// The revised encoder emulator: quantise, carry what does not fit, spread the rest
// evenly (thesis section 5.2.3.1 and 6.5).
#include "cadmus/emulate/encoder_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "cadmus/error.hpp"

namespace cadmus::emulate {

namespace {

// Beyond 2^53 a double no longer holds every integer, so counts there would
// skip; such a position is a fault upstream, not a place to emit edges.
constexpr double kMaxCountMagnitude = 9007199254740992.0;  // 2^53
// Keeps 4 x pulses and the count arithmetic far from int64 overflow.
constexpr std::int64_t kMaxPulsesPerRevolution = std::int64_t{1} << 31;

void require(bool ok, const std::string& what) {
  if (!ok) throw Error(ErrorCode::invalid_argument, "encoder emulator: " + what);
}

}  // namespace

EncoderEmulator::EncoderEmulator(std::int64_t pulses_per_revolution, std::int64_t ticks_per_period,
                                 std::int64_t min_edge_spacing_ticks, double initial_position_rad,
                                 std::int64_t start_tick)
    : counts_per_rev_(4 * pulses_per_revolution),
      ticks_per_period_(ticks_per_period),
      min_spacing_(min_edge_spacing_ticks),
      max_edges_(0),
      counts_per_rad_(0.0),
      start_tick_(start_tick),
      next_start_tick_(start_tick) {
  require(pulses_per_revolution > 0 && pulses_per_revolution <= kMaxPulsesPerRevolution,
          "pulses per revolution must be in 1..2^31, got " + std::to_string(pulses_per_revolution));
  require(ticks_per_period > 0,
          "ticks per period must be positive, got " + std::to_string(ticks_per_period));
  require(min_edge_spacing_ticks >= 1 && min_edge_spacing_ticks <= ticks_per_period,
          "minimum edge spacing must be in 1.." + std::to_string(ticks_per_period) +
              " ticks (one edge per period at least), got " +
              std::to_string(min_edge_spacing_ticks));
  counts_per_rad_ = static_cast<double>(counts_per_rev_) / (2.0 * std::numbers::pi);
  max_edges_ = std::min(ticks_per_period_ / min_spacing_, kMaxCommandEdges);
  const auto initial = quantise(initial_position_rad);
  require(initial.has_value(), "initial position must be finite and within 2^53 counts, got " +
                                   std::to_string(initial_position_rad) + " rad");
  target_count_ = *initial;
  start_count_ = *initial;
}

std::optional<std::int64_t> EncoderEmulator::quantise(double position_rad) const noexcept {
  const double counts = std::floor(position_rad * counts_per_rad_);
  if (!(std::abs(counts) <= kMaxCountMagnitude)) return std::nullopt;  // NaN fails too
  return static_cast<std::int64_t>(counts);
}

void EncoderEmulator::begin_period(double position_rad, std::int64_t ticks_available) noexcept {
  // Whatever the previous period could deliver is on the lines now, read or not.
  start_count_ = period_end_count();
  start_tick_ = next_start_tick_;
  available_ = std::max<std::int64_t>(ticks_available, 0);
  next_start_tick_ = start_tick_ + available_;
  next_index_ = 0;

  if (const auto count = quantise(position_rad)) {
    target_count_ = *count;
  } else {
    ++rejected_;
  }

  // The new change and every edge carried from before, as one signed number.
  const std::int64_t pending = target_count_ - start_count_;
  direction_ = pending < 0 ? -1 : 1;
  planned_ = std::min(pending < 0 ? -pending : pending, max_edges_);
  delay_ = planned_ > 0 ? ticks_per_period_ / planned_ : 0;
  // Edge i sits at i x delay; those past the period's actual length wait.
  deliverable_ = planned_ > 0 ? std::min(planned_, available_ / delay_) : 0;
}

bool EncoderEmulator::set_position(double position_rad) noexcept {
  const auto count = quantise(position_rad);
  if (!count) return false;
  target_count_ = *count;
  start_count_ = *count;
  direction_ = 1;
  planned_ = deliverable_ = delay_ = next_index_ = 0;
  return true;
}

std::optional<EncoderEdge> EncoderEmulator::next_edge() noexcept {
  if (next_index_ >= deliverable_) return std::nullopt;
  ++next_index_;
  const std::int64_t count = start_count_ + direction_ * next_index_;
  return EncoderEdge{start_tick_ + next_index_ * delay_, levels_for_count(count), count};
}

std::optional<EncoderEdge> EncoderEmulator::next_edge_until(std::int64_t tick) noexcept {
  if (next_index_ >= deliverable_) return std::nullopt;
  if (start_tick_ + (next_index_ + 1) * delay_ > tick) return std::nullopt;
  return next_edge();
}

std::uint32_t EncoderEmulator::command_word() const noexcept {
  return pack_encoder_command(direction_ * planned_, delay_).word;
}

}  // namespace cadmus::emulate
