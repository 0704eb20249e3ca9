// Heun's predictor-corrector (explicit trapezoidal rule), thesis eq. 3.52:
// Euler predictor x* = x + h f(t, x), corrector x += h/2 (f(t, x) + f(t + h, x*)).
// Second order; stable on y' = lambda y for |1 + z + z^2/2| <= 1, z = h lambda.
#pragma once

#include <cstddef>

#include "cadmus/solve/state.hpp"
#include "cadmus/solve/step_size.hpp"

namespace cadmus::solve {

template <StateVector S>
class Heun {
 public:
  using state_type = S;
  static constexpr int order = 2;

  Heun() = default;
  explicit Heun(const S& prototype) : k1_(prototype), k2_(prototype), xp_(prototype) {}

  // Advances x from t to t + h in place. Allocation-free once sized.
  template <System<S> F>
  void do_step(F&& sys, S& x, double t, double h) {
    require_valid_step(h);
    detail::size_like(k1_, x);
    detail::size_like(k2_, x);
    detail::size_like(xp_, x);
    using T = std::ranges::range_value_t<S>;
    const T th = static_cast<T>(h);
    const T half_h = static_cast<T>(h / 2);
    const std::size_t n = x.size();
    sys(x, k1_, t);
    for (std::size_t i = 0; i < n; ++i) xp_[i] = x[i] + th * k1_[i];
    sys(xp_, k2_, t + h);
    for (std::size_t i = 0; i < n; ++i) x[i] += half_h * (k1_[i] + k2_[i]);
  }

 private:
  S k1_{}, k2_{}, xp_{};
};

}  // namespace cadmus::solve
