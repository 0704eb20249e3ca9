// Fixed-step integration of a Model Exchange FMU with located events
// (me_integrator.hpp says how).
#include "me_integrator.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "cadmus/error.hpp"

namespace cadmus::fmi {
namespace {

constexpr int max_event_iterations = 1000;  // discrete-state updates of one event
constexpr int max_events_per_step = 10000;  // more: the model chatters (Zeno)
constexpr int max_bisections = 200;

// A state vector is a handful of doubles: a plain loop, not a call to memmove.
inline void copy_states(const MeIntegrator::State& from, MeIntegrator::State& to) noexcept {
  for (std::size_t i = 0; i < from.size(); ++i) to[i] = from[i];
}

std::variant<solve::Euler<MeIntegrator::State>, solve::Heun<MeIntegrator::State>, solve::Rk4<MeIntegrator::State>>
make_stepper(Method m, const MeIntegrator::State& prototype) {
  switch (m) {
    case Method::euler: return solve::Euler<MeIntegrator::State>(prototype);
    case Method::heun: return solve::Heun<MeIntegrator::State>(prototype);
    case Method::rk4: break;
  }
  return solve::Rk4<MeIntegrator::State>(prototype);
}

}  // namespace

MeIntegrator::MeIntegrator(FmuCalls& fmu, std::size_t states, std::size_t indicators, Method method,
                           double event_tolerance_s, bool completed_needed)
    : fmu_(fmu), stepper_(make_stepper(method, State(states))), tolerance_(event_tolerance_s),
      completed_needed_(completed_needed), x_(states),
      x0_(states), x1_(states), z_(indicators), z1_(indicators), zm_(indicators), xm_(states),
      states_given_(states) {}

bool MeIntegrator::completed_step(bool& terminate) {
  terminate = false;
  return completed_needed_ && fmu_.completed_integrator_step(terminate);
}

void MeIntegrator::start(double t) {
  t_ = t;
  fmu_.now_s = t;
  fmu_.get_states(x_);
  time_given_ = t;  // the FMU's time from initialisation
  states_given_ = x_;
  pending_ = true;
}

// The event the FMU waits in (event mode) is handled now.
void MeIntegrator::settle_pending() {
  if (!pending_) return;
  pending_ = false;
  fmu_.now_s = t_;
  event_iteration();
}

void MeIntegrator::terminated() const {
  throw Error(ErrorCode::model_refused,
              fmt::format("the FMU asked to terminate the simulation at t = {:.9g} s", t_));
}

void MeIntegrator::event_iteration() {
  for (int i = 0;; ++i) {
    if (i == max_event_iterations) {
      throw Error(ErrorCode::model_refused,
                  fmt::format("the FMU's event iteration at t = {:.9g} s did not settle in {} updates", t_,
                              max_event_iterations));
    }
    const EventUpdate u = fmu_.update_discrete_states();
    if (u.terminate) terminated();
    next_defined_ = u.next_time_defined;
    next_time_ = u.next_time;
    if (!u.needs_more) break;
  }
  fmu_.enter_continuous_time_mode();
  fmu_.get_states(x_);
  std::copy(x_.begin(), x_.end(), states_given_.begin());  // what it holds now (a reinitialisation)
  fmu_.get_indicators(z_);
}

void MeIntegrator::handle_event() {
  ++events_;
  fmu_.enter_event_mode();
  event_iteration();
}

void MeIntegrator::in_event_mode(const std::function<void()>& set) {
  fmu_.now_s = t_;
  if (pending_) {  // already in event mode: the iteration follows at the advance
    set();
    return;
  }
  fmu_.enter_event_mode();
  set();
  event_iteration();
}

void MeIntegrator::states_edited() {
  // Continuous states are set in continuous-time mode only (FMI 2.0 section
  // 3.2.3, FMI 3.0 section 3.2): a waiting event is handled first.
  const State edited = x_;
  settle_pending();
  x_ = edited;
  to_time(t_);
  fmu_.set_states(x_);  // always: the edit is news to the FMU
  std::copy(x_.begin(), x_.end(), states_given_.begin());
  fmu_.get_indicators(z_);
}

void MeIntegrator::inputs_set() {
  if (z_.empty() || pending_) return;  // a waiting event re-reads the indicators
  fmu_.get_indicators(z1_);
  if (crossed(z_, z1_)) handle_event();
  else z_.swap(z1_);
}

void MeIntegrator::step_from(const State& from, State& to, double t, double h) {
  copy_states(from, to);
  auto system = [this](const State& x, State& dxdt, double time) {
    to_time(time);
    to_states(x);
    fmu_.get_derivatives(dxdt);
  };
  std::visit([&](auto& s) { s.do_step(system, to, t, h); }, stepper_);
}

void MeIntegrator::evaluate_indicators(double t, const State& x, State& z) {
  to_time(t);
  to_states(x);
  if (!z.empty()) fmu_.get_indicators(z);  // none declared: no call
}

// FMI 2.0 section 3.1 and FMI 3.0 section 3.1: an event when an indicator
// changes its domain, from z > 0 to z <= 0 or back.
bool MeIntegrator::crossed(const State& before, const State& after) const noexcept {
  for (std::size_t i = 0; i < before.size(); ++i) {
    if ((before[i] > 0.0) != (after[i] > 0.0)) return true;
  }
  return false;
}

// The shortest step from (t, x0_) found to cross, to within the tolerance;
// its state in x_event.
double MeIntegrator::locate(double t, double h, State& x_event) {
  double lo = 0.0, hi = h;
  std::copy(x1_.begin(), x1_.end(), x_event.begin());
  for (int i = 0; i < max_bisections && hi - lo > tolerance_; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;  // the bracket is as narrow as doubles allow
    step_from(x0_, xm_, t, mid);
    evaluate_indicators(t + mid, xm_, zm_);
    if (crossed(z_, zm_)) {
      hi = mid;
      std::copy(xm_.begin(), xm_.end(), x_event.begin());
    } else {
      lo = mid;
    }
  }
  return hi;
}

void MeIntegrator::advance(double t_end) {
  settle_pending();
  const double eps = 1e-12 * std::max(1.0, std::abs(t_end));
  for (int n = 0; t_ < t_end - eps; ++n) {
    if (n == max_events_per_step) {
      throw Error(ErrorCode::model_refused,
                  fmt::format("more than {} events in one step from t = {:.9g} s: the model chatters",
                              max_events_per_step, t_));
    }
    double stop = t_end;
    bool timed = false;
    if (next_defined_ && next_time_ <= t_end + eps) {
      stop = next_time_ >= t_end - eps ? t_end : next_time_;
      timed = true;
    }
    if (stop <= t_ + eps) {  // a time event now
      next_defined_ = false;
      handle_event();
      continue;
    }
    copy_states(x_, x0_);
    step_from(x0_, x1_, t_, stop - t_);
    evaluate_indicators(stop, x1_, z1_);
    bool terminate = false;
    if (crossed(z_, z1_)) {
      const double h = locate(t_, stop - t_, x_);
      t_ += h;
      fmu_.now_s = t_;
      evaluate_indicators(t_, x_, z1_);
      (void)completed_step(terminate);
      if (terminate) terminated();
      handle_event();
      continue;
    }
    t_ = stop;
    x_.swap(x1_);
    z_.swap(z1_);
    const bool step_event = completed_step(terminate);
    if (terminate) terminated();
    if (timed) next_defined_ = false;
    if (!timed && !step_event) continue;
    if (t_ >= t_end - eps) {  // on the period's end: after the next period's inputs are set
      ++events_;
      fmu_.enter_event_mode();
      pending_ = true;
      break;
    }
    handle_event();
  }
  t_ = t_end;
}

}  // namespace cadmus::fmi
