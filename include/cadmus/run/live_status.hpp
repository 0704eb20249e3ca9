// What a running executive shows the threads around it (the monitor): plain
// atomics it updates after every step with relaxed stores, which readers
// load without any lock. Histograms are coarse here (powers of two of
// nanoseconds); the exact ones come with the run's result.
#pragma once

#include "cadmus/run/run_status.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cstdint>
#include <string_view>

namespace cadmus::run {

struct LiveHistogram {
  static constexpr std::size_t bins = 40;  // bin b: [2^b, 2^(b+1)) ns; bin 0 also holds 0
  std::array<std::atomic<std::uint64_t>, bins> counts{};

  void add(std::int64_t ns) noexcept {
    const auto v = static_cast<std::uint64_t>(ns < 1 ? 1 : ns);
    const auto b = static_cast<std::size_t>(std::bit_width(v) - 1);
    counts[b < bins ? b : bins - 1].fetch_add(1, std::memory_order_relaxed);
  }
};

struct LiveStatus {
  std::atomic<std::int64_t> steps{0};
  std::atomic<double> simulated_s{0.0};
  std::atomic<double> wall_s{0.0};       // since the run started
  std::atomic<std::uint64_t> overruns{0};
  std::atomic<std::uint64_t> missed_periods{0};
  std::atomic<std::uint64_t> lost_records{0};
  std::atomic<bool> paused{false};
  std::atomic<bool> running{false};      // false before the first step and after the end
  std::atomic<RunStatus> status{RunStatus::running};  // why it ended, once it has
  LiveHistogram compute;                  // per step
  LiveHistogram latency;                  // realtime/scaled wake-up after the deadline
  LiveHistogram cycle;                    // lockstep: from one step's start to the next

  // The run has ended, and why, in the words the run prints ("stalled: no complete set of
  // commands for 5 s" has status stalled and that reason). The text is written before the
  // status is stored with release order, and never again, so that a reader whose acquire
  // load sees the end reads the whole text without a lock. Once per run, from the thread
  // that ran it; a longer reason is cut to fit (a failure's message may run to lines).
  void end(RunStatus ended, std::string_view why) noexcept {
    if (status.load(std::memory_order_relaxed) != RunStatus::running) return;
    const std::size_t n = std::min(why.size(), reason_.size() - 1);
    std::copy_n(why.data(), n, reason_.data());
    reason_length_ = n;
    status.store(ended, std::memory_order_release);
  }
  // Empty while the run goes on (and for an end stored without one).
  [[nodiscard]] std::string_view end_reason() const noexcept {
    if (status.load(std::memory_order_acquire) == RunStatus::running) return {};
    return {reason_.data(), reason_length_};
  }

 private:
  std::array<char, 1024> reason_{};
  std::size_t reason_length_ = 0;
};

}  // namespace cadmus::run
