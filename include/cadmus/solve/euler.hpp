// Forward Euler, thesis eq. 3.51: x[n+1] = x[n] + h f(t[n], x[n]).
// First order; stable on y' = lambda y for |1 + h lambda| <= 1.
#pragma once

#include <cstddef>

#include "cadmus/solve/state.hpp"
#include "cadmus/solve/step_size.hpp"

namespace cadmus::solve {

template <StateVector S>
class Euler {
 public:
  using state_type = S;
  static constexpr int order = 1;

  Euler() = default;
  explicit Euler(const S& prototype) : dxdt_(prototype) {}

  // Advances x from t to t + h in place. Allocation-free once sized.
  template <System<S> F>
  void do_step(F&& sys, S& x, double t, double h) {
    require_valid_step(h);
    detail::size_like(dxdt_, x);
    sys(x, dxdt_, t);
    using T = std::ranges::range_value_t<S>;
    const T th = static_cast<T>(h);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += th * dxdt_[i];
  }

 private:
  S dxdt_{};
};

}  // namespace cadmus::solve
