#include "executive.hpp"

#include <time.h>

#include <chrono>
#include <cmath>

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

std::string_view to_string(RunStatus status) noexcept {
  switch (status) {
    case RunStatus::finished: return "finished";
    case RunStatus::stopped: return "stopped";
    case RunStatus::stalled: return "stalled";
    case RunStatus::failed: return "failed";
    case RunStatus::interrupted: return "interrupted";
  }
  return "?";
}

Executive::Executive(plant::Plant& plant, ResolvedScenario& scenario, link::Link* link,
                     link::RegisterMap* registers, CsvRecorder* recorder, ExecutiveOptions options)
    : plant_(plant), scenario_(scenario), link_(link), registers_(registers), recorder_(recorder),
      options_(options) {
  if (recorder_) record_.assign(recorder_->record_size(), 0.0);
}

void Executive::apply_commands() noexcept {
  if (!registers_) return;
  for (auto& c : scenario_.commands) {
    if (registers_->ever_written(c.register_id)) c.input.set(registers_->command_value(c.register_id));
  }
}

void Executive::apply(const ResolvedAction& a) noexcept {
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

void Executive::apply_due_events(RunResult& result) {
  const std::int64_t k = plant_.step_index();
  for (std::size_t i = 0; i < scenario_.events.size(); ++i) {
    auto& e = scenario_.events[i];
    if (e.fired) continue;
    const bool due = (e.at_step && k >= *e.at_step) || (e.when && e.when->holds());
    if (!due) continue;
    for (const auto& a : e.actions) apply(a);
    e.fired = true;
    result.events.push_back({k, plant_.time_s(), i});  // capacity reserved: no allocation
    pending_event_ = static_cast<int>(i);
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

void Executive::push_record(int event_index) noexcept {
  if (!recorder_) return;
  const auto k = static_cast<std::uint64_t>(plant_.step_index());
  if (event_index < 0 && k % options_.record_every != 0) return;
  record_[0] = plant_.time_s();
  for (std::size_t i = 0; i < scenario_.record.size(); ++i) record_[i + 1] = scenario_.record[i].value.get();
  record_.back() = event_index;
  recorder_->push(record_);
}

bool Executive::stop_condition(RunResult& result) {
  for (const auto& c : scenario_.stop_when) {
    if (c.holds()) {
      result.status = RunStatus::stopped;
      result.reason = "stop condition '" + c.text + "' holds";
      return true;
    }
  }
  return false;
}

bool Executive::done(RunResult& result) const {
  if (options_.interrupt && options_.interrupt->load()) {
    result.status = RunStatus::interrupted;
    result.reason = "interrupted by a signal";
    return true;
  }
  if (scenario_.duration_steps > 0 && plant_.step_index() >= scenario_.duration_steps) {
    result.status = RunStatus::finished;
    return true;
  }
  return false;
}

bool Executive::step_once(RunResult& result) {
  const std::int64_t start = monotonic_ns();
  apply_commands();
  const std::int64_t k = plant_.step_index();
  for (auto& d : scenario_.disturbances) d.target.set(d.scale * d.source->sample(k));
  pending_event_ = -1;
  apply_due_events(result);
  try {
    plant_.step_checked();
  } catch (const Error& e) {
    result.status = RunStatus::failed;
    result.reason = e.what();
    return false;
  }
  publish_sensors();
  if (link_) link_->stepped(static_cast<std::uint64_t>(plant_.step_index()));
  push_record(pending_event_);
  result.compute.add(monotonic_ns() - start);
  return !stop_condition(result);
}

void Executive::run_offline(RunResult& result) {
  while (!done(result)) {
    if (link_) link_->poll(std::chrono::nanoseconds(0));
    if (!step_once(result)) return;
  }
}

void Executive::run_lockstep(RunResult& result) {
  const auto stall = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(options_.clock.stall_timeout_s));
  while (!done(result)) {
    const auto deadline = Clock::now() + stall;
    for (;;) {
      if (options_.interrupt && options_.interrupt->load()) return (void)done(result);
      const auto now = Clock::now();
      if (now >= deadline) {
        result.status = RunStatus::stalled;
        result.reason = "no complete set of commands for " +
                        std::to_string(options_.clock.stall_timeout_s) + " s";
        return;
      }
      const auto wait = std::min<Clock::duration>(deadline - now, std::chrono::milliseconds(100));
      if (link_->poll(wait) == link::PollResult::step_requested) break;
    }
    if (!step_once(result)) return;
  }
}

// Realtime (wall period = the sampling period) and scaled (period / factor):
// absolute deadlines on CLOCK_MONOTONIC, so one late wake-up does not shift
// every later one.
void Executive::run_clocked(RunResult& result, double wall_period_s) {
  const auto period = static_cast<std::int64_t>(std::llround(wall_period_s * 1e9));
  std::int64_t next = monotonic_ns() + period;
  while (!done(result)) {
    sleep_until_ns(next);
    const std::int64_t woke = monotonic_ns();
    result.latency.add(woke - next);
    if (link_) link_->poll(std::chrono::nanoseconds(0));
    if (!step_once(result)) return;
    const std::int64_t end = monotonic_ns();
    next += period;
    if (end > next) {
      ++result.overruns;
      if (options_.clock.overrun == scenario::OverrunPolicy::skip) {
        while (next <= end) {  // drop the periods already gone; simulated time goes on per step
          next += period;
          ++result.missed_periods;
        }
      }
    }
  }
}

RunResult Executive::run() {
  RunResult result;
  result.events.reserve(scenario_.events.size());
  publish_sensors();  // the controller's first reads see the initial state
  push_record(-1);
  const auto start = Clock::now();
  const double h = plant_.sample_time_s();
  switch (options_.clock.mode) {
    case scenario::ClockMode::offline: run_offline(result); break;
    case scenario::ClockMode::lockstep: run_lockstep(result); break;
    case scenario::ClockMode::realtime: run_clocked(result, h); break;
    case scenario::ClockMode::scaled: run_clocked(result, h / options_.clock.factor); break;
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  result.steps = plant_.step_index();
  result.simulated_s = plant_.time_s();
  if (link_) link_->finish(static_cast<int>(result.status == RunStatus::stalled ? 2 : 1));
  if (recorder_) {
    recorder_->close();
    result.lost_records = recorder_->lost();
  }
  return result;
}

}  // namespace cadmus::run
