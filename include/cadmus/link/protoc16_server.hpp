// The simulator's side of Protoc16, the thesis's register protocol (listing B.8; thesis 4.3.5;
// docs/protocols.md), as a byte-driven state machine independent of any transport.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "cadmus/link/register_map.hpp"

namespace cadmus::link {

// 'a' + id reads register id (answered with 2 bytes, high first); 'A' + id, high, low writes
// it; any other byte where a command byte is due is garbage, counted and skipped.
class Protoc16Server {
 public:
  struct Result {
    std::size_t consumed = 0;     // input bytes taken, in order
    std::size_t produced = 0;     // reply bytes appended to the output
    bool step_requested = false;  // stopped right after the write that completed the set
  };
  struct Counters {
    std::uint64_t garbage_bytes = 0;
    std::uint64_t truncated_writes = 0;
    std::uint64_t reads = 0;
    std::uint64_t writes = 0;  // complete write commands, accepted by the map or not
  };

  // In lockstep, feed() stops after the low byte of a write that completes the command set.
  Protoc16Server(RegisterMap& registers, bool lockstep) noexcept
      : registers_(registers), lockstep_(lockstep) {}

  // Consumes `in` in order, appending read replies to `out`. Stops early, leaving the rest
  // of `in` untouched: after the step-triggering write (lockstep), or before a read when
  // `out` has less than 2 bytes of room.
  Result feed(std::span<const std::uint8_t> in, std::span<std::uint8_t> out) noexcept;

  // True between a write's command byte and its low byte.
  [[nodiscard]] bool mid_write() const noexcept { return state_ != State::command; }
  // Abandons a write whose value bytes did not arrive in time; counted as truncated.
  void drop_partial_write() noexcept;
  // Abandons a partial write without counting it (the run ended).
  void reset() noexcept { state_ = State::command; }

  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }

 private:
  enum class State : std::uint8_t { command, high_byte, low_byte };

  RegisterMap& registers_;
  bool lockstep_;
  State state_ = State::command;
  int write_id_ = 0;
  std::uint8_t high_ = 0;
  Counters counters_;
};

}  // namespace cadmus::link
