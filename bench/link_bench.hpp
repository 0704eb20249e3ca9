// What one run of a link benchmark measured, and the shape of one controller cycle (which
// registers are written and read), from which every side's byte counts follow (docs/protocols.md).
#pragma once

#include <pthread.h>
#include <sched.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace cadmus::bench {

// One controller cycle: the command registers written, then the sensor registers read.
struct CycleShape {
  std::vector<int> writes;
  std::vector<int> reads;

  // docs/protocols.md "UDP framing": a request of 10 + 3 W + R bytes, a reply of 15 + 3 R.
  [[nodiscard]] std::size_t udp_request_bytes() const {
    return 10 + 3 * writes.size() + reads.size();
  }
  [[nodiscard]] std::size_t udp_reply_bytes() const { return 15 + 3 * reads.size(); }

  // Protoc16: every write ('A' + id, high, low) goes out with the first read command
  // ('a' + id); each read waits for its 2 reply bytes before the next is sent. So a cycle is
  // R round trips, {bytes out, bytes back} each: {3 W + 1, 2}, then {1, 2} R - 1 times.
  [[nodiscard]] std::vector<std::pair<std::size_t, std::size_t>> serial_rounds() const {
    std::vector<std::pair<std::size_t, std::size_t>> rounds;
    for (std::size_t i = 0; i < reads.size(); ++i)
      rounds.emplace_back(i == 0 ? 3 * writes.size() + 1 : 1, 2);
    return rounds;
  }
};

// Cycles run before the clock starts (caches, the first page faults, the scheduler's view of
// the two threads), then the timed cycles; and the CPU the controller's thread is pinned to
// (-1: wherever the scheduler puts it).
struct RunPlan {
  int warmup = 500;
  int steps = 10000;
  int controller_cpu = -1;
};

// Pins the calling thread to `cpu` (nothing for -1). Returns false when refused.
inline bool pin_to_cpu(int cpu) {
  if (cpu < 0) return true;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

struct Measurement {
  std::int64_t steps = 0;        // timed cycles completed
  double seconds = 0.0;          // their wall time, on the controller's side
  std::string problem;           // empty when every cycle completed as expected
  double compute_p50_us = -1.0;  // lockstep: the executive's own work per step (p50)
  double compute_p99_us = -1.0;  // and its p99; -1 for the raw peers

  [[nodiscard]] double steps_per_s() const { return seconds > 0.0 ? steps / seconds : 0.0; }
};

// Runs `cycle` (a callable returning false when a cycle failed) plan.warmup times untimed, then
// up to plan.steps times on the clock, and fills m.steps and m.seconds.
template <class Cycle>
void run_timed(RunPlan plan, Cycle&& cycle, Measurement& m) {
  for (int i = 0; i < plan.warmup; ++i) {
    if (!cycle()) return;
  }
  const auto start = std::chrono::steady_clock::now();
  std::int64_t done = 0;
  while (done < plan.steps && cycle()) ++done;
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.steps = done;
}

}  // namespace cadmus::bench
