// What a real-time run asks of the operating system: SCHED_FIFO at the given
// priority, all memory locked (no page faults in the loop), and optionally one
// CPU. Each refusal becomes a warning, not an error: the run goes on, and says
// plainly that its timing is not guaranteed.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "scenario/scenario_spec.hpp"

namespace cadmus::run {

// Holds the CPUs out of their deep idle states while it lives, by keeping
// /dev/cpu_dma_latency open at 0 us (what cyclictest does for its run):
// waking from deep idle costs tens of microseconds on every period.
class IdleLatencyHold {
 public:
  IdleLatencyHold() = default;
  explicit IdleLatencyHold(int fd) : fd_(fd) {}
  IdleLatencyHold(IdleLatencyHold&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  IdleLatencyHold& operator=(IdleLatencyHold&& other) noexcept {
    std::swap(fd_, other.fd_);
    return *this;
  }
  IdleLatencyHold(const IdleLatencyHold&) = delete;
  ~IdleLatencyHold();
  [[nodiscard]] bool held() const noexcept { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

struct RealtimePreparation {
  std::vector<std::string> warnings;  // empty when everything was granted
  IdleLatencyHold idle_hold;          // keep it until the run ends
};

// For the calling thread.
RealtimePreparation prepare_realtime(const scenario::ClockSpec& clock);

}  // namespace cadmus::run
