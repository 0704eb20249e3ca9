// What a run did, as data: why it ended, how long it took, what the link and
// the registers saw, the score, every event applied (from the scenario, the
// monitor and the API), and each recording with what it lost. A Session
// fills it; the command line prints it (docs/api.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cadmus/link/link.hpp"
#include "cadmus/link/register_map.hpp"
#include "cadmus/run/run_status.hpp"
#include "cadmus/run/timing_stats.hpp"

namespace cadmus::run {

// Where an applied event came from.
enum class EventSource : std::uint8_t { scenario, monitor, api };
std::string_view to_string(EventSource source) noexcept;

struct AppliedEvent {
  std::int64_t step = 0;  // applied before this step
  double time_s = 0.0;
  EventSource source = EventSource::scenario;
  std::string text;  // the scenario event's text, or "set b = 0.012"
};

struct ScoreValue {
  std::string name, unit;
  std::string what;  // "rms of error_az from 1 s"
  double value;      // NaN: no step fell in its window
};

struct RecordingReport {
  std::string path;    // as the run wrote it (the .cadlog, the .csv, ...)
  std::string format;  // "cadlog", "csv", "mat", "dat"
  std::uint64_t written = 0;  // records (rows) written
  std::uint64_t lost = 0;     // records dropped because the writer fell behind
  std::string failure;        // empty unless writing failed
};

struct RunReport {
  RunStatus status = RunStatus::running;
  std::string reason;  // the stop condition, the non-finite state, the stall, the signal
  std::int64_t steps = 0;
  double step_s = 0.0;  // the sampling period
  double simulated_s = 0.0;
  double wall_s = 0.0;
  std::string clock;  // "offline", "realtime", "scaled", "lockstep"
  std::uint64_t seed = 0;
  DurationHistogram compute;  // per step: commands in to record out
  DurationHistogram latency;  // realtime and scaled: wake-up after the deadline
  DurationHistogram cycle;    // lockstep: the controller's cycle, one step's start to the next
  std::uint64_t overruns = 0;        // steps that ended after the next deadline
  std::uint64_t missed_periods = 0;  // periods skipped by the skip policy
  std::string overrun_policy;        // "skip" or "catch_up"
  std::uint64_t commands_applied = 0;  // from the monitor and the API
  std::uint64_t commands_refused = 0;
  std::optional<link::Link::Counters> link;  // when the run had a link
  std::string link_name;                     // "serial /dev/pts/3 115200 8N1", "udp 127.0.0.1:5555"
  std::string link_detail;                   // the link's own counts (Modbus exceptions, ...), or ""
  std::optional<link::RegisterMap::Counters> registers;
  std::vector<ScoreValue> score;
  std::vector<AppliedEvent> events;
  std::uint64_t events_not_listed = 0;  // monitor commands beyond the list's capacity
  std::vector<std::string> warnings;    // e.g. SCHED_FIFO refused
  std::vector<RecordingReport> recordings;
  std::string controller;         // the controller program Cadmus started, if any
  std::string controller_ending;  // "exited with 0", "killed by signal 15 after 5 s"
  [[nodiscard]] std::uint64_t lost_records() const noexcept {
    std::uint64_t n = 0;
    for (const auto& r : recordings) n += r.lost;
    return n;
  }
};

// {"status": "finished", "steps": ..., "compute": {"count", "mean_ns", "p50_ns",
// "p99_ns", "p999_ns", "max_ns"}, "latency": {...}, ...}
std::string timing_json(const RunReport& report);
// {"mean_signal": 9.97, ...}, null for a figure with no value.
std::string score_json(const RunReport& report);

}  // namespace cadmus::run
