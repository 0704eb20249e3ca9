// The executive: one thread that waits for its trigger (a clock tick, or a
// complete set of controller commands), then moves commands to plant inputs,
// samples disturbances, applies due events, steps the plant, publishes sensors
// and pushes the step's record (SPEC sections 7 and 10; DESIGN.md). Nothing in
// the step allocates, locks or does I/O besides the link's own.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "cadmus/plant/plant.hpp"
#include "cadmus/run/timing_stats.hpp"
#include "cadmus/run/command_queue.hpp"
#include "cadmus/run/live_status.hpp"
#include "cadmus/run/record_sink.hpp"
#include "resolved_scenario.hpp"
#include "scenario/scenario_spec.hpp"

namespace cadmus::link {
class Link;
class RegisterMap;
}  // namespace cadmus::link

namespace cadmus::run {

enum class RunStatus { finished, stopped, stalled, failed, interrupted };
std::string_view to_string(RunStatus status) noexcept;

struct EventLogEntry {
  std::int64_t step;   // the event was applied before this step
  double time_s;       // its start time
  std::size_t event;   // index into ResolvedScenario::events
};

struct RunResult {
  RunStatus status = RunStatus::finished;
  std::string reason;  // the stop condition, the non-finite state, the stall
  std::int64_t steps = 0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  DurationHistogram compute;  // per step: commands in to record out
  DurationHistogram latency;  // realtime/scaled: wake-up after the deadline
  std::uint64_t overruns = 0;        // steps that ended after the next deadline
  std::uint64_t missed_periods = 0;  // periods skipped by the skip policy
  std::uint64_t lost_records = 0;
  std::uint64_t commands_applied = 0;
  std::uint64_t commands_refused = 0;  // out-of-range variable or register in a command
  std::vector<EventLogEntry> events;
  std::vector<std::string> warnings;  // e.g. SCHED_FIFO refused
};

struct ExecutiveOptions {
  scenario::ClockSpec clock;
  std::atomic<bool>* interrupt = nullptr;  // set by a signal handler: end cleanly
  std::uint64_t record_every = 1;
  CommandQueue* commands = nullptr;  // from the monitor: applied between steps
  LiveStatus* live = nullptr;        // updated after every step
  bool start_paused = false;
};

class Executive {
 public:
  // Records go to every sink in `sinks` (a recording, the monitor); each
  // record is [time_s, the scenario's record columns...].
  Executive(plant::Plant& plant, ResolvedScenario& scenario, link::Link* link,
            link::RegisterMap* registers, std::vector<RecordSink*> sinks,
            ExecutiveOptions options);

  // Runs to the end (duration, stop condition, stall, failure or interrupt).
  RunResult run();

 private:
  bool step_once(RunResult& result);  // false: the run ends (result says why)
  void apply_commands() noexcept;
  void apply_due_events(RunResult& result);
  void apply(const ResolvedAction& a);
  void publish_sensors() noexcept;
  void push_record(bool force) noexcept;
  void push_event(const EventRecord& e) noexcept;
  void wait_for_sinks() noexcept;  // offline only: no deadline, so no record is dropped
  void drain_commands(RunResult& result);
  void apply_command(const Command& c, RunResult& result);
  bool may_step() noexcept;  // false while paused (uses up a single step)
  void publish_live(const RunResult& result) noexcept;
  bool stop_condition(RunResult& result);
  bool done(RunResult& result);  // also applies pending commands

  void run_offline(RunResult& result);
  void run_lockstep(RunResult& result);
  void hold_pace() noexcept;
  void run_clocked(RunResult& result, double wall_period_s);

  plant::Plant& plant_;
  ResolvedScenario& scenario_;
  link::Link* link_;
  link::RegisterMap* registers_;
  std::vector<RecordSink*> sinks_;
  ExecutiveOptions options_;
  std::vector<double> record_;
  bool event_this_step_ = false;
  bool paused_ = false;
  bool single_step_ = false;
  bool stop_requested_ = false;
  std::int64_t run_start_ns_ = 0;
  std::int64_t pace_anchor_ns_ = -1;  // paced lockstep: wall time at pace_anchor_s_
  double pace_anchor_s_ = 0.0;
};

}  // namespace cadmus::run
