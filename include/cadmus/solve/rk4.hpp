// Classical fourth-order Runge-Kutta, thesis eqs. 3.53-3.57:
// x[n+1] = x[n] + h/6 (k1 + 2 k2 + 2 k3 + k4), slopes at t, t + h/2 (twice), t + h.
// Stable on y' = lambda y for real h lambda in [-2.7853, 0].
#pragma once

#include <cstddef>

#include "cadmus/solve/state.hpp"
#include "cadmus/solve/step_size.hpp"

namespace cadmus::solve {

template <StateVector S>
class Rk4 {
 public:
  using state_type = S;
  static constexpr int order = 4;

  Rk4() = default;
  explicit Rk4(const S& prototype)
      : k1_(prototype), k2_(prototype), k3_(prototype), k4_(prototype), xt_(prototype) {}

  // Advances x from t to t + h in place. Allocation-free once sized.
  template <System<S> F>
  void do_step(F&& sys, S& x, double t, double h) {
    require_valid_step(h);
    detail::size_like(k1_, x);
    sys(x, k1_, t);
    step_from_slope(sys, x, k1_, t, h);
  }

  // The same step when dxdt = f(t, x) is already known (ABM4's start-up uses
  // this so that the slope it stores is the one RK4 used).
  template <System<S> F>
  void do_step(F&& sys, S& x, const S& dxdt, double t, double h) {
    require_valid_step(h);
    step_from_slope(sys, x, dxdt, t, h);
  }

 private:
  template <class F>
  void step_from_slope(F& sys, S& x, const S& dxdt, double t, double h) {
    detail::size_like(k2_, x);
    detail::size_like(k3_, x);
    detail::size_like(k4_, x);
    detail::size_like(xt_, x);
    using T = std::ranges::range_value_t<S>;
    const T th = static_cast<T>(h);
    const T half_h = static_cast<T>(h / 2);
    const T sixth_h = static_cast<T>(h / 6);
    const T third_h = static_cast<T>(h / 3);
    const std::size_t n = x.size();
    const double t_mid = t + h / 2;

    for (std::size_t i = 0; i < n; ++i) xt_[i] = x[i] + half_h * dxdt[i];
    sys(xt_, k2_, t_mid);
    for (std::size_t i = 0; i < n; ++i) xt_[i] = x[i] + half_h * k2_[i];
    sys(xt_, k3_, t_mid);
    for (std::size_t i = 0; i < n; ++i) xt_[i] = x[i] + th * k3_[i];
    sys(xt_, k4_, t + h);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] += sixth_h * (dxdt[i] + k4_[i]) + third_h * (k2_[i] + k3_[i]);
    }
  }

  S k1_{}, k2_{}, k3_{}, k4_{}, xt_{};
};

}  // namespace cadmus::solve
