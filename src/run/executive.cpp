#include "executive.hpp"

#include <fmt/core.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "cadmus/error.hpp"
#include "cadmus/link/link.hpp"
#include "cadmus/link/register_map.hpp"

namespace cadmus::run {
namespace {

using Clock = std::chrono::steady_clock;
using scenario::ActionKind;
using scenario::SensorFault;

std::int64_t monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void sleep_until_ns(std::int64_t deadline) noexcept {
  timespec ts{static_cast<time_t>(deadline / 1'000'000'000), static_cast<long>(deadline % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace

std::string_view to_string(EventSource source) noexcept {
  switch (source) {
    case EventSource::scenario: return "scenario";
    case EventSource::monitor: return "monitor";
    case EventSource::api: return "api";
  }
  return "?";
}

Executive::Executive(plant::Plant& plant, ResolvedScenario& scenario, link::Link* link,
                     link::RegisterMap* registers, std::vector<RecordSink*> sinks,
                     ExecutiveOptions options)
    : plant_(plant), scenario_(scenario), link_(link), registers_(registers),
      sinks_(std::move(sinks)), options_(options), paused_(options.start_paused) {
  record_.assign(scenario_.record.size() + 1, 0.0);
  result_.events.reserve(scenario_.events.size() + options_.command_events);
}

// Kept in the capacity reserved at construction: the loop never allocates.
void Executive::log_event(EventSource source, const EventRecord& e) noexcept {
  if (result_.events.size() < result_.events.capacity()) {
    result_.events.push_back({source, e});
  } else {
    ++result_.events_not_listed;
  }
}

void Executive::apply_commands() noexcept {
  if (!registers_) return;
  for (auto& c : scenario_.commands) {
    if (registers_->ever_written(c.register_id)) c.input.set(registers_->command_value(c.register_id));
  }
}

void Executive::apply(const ResolvedAction& a) {
  switch (a.kind) {
    case ActionKind::set: {
      auto target = a.target;  // a handle is a pointer: a copy writes the same storage
      target.set(a.value);
      return;
    }
    case ActionKind::offset: {
      auto target = a.target;
      target.set(target.get() + a.value);
      return;
    }
    case ActionKind::scale_disturbance: scenario_.disturbances[a.index].scale *= a.value; return;
    case ActionKind::sensor_fault:
    case ActionKind::clear_fault: {
      auto& s = scenario_.sensors[a.index].state;
      s.frozen = s.last;
      s.fault = a.kind == ActionKind::clear_fault ? SensorFault::none : a.fault;
      s.value = a.value;
      return;
    }
  }
}

void Executive::apply_due_events() {
  const std::int64_t k = plant_.step_index();
  for (std::size_t i = 0; i < scenario_.events.size(); ++i) {
    auto& e = scenario_.events[i];
    if (e.fired) continue;
    const bool due = (e.at_step && k >= *e.at_step) || (e.when && e.when->holds());
    if (!due) continue;
    for (const auto& a : e.actions) apply(a);
    e.fired = true;
    EventRecord r;
    r.step = k;
    r.time_s = plant_.time_s();
    r.kind = EventKind::scenario_event;
    r.index = static_cast<std::uint32_t>(i);
    log_event(EventSource::scenario, r);
    push_event(r);
  }
}

void Executive::publish_sensors() noexcept {
  if (!registers_) return;
  const std::int64_t k = plant_.step_index();
  for (auto& s : scenario_.sensors) {
    double v = s.source.get();
    if (s.encoder) {
      if (const auto count = s.encoder->quantise(v)) v = static_cast<double>(*count);
    }
    switch (s.state.fault) {
      case SensorFault::none: break;
      case SensorFault::bias: v += s.state.value; break;
      case SensorFault::gain: v *= s.state.value; break;
      case SensorFault::frozen: v = s.state.frozen; break;
      case SensorFault::noise: v += s.state.value * s.noise->sample(k); break;
    }
    if (s.state.fault != SensorFault::frozen) s.state.last = v;
    registers_->set_sensor(s.register_id, v);
  }
}

void Executive::push_record(bool force) noexcept {
  if (sinks_.empty()) return;
  const auto k = static_cast<std::uint64_t>(plant_.step_index());
  if (!force && !event_this_step_ && k % options_.record_every != 0) return;
  record_[0] = plant_.time_s();
  for (std::size_t i = 0; i < scenario_.record.size(); ++i) record_[i + 1] = scenario_.record[i].value.get();
  wait_for_sinks();
  for (auto* sink : sinks_) sink->push(record_);
}

// An offline run owes no deadline: rather than have a sink drop a record
// because its thread is behind, it waits for that thread.
void Executive::wait_for_sinks() noexcept {
  if (options_.clock.mode != scenario::ClockMode::offline) return;
  for (auto* sink : sinks_) {
    while (!sink->ready()) std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
}

void Executive::push_event(const EventRecord& e) noexcept {
  event_this_step_ = true;
  wait_for_sinks();
  for (auto* sink : sinks_) sink->push_event(e);
}

// A command from the monitor, between steps. Indices were checked by the
// monitor against the same plant; they are checked again here, so that a
// bad one is refused and counted instead of writing out of bounds.
void Executive::apply_command(const Command& c, EventSource source, RunResult& result) {
  EventRecord e;
  e.step = plant_.step_index();
  e.time_s = plant_.time_s();
  e.index = c.variable;
  e.element = c.element;
  e.register_id = c.register_id;
  e.fault = c.fault;
  e.value = c.value;
  const auto& vars = plant_.variables();
  const bool variable_ok = c.variable < vars.size() && c.element < vars[c.variable].length &&
                           vars[c.variable].kind != plant::Kind::constant;
  switch (c.kind) {
    case CommandKind::pause: paused_ = true; e.kind = EventKind::pause; break;
    case CommandKind::resume: paused_ = false; e.kind = EventKind::resume; break;
    case CommandKind::single_step: single_step_ = true; return;  // not an event: the step shows it
    case CommandKind::stop: stop_requested_ = true; e.kind = EventKind::stop; break;
    case CommandKind::set_variable:
    case CommandKind::offset_variable: {
      if (!variable_ok) {
        ++result.commands_refused;
        return;
      }
      auto h = plant_.handle(c.variable, c.element);
      h.set(c.kind == CommandKind::set_variable ? c.value : h.get() + c.value);
      e.kind = c.kind == CommandKind::set_variable ? EventKind::set_variable : EventKind::offset_variable;
      break;
    }
    case CommandKind::scale_disturbance: {
      auto it = std::find_if(scenario_.disturbances.begin(), scenario_.disturbances.end(), [&](const auto& d) {
        return variable_ok && d.target.same_storage(plant_.handle(c.variable, c.element));
      });
      if (it == scenario_.disturbances.end()) {
        ++result.commands_refused;
        return;
      }
      it->scale *= c.value;
      e.kind = EventKind::scale_disturbance;
      break;
    }
    case CommandKind::sensor_fault: {
      auto it = std::find_if(scenario_.sensors.begin(), scenario_.sensors.end(),
                             [&](const auto& s) { return s.register_id == c.register_id; });
      if (it == scenario_.sensors.end() || c.fault < 0 || c.fault > 4) {
        ++result.commands_refused;
        return;
      }
      it->state.frozen = it->state.last;
      it->state.fault = static_cast<SensorFault>(c.fault);
      it->state.value = c.value;
      e.kind = EventKind::sensor_fault;
      break;
    }
  }
  ++result.commands_applied;
  log_event(source, e);
  push_event(e);
}

void Executive::apply(const Command& c, EventSource source) { apply_command(c, source, result_); }

void Executive::drain_commands(RunResult& result) {
  if (!options_.commands) return;
  for (Command c; options_.commands->pop(c);) apply_command(c, EventSource::monitor, result);
}

bool Executive::may_step() noexcept {
  if (!paused_) return true;
  if (!single_step_) return false;
  single_step_ = false;
  return true;
}

void Executive::publish_live(const RunResult& result) noexcept {
  auto* live = options_.live;
  if (!live) return;
  live->steps.store(plant_.step_index(), std::memory_order_relaxed);
  live->simulated_s.store(plant_.time_s(), std::memory_order_relaxed);
  live->wall_s.store(static_cast<double>(monotonic_ns() - run_start_ns_) * 1e-9, std::memory_order_relaxed);
  live->overruns.store(result.overruns, std::memory_order_relaxed);
  live->missed_periods.store(result.missed_periods, std::memory_order_relaxed);
  live->paused.store(paused_, std::memory_order_relaxed);
  if ((plant_.step_index() & 127) == 0) {  // the sinks' counters are atomics too, but several
    std::uint64_t lost = 0;
    for (auto* sink : sinks_) lost += sink->lost();
    live->lost_records.store(lost, std::memory_order_relaxed);
  }
}

bool Executive::stop_condition(RunResult& result) {
  for (const auto& c : scenario_.finish_when) {
    if (c.holds()) {
      result.status = RunStatus::finished;
      result.reason = "finish condition '" + c.text + "' holds";
      return true;
    }
  }
  for (const auto& c : scenario_.stop_when) {
    if (c.holds()) {
      result.status = RunStatus::stopped;
      result.reason = "stop condition '" + c.text + "' holds";
      return true;
    }
  }
  return false;
}

bool Executive::ended_by_request(RunResult& result) {
  if (stop_requested_) {
    result.status = RunStatus::stopped;
    result.reason = "stopped from the monitor";
    return true;
  }
  if (options_.stop && options_.stop->load()) {
    result.status = RunStatus::stopped;
    result.reason = "stopped through the API";
    return true;
  }
  if (options_.interrupt && options_.interrupt->load()) {
    result.status = RunStatus::interrupted;
    result.reason = "interrupted by a signal";
    return true;
  }
  return false;
}

// Before each step: end the run, hand back to the caller, or step.
Executive::Next Executive::next(const Hold& hold) {
  drain_commands(result_);
  if (ended_by_request(result_)) return Next::end;
  if (scenario_.duration_steps > 0 && plant_.step_index() >= scenario_.duration_steps) {
    result_.status = RunStatus::finished;
    result_.reason = fmt::format("duration of {:g} s reached", plant_.time_s());
    return Next::end;
  }
  if (hold.at_step >= 0 && plant_.step_index() >= hold.at_step) return Next::hold;
  if (hold.request && hold.request->load()) return Next::hold;
  if (hold.when && plant_.step_index() > 0 && hold.when->holds()) return Next::hold;
  return Next::step;
}

bool Executive::step_once(RunResult& result) {
  const std::int64_t start = monotonic_ns();
  if (options_.clock.mode == scenario::ClockMode::lockstep) {  // the controller's period, as it ran
    if (last_step_start_ns_ >= 0) {
      result.cycle.add(start - last_step_start_ns_);
      if (options_.live) options_.live->cycle.add(start - last_step_start_ns_);
    }
    last_step_start_ns_ = start;
  }
  apply_commands();
  const std::int64_t k = plant_.step_index();
  for (auto& d : scenario_.disturbances) d.target.set(d.scale * d.source->sample(k));
  try {  // an event's edit of a state is taken in by the plant's code, which may fail
    apply_due_events();
    plant_.step_checked();
  } catch (const Error& e) {
    result.status = RunStatus::failed;
    result.reason = e.what();
    return false;
  }
  for (auto& f : scenario_.score) f.observe(plant_.time_s());
  publish_sensors();
  if (link_) link_->stepped(static_cast<std::uint64_t>(plant_.step_index()));
  push_record(false);
  event_this_step_ = false;
  const std::int64_t took = monotonic_ns() - start;
  result.compute.add(took);
  if (options_.live) options_.live->compute.add(took);
  publish_live(result);
  return !stop_condition(result);
}

bool Executive::run_offline(RunResult& result, const Hold& hold) {
  for (;;) {
    if (const auto n = next(hold); n != Next::step) return n == Next::end;
    if (link_) link_->poll(std::chrono::nanoseconds(0));
    if (options_.controller && controller_ended(result, monotonic_ns())) return true;
    if (!may_step()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // paused: wait for commands
      continue;
    }
    if (!step_once(result)) return true;
  }
}

bool Executive::run_lockstep(RunResult& result, const Hold& hold) {
  for (;;) {
    if (const auto n = next(hold); n != Next::step) return n == Next::end;
    if (paused_ && !single_step_) {  // the controller waits for its reply meanwhile
      pace_anchor_ns_ = -1;  // a paced run resumes at its pace, not in a burst
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    switch (wait_for_commands(result, hold, plant_.step_index() == 0)) {
      case Wait::commands: break;
      case Wait::hold: return false;
      case Wait::end: return true;
    }
    (void)may_step();
    if (!step_once(result)) return true;
    hold_pace();
  }
}

// A paced lockstep run waits, after a step, until wall time has caught up
// with simulated time / pace: the controller stays the master, but a person
// watching the monitor sees the run unfold (docs/scenario-format.md).
void Executive::hold_pace() noexcept {
  if (!(options_.clock.pace > 0.0)) return;
  const std::int64_t now = monotonic_ns();
  if (pace_anchor_ns_ < 0) {
    pace_anchor_ns_ = now;
    pace_anchor_s_ = plant_.time_s();
    return;
  }
  const auto due = pace_anchor_ns_ + static_cast<std::int64_t>(
                                         (plant_.time_s() - pace_anchor_s_) / options_.clock.pace * 1e9);
  if (due > now) sleep_until_ns(due);
}

// Realtime (wall period = the sampling period) and scaled (period / factor):
// absolute deadlines on CLOCK_MONOTONIC, so one late wake-up does not shift
// every later one.
bool Executive::run_clocked(RunResult& result, const Hold& hold, double wall_period_s) {
  // At least 1 ns: the scenario check refuses periods that round to nothing.
  const auto period = std::max<std::int64_t>(1, std::llround(wall_period_s * 1e9));
  if (!clock_started_) {  // the plant must not run before its controller exists
    if (const auto w = wait_for_start(result, hold); w != Wait::commands) return w == Wait::end;
    clock_started_ = true;
  }
  std::int64_t deadline = monotonic_ns() + period;  // each advance() starts a period anew
  for (;;) {
    if (const auto n = next(hold); n != Next::step) return n == Next::end;
    sleep_until_ns(deadline);
    const std::int64_t woke = monotonic_ns();
    if (controller_ended(result, woke)) return true;
    if (link_) link_->poll(std::chrono::nanoseconds(0));
    if (!may_step()) {  // paused: keep the period, re-anchored, so resuming starts on time
      deadline = woke + period;
      continue;
    }
    result.latency.add(woke - deadline);
    if (options_.live) options_.live->latency.add(woke - deadline);
    if (!step_once(result)) return true;
    const std::int64_t end = monotonic_ns();
    deadline += period;
    if (end > deadline) {
      ++result.overruns;
      if (options_.clock.overrun == scenario::OverrunPolicy::skip) {
        // Drop the periods already gone (simulated time goes on per step), in
        // one division: a loop of tiny periods would not end in reasonable time.
        const std::int64_t gone = (end - deadline) / period + 1;
        deadline += gone * period;
        result.missed_periods += static_cast<std::uint64_t>(gone);
      }
    }
  }
}

void Executive::begin() {
  if (begun_) return;
  begun_ = true;
  run_start_ns_ = monotonic_ns();
  started_ = Clock::now();
  if (options_.live) options_.live->running.store(true);
  publish_sensors();  // the controller's first reads see the initial state
  push_record(true);
}

bool Executive::advance(const Hold& hold) {
  begin();
  if (ended()) return true;
  const double h = plant_.sample_time_s();
  switch (options_.clock.mode) {
    case scenario::ClockMode::offline: return run_offline(result_, hold);
    case scenario::ClockMode::lockstep: return run_lockstep(result_, hold);
    case scenario::ClockMode::realtime: return run_clocked(result_, hold, h);
    case scenario::ClockMode::scaled: return run_clocked(result_, hold, h / options_.clock.factor);
  }
  return true;
}

RunResult Executive::finish() {
  begin();
  if (!ended()) {
    result_.status = RunStatus::stopped;
    result_.reason = "ended by its caller before its end";
  }
  auto& result = result_;
  result.wall_s = std::chrono::duration<double>(Clock::now() - started_).count();
  result.steps = plant_.step_index();
  result.simulated_s = plant_.time_s();
  if (link_) link_->finish(result.status == RunStatus::stalled ? link::status_stalled : link::status_finished);
  for (auto* sink : sinks_) {
    sink->close();
    result.lost_records += sink->lost();
  }
  if (options_.live) {
    publish_live(result);
    options_.live->lost_records.store(result.lost_records);
    options_.live->end(result.status, result.reason);  // the page says how it ended
    options_.live->running.store(false);
  }
  return std::move(result_);
}

RunResult Executive::run() {
  begin();
  while (!advance(Hold{})) {
  }
  return finish();
}

}  // namespace cadmus::run
