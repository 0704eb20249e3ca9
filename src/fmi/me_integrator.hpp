// A Model Exchange FMU integrated by Cadmus's fixed-step solvers (Euler,
// Heun, RK4 of include/cadmus/solve) inside the FMI event loop (FMI 2.0
// section 3.1, FMI 3.0 section 3.1):
//  - time events: a step ends at the FMU's next event time, the event is
//    handled there and the step goes on to its end;
//  - state events: the event indicators are compared before and after each
//    step; on a change of domain (z > 0 against z <= 0) the crossing is located
//    by bisection on the step length, re-taking the one step from its start,
//    until the bracket is at most `event_tolerance_s` wide; the step is cut at
//    the bracket's right end (the first point found past the crossing), the
//    event handled there, and the rest of the step integrated after it;
//  - step events: completedIntegratorStep asking for event mode.
// Each event is the FMI event iteration (update discrete states until none
// is needed), then continuous-time mode again with the states re-read
// (reinitialisation), and the indicators re-read.
// An event that falls on the end of a period (a time event there, a step
// event of its last step), and the event mode initialisation ends in, are
// handled at the start of the next period instead, after that period's
// inputs are set (in event mode): as a compiled plant samples its inputs at
// the start of its step, and as its record at a period's end holds the values
// before that sample (docs/fmi.md "Model Exchange: solver and events").
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <variant>
#include <vector>

#include "cadmus/solve/euler.hpp"
#include "cadmus/solve/heun.hpp"
#include "cadmus/solve/rk4.hpp"
#include "fmu_calls.hpp"

namespace cadmus::fmi {

enum class Method { euler, heun, rk4 };

class MeIntegrator {
 public:
  using State = std::vector<double>;
  // completed_needed: whether completedIntegratorStep follows each step
  // (ModelDescription::completed_step_needed); when not, none is called.
  MeIntegrator(FmuCalls& fmu, std::size_t states, std::size_t indicators, Method method, double event_tolerance_s,
               bool completed_needed = true);

  // Right after exitInitializationMode (the FMU is in event mode): the states
  // read; the event iteration waits for the first advance.
  void start(double t);
  // Integrates from the present time to t_end, handling every event on the way.
  void advance(double t_end);
  // The states were written from outside (x() holds them): the FMU is told.
  void states_edited();
  // Values only event mode may take (discrete inputs, tunable parameters):
  // `set` runs in event mode, then the event iteration follows.
  void in_event_mode(const std::function<void()>& set);
  // Continuous inputs were set: an indicator that changed domain with them
  // is an event at the present time.
  void inputs_set();

  [[nodiscard]] State& x() noexcept { return x_; }
  [[nodiscard]] double time() const noexcept { return t_; }
  [[nodiscard]] std::int64_t events() const noexcept { return events_; }
  // The FMU is in event mode, its event iteration waiting for the next advance.
  [[nodiscard]] bool pending() const noexcept { return pending_; }

 private:
  void step_from(const State& from, State& to, double t, double h);
  void evaluate_indicators(double t, const State& x, State& z);
  [[nodiscard]] bool crossed(const State& before, const State& after) const noexcept;
  double locate(double t, double h, State& x_event);
  void handle_event();
  void settle_pending();
  void to_time(double t);
  void to_states(const State& x);
  bool completed_step(bool& terminate);
  void event_iteration();
  [[noreturn]] void terminated() const;

  FmuCalls& fmu_;
  std::variant<solve::Euler<State>, solve::Heun<State>, solve::Rk4<State>> stepper_;
  double tolerance_;
  bool completed_needed_;
  double t_ = 0.0;
  State x_, x0_, x1_, z_, z1_, zm_, xm_;
  bool next_defined_ = false;
  bool pending_ = false;
  // What the FMU was last given (or gave): setTime and setContinuousStates
  // are skipped when they would give it the same again (RK4's two midpoint
  // stages share a time; a step starts from the states it ended with).
  double time_given_ = 0.0;
  State states_given_;
  double next_time_ = 0.0;
  std::int64_t events_ = 0;
};

// Called at every stage of every step: inline.
inline void MeIntegrator::to_time(double t) {
  fmu_.now_s = t;
  if (t == time_given_) return;
  fmu_.set_time(t);
  time_given_ = t;
}

inline void MeIntegrator::to_states(const State& x) {
  const std::size_t n = x.size();
  std::size_t i = 0;
  while (i < n && x[i] == states_given_[i]) ++i;  // a NaN compares unequal: set again
  if (i == n) return;
  fmu_.set_states(x);
  for (; i < n; ++i) states_given_[i] = x[i];  // the equal head is already there
}

}  // namespace cadmus::fmi
