// Driving a stepper over time. Simulated time is always t0 + k h with an
// integer step counter k, never an accumulated sum, so that a long run does
// not drift from the sampling instants.
#pragma once

#include <cstdint>

#include "cadmus/solve/state.hpp"
#include "cadmus/solve/step_size.hpp"

namespace cadmus::solve {

template <class St, class F, class S>
concept Stepper = StateVector<S> && System<F, S> && requires(St& st, F& f, S& x, double t) {
  st.do_step(f, x, t, t);
};

// One sampling period of length `period` split into `substeps` equal steps,
// starting at t0. Inputs the system reads stay as they are for the whole period;
// when they changed since the last period, call held_inputs_changed() first.
template <StateVector S, System<S> F, class St>
  requires Stepper<St, F, S>
void advance_period(St& stepper, F&& sys, S& x, double t0, double period, int substeps = 1) {
  require_valid_step(period, "sampling period");
  if (substeps < 1) {
    throw Error(ErrorCode::invalid_argument,
                "substeps per sampling period must be at least 1, got " + std::to_string(substeps));
  }
  const double h = period / substeps;
  for (int i = 0; i < substeps; ++i) stepper.do_step(sys, x, t0 + i * h, h);
}

// Tells a stepper that a value its system holds over the period (a sampled
// controller's command, a disturbance sample) changed at the period's start.
// A multistep method's stored slopes belong to the old value, and
// extrapolating them would make it first order in a closed loop, so its
// history starts again (ABM4: three RK4 steps); a one-step method needs nothing.
template <class St>
void held_inputs_changed(St& stepper) noexcept {
  if constexpr (requires { stepper.restart(); }) stepper.restart();
}

// `steps` steps of size h from t0; observer(x, t) sees the initial state and
// the state after every step.
template <StateVector S, System<S> F, class St, class Observer>
  requires Stepper<St, F, S>
void integrate_const(St& stepper, F&& sys, S& x, double t0, double h, std::int64_t steps,
                     Observer&& observer) {
  require_valid_step(h);
  observer(static_cast<const S&>(x), t0);
  for (std::int64_t k = 0; k < steps; ++k) {
    stepper.do_step(sys, x, t0 + static_cast<double>(k) * h, h);
    observer(static_cast<const S&>(x), t0 + static_cast<double>(k + 1) * h);
  }
}

template <StateVector S, System<S> F, class St>
  requires Stepper<St, F, S>
void integrate_const(St& stepper, F&& sys, S& x, double t0, double h, std::int64_t steps) {
  integrate_const(stepper, sys, x, t0, h, steps, [](const S&, double) {});
}

}  // namespace cadmus::solve
