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
#include "csv_recorder.hpp"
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
  std::vector<EventLogEntry> events;
  std::vector<std::string> warnings;  // e.g. SCHED_FIFO refused
};

struct ExecutiveOptions {
  scenario::ClockSpec clock;
  std::atomic<bool>* interrupt = nullptr;  // set by a signal handler: end cleanly
  std::uint64_t record_every = 1;
};

class Executive {
 public:
  Executive(plant::Plant& plant, ResolvedScenario& scenario, link::Link* link,
            link::RegisterMap* registers, CsvRecorder* recorder, ExecutiveOptions options);

  // Runs to the end (duration, stop condition, stall, failure or interrupt).
  RunResult run();

 private:
  bool step_once(RunResult& result);  // false: the run ends (result says why)
  void apply_commands() noexcept;
  void apply_due_events(RunResult& result);
  void apply(const ResolvedAction& a) noexcept;
  void publish_sensors() noexcept;
  void push_record(int event_index) noexcept;
  bool stop_condition(RunResult& result);
  bool done(RunResult& result) const;

  void run_offline(RunResult& result);
  void run_lockstep(RunResult& result);
  void run_clocked(RunResult& result, double wall_period_s);

  plant::Plant& plant_;
  ResolvedScenario& scenario_;
  link::Link* link_;
  link::RegisterMap* registers_;
  CsvRecorder* recorder_;
  ExecutiveOptions options_;
  std::vector<double> record_;
  int pending_event_ = -1;
};

}  // namespace cadmus::run
