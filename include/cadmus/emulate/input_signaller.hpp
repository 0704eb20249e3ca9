// Input signaller: a step is due once every command receiver in use has received
// a new command since the last step (thesis section 6.3.3, listing B.23).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>
#include <vector>

namespace cadmus::emulate {

// Receivers are named by id (a command register number, a PWM channel). The
// set in use is fixed at construction; after that nothing allocates.
// A receipt for an id not in use is counted and ignored. A second receipt by
// the same receiver before the step is allowed (the register keeps the latest
// value) and counted, but does not stand in for a receiver still missing.
class InputSignaller {
 public:
  // Throws cadmus::Error(invalid_argument) for an empty set or an id listed
  // twice, naming the id.
  explicit InputSignaller(std::span<const std::uint16_t> ids_in_use);
  InputSignaller(std::initializer_list<std::uint16_t> ids_in_use)
      : InputSignaller(std::span<const std::uint16_t>(ids_in_use.begin(), ids_in_use.size())) {}

  // Receiver `id` got a new command. Returns complete().
  bool received(std::uint16_t id) noexcept;
  // True when every receiver in use has received since the last reset().
  [[nodiscard]] bool complete() const noexcept { return missing_ == 0; }
  // The step has been taken: every receiver must receive again.
  void reset() noexcept;

  [[nodiscard]] bool in_use(std::uint16_t id) const noexcept;
  [[nodiscard]] bool has_received(std::uint16_t id) const noexcept;
  [[nodiscard]] std::size_t receivers_in_use() const noexcept { return in_use_count_; }
  // Receivers in use that have not received since the last reset().
  [[nodiscard]] std::size_t missing() const noexcept { return missing_; }
  [[nodiscard]] std::int64_t ignored_receipts() const noexcept { return ignored_; }
  [[nodiscard]] std::int64_t repeated_receipts() const noexcept { return repeated_; }

 private:
  enum Flag : std::uint8_t { kInUse = 1, kReceived = 2 };
  std::vector<std::uint8_t> flags_;  // indexed by id, up to the largest id in use
  std::size_t in_use_count_ = 0;
  std::size_t missing_ = 0;
  std::int64_t ignored_ = 0;
  std::int64_t repeated_ = 0;
};

}  // namespace cadmus::emulate
