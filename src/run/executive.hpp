// The executive: one thread that waits for its trigger (a clock tick, or a
// complete set of controller commands), then moves commands to plant inputs,
// samples disturbances, applies due events, steps the plant, publishes sensors
// and pushes the step's record (thesis sections 1.3 and 4.3.3; docs/architecture.md
// "The executive"). Nothing in the step allocates, locks or does I/O besides the link's own.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "cadmus/plant/plant.hpp"
#include "cadmus/run/timing_stats.hpp"
#include "cadmus/run/command_queue.hpp"
#include "cadmus/run/live_status.hpp"
#include "cadmus/run/record_sink.hpp"
#include "cadmus/run/run_report.hpp"
#include "cadmus/run/run_status.hpp"
#include "resolved_scenario.hpp"
#include "scenario/scenario_spec.hpp"

namespace cadmus::link {
class Link;
class RegisterMap;
}  // namespace cadmus::link

namespace cadmus::run {

class ControllerProcess;

// An applied event as the loop logs it: plain data, no text (the report
// writes the text once the run is over).
struct EventLogEntry {
  EventSource source = EventSource::scenario;
  EventRecord record;  // step, time and what was done
};

struct RunResult {
  RunStatus status = RunStatus::running;
  std::string reason;  // the stop condition, the non-finite state, the stall
  std::int64_t steps = 0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  DurationHistogram compute;  // per step: commands in to record out
  DurationHistogram latency;  // realtime/scaled: wake-up after the deadline
  DurationHistogram cycle;    // lockstep: the controller's cycle, one step's start to the next
  std::uint64_t overruns = 0;        // steps that ended after the next deadline
  std::uint64_t missed_periods = 0;  // periods skipped by the skip policy
  std::uint64_t lost_records = 0;
  std::uint64_t commands_applied = 0;
  std::uint64_t commands_refused = 0;  // out-of-range variable or register in a command
  std::vector<EventLogEntry> events;   // capacity reserved before the run: no allocation
  std::uint64_t events_not_listed = 0;  // beyond that capacity (the sinks still saw them)
  std::vector<std::string> warnings;  // e.g. SCHED_FIFO refused
};

// Where advance() hands control back without ending the run.
struct Hold {
  std::int64_t at_step = -1;                   // >= 0: once this many steps are done
  const ConditionCheck* when = nullptr;        // once this holds after a step
  const std::atomic<bool>* request = nullptr;  // once this is set (from another thread)
};

struct ExecutiveOptions {
  scenario::ClockSpec clock;
  std::atomic<bool>* interrupt = nullptr;  // set by a signal handler: end cleanly
  const std::atomic<bool>* stop = nullptr;  // set from another thread: end, status stopped
  std::size_t command_events = 1024;        // monitor and API events listed in the result
  std::uint64_t record_every = 1;
  CommandQueue* commands = nullptr;  // from the monitor: applied between steps
  LiveStatus* live = nullptr;        // updated after every step
  bool start_paused = false;
  // A program Cadmus started at the link's other end: its exit ends the run,
  // in every clock, as failed ("controller exited with 3").
  ControllerProcess* controller = nullptr;
};

class Executive {
 public:
  // Records go to every sink in `sinks` (a recording, the monitor); each
  // record is [time_s, the scenario's record columns...].
  Executive(plant::Plant& plant, ResolvedScenario& scenario, link::Link* link,
            link::RegisterMap* registers, std::vector<RecordSink*> sinks,
            ExecutiveOptions options);

  // Runs to the end (duration, stop condition, stall, failure or interrupt):
  // begin(), advance() without a hold, finish().
  RunResult run();

  // The same in pieces, for a caller that steps the run itself (a Session).
  // begin() publishes the first sensors and record; advance() steps until the
  // run ends (true) or the hold is reached (false); finish() ends the link
  // and the sinks and returns the result. Between advance() calls, from the
  // same thread, apply() takes a command as the monitor's are taken.
  void begin();
  bool advance(const Hold& hold);
  RunResult finish();
  void apply(const Command& c, EventSource source);
  [[nodiscard]] const RunResult& result() const noexcept { return result_; }
  [[nodiscard]] bool ended() const noexcept { return result_.status != RunStatus::running; }

 private:
  enum class Next { step, hold, end };
  enum class Wait { commands, hold, end };
  Next next(const Hold& hold);  // also applies pending commands
  bool step_once(RunResult& result);  // false: the run ends (result says why)
  void apply_commands() noexcept;
  void apply_due_events();
  void apply(const ResolvedAction& a);
  void publish_sensors() noexcept;
  void push_record(bool force) noexcept;
  void push_event(const EventRecord& e) noexcept;
  void wait_for_sinks() noexcept;  // offline only: no deadline, so no record is dropped
  void drain_commands(RunResult& result);
  void apply_command(const Command& c, EventSource source, RunResult& result);
  void log_event(EventSource source, const EventRecord& e) noexcept;
  bool may_step() noexcept;  // false while paused (uses up a single step)
  void publish_live(const RunResult& result) noexcept;
  bool stop_condition(RunResult& result);
  bool ended_by_request(RunResult& result);

  // Each steps until the run ends (true) or the hold is reached (false).
  bool run_offline(RunResult& result, const Hold& hold);
  bool run_lockstep(RunResult& result, const Hold& hold);
  void hold_pace() noexcept;
  bool run_clocked(RunResult& result, const Hold& hold, double wall_period_s);
  // Polls the link until every command register has been written since the
  // last step, for at most start_timeout (first) or stall_timeout (0: no limit).
  Wait wait_for_commands(RunResult& result, const Hold& hold, bool first);
  // Realtime and scaled: the same before the clock starts, unless `start: now`.
  Wait wait_for_start(RunResult& result, const Hold& hold);
  // True (the result says why) once a controller Cadmus started has exited;
  // with now_ns, looks at most every controller_check_ns, so a step costs nothing.
  bool controller_ended(RunResult& result);
  bool controller_ended(RunResult& result, std::int64_t now_ns);

  plant::Plant& plant_;
  ResolvedScenario& scenario_;
  link::Link* link_;
  link::RegisterMap* registers_;
  std::vector<RecordSink*> sinks_;
  ExecutiveOptions options_;
  RunResult result_;
  std::chrono::steady_clock::time_point started_;
  bool begun_ = false;
  std::vector<double> record_;
  bool event_this_step_ = false;
  bool paused_ = false;
  bool single_step_ = false;
  bool clock_started_ = false;       // realtime/scaled: the first commands have come
  std::int64_t controller_check_ns_ = 0;  // when controller_ended() looks next
  std::int64_t last_step_start_ns_ = -1;  // lockstep: for the controller's cycle time
  bool stop_requested_ = false;
  std::int64_t run_start_ns_ = 0;
  std::int64_t pace_anchor_ns_ = -1;  // paced lockstep: wall time at pace_anchor_s_
  double pace_anchor_s_ = 0.0;
};

}  // namespace cadmus::run
