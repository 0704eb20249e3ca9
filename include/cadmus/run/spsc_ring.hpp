// A bounded single-producer single-consumer ring of fixed-size records of
// doubles: how telemetry leaves the executive without a lock or an allocation
// (docs/architecture.md "The executive"). A full ring refuses the record and counts
// it; it never blocks the producer and never overwrites what the consumer has not read.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace cadmus::run {

class SpscRing {
 public:
  // Room for `capacity` records of `record_size` doubles, allocated here once.
  SpscRing(std::size_t capacity, std::size_t record_size)
      : capacity_(capacity), record_size_(record_size), slots_(capacity * record_size) {}

  // Producer side. False (and one more lost record) when the ring is full.
  bool push(std::span<const double> record) noexcept {
    const auto head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == capacity_) {
      lost_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    std::memcpy(&slots_[(head % capacity_) * record_size_], record.data(),
                record_size_ * sizeof(double));
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer side. Copies the oldest record out; false when the ring is empty.
  bool pop(std::span<double> record) noexcept {
    const auto tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    std::memcpy(record.data(), &slots_[(tail % capacity_) * record_size_],
                record_size_ * sizeof(double));
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Producer side: true when a push now would be refused. Only the consumer
  // makes room, so a false answer stays true until the producer pushes.
  [[nodiscard]] bool full() const noexcept {
    return head_.load(std::memory_order_relaxed) - tail_.load(std::memory_order_acquire) == capacity_;
  }

  [[nodiscard]] std::size_t record_size() const noexcept { return record_size_; }
  [[nodiscard]] std::uint64_t lost() const noexcept { return lost_.load(std::memory_order_relaxed); }

 private:
  const std::size_t capacity_;
  const std::size_t record_size_;
  std::vector<double> slots_;
  alignas(64) std::atomic<std::uint64_t> head_{0};  // written by the producer only
  alignas(64) std::atomic<std::uint64_t> tail_{0};  // written by the consumer only
  std::atomic<std::uint64_t> lost_{0};
};

}  // namespace cadmus::run
