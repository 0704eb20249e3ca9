// Adams-Bashforth-Moulton, fourth order, thesis eqs. 3.58-3.59, run as
// predict-evaluate-correct-evaluate:
//   x* = x[n] + h/24 (55 f[n] - 59 f[n-1] + 37 f[n-2] - 9 f[n-3])   (AB4)
//   x[n+1] = x[n] + h/24 (9 f(t[n+1], x*) + 19 f[n] - 5 f[n-1] + f[n-2])   (AM4)
// It cannot start itself: after construction, restart() or a change of h the
// next three steps are classical RK4, whose first slopes fill the history.
#pragma once

#include <array>
#include <cstddef>

#include "cadmus/solve/rk4.hpp"
#include "cadmus/solve/state.hpp"
#include "cadmus/solve/step_size.hpp"

namespace cadmus::solve {

template <StateVector S>
class Abm4 {
 public:
  using state_type = S;
  static constexpr int order = 4;
  static constexpr int startup_steps = 3;

  Abm4() = default;
  explicit Abm4(const S& prototype)
      : starter_(prototype), f_{prototype, prototype, prototype, prototype},
        xp_(prototype), fp_(prototype) {}

  // Forget the slope history, e.g. after a discontinuity (a backlash contact, a
  // state edited between steps, a held input that a sampled controller changed:
  // see held_inputs_changed() in integrate.hpp): the next three steps are RK4 again.
  void restart() noexcept { stored_ = 0; }

  // True while the next step will be an RK4 start-up step.
  [[nodiscard]] bool starting() const noexcept { return stored_ < startup_steps; }

  // Advances x from t to t + h in place. Allocation-free once sized.
  //
  // The final "evaluate" of PECE, f(t[n+1], x[n+1]), is taken at the start of
  // the next step rather than the end of this one. It costs the same two
  // evaluations per step, and the slope then sees the inputs and any state
  // edits the caller made between steps, as eq. 3.58's f[n] = f(t[n], x[n], u[n]) asks.
  template <System<S> F>
  void do_step(F&& sys, S& x, double t, double h) {
    require_valid_step(h);
    if (h != h_) {  // a multistep history is only valid for the step it was taken with
      restart();
      h_ = h;
    }
    for (auto& f : f_) detail::size_like(f, x);
    detail::size_like(xp_, x);
    detail::size_like(fp_, x);

    newest_ = (newest_ + 1) % 4;
    sys(x, f_[newest_], t);
    if (stored_ < startup_steps) {
      starter_.do_step(sys, x, f_[newest_], t, h);
      ++stored_;
      return;
    }
    predict_correct(sys, x, t, h);
  }

 private:
  // f[n - age], age 0 being the slope just evaluated at the step's start.
  [[nodiscard]] const S& slope(std::size_t age) const { return f_[(newest_ + 4 - age) % 4]; }

  template <class F>
  void predict_correct(F& sys, S& x, double t, double h) {
    using T = std::ranges::range_value_t<S>;
    const T c = static_cast<T>(h / 24);
    const S& f0 = slope(0);
    const S& f1 = slope(1);
    const S& f2 = slope(2);
    const S& f3 = slope(3);
    const std::size_t n = x.size();
    for (std::size_t i = 0; i < n; ++i) {
      xp_[i] = x[i] + c * (T(55) * f0[i] - T(59) * f1[i] + T(37) * f2[i] - T(9) * f3[i]);
    }
    sys(xp_, fp_, t + h);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] += c * (T(9) * fp_[i] + T(19) * f0[i] - T(5) * f1[i] + f2[i]);
    }
  }

  Rk4<S> starter_{};
  std::array<S, 4> f_{};  // ring of the last four slopes
  S xp_{}, fp_{};
  std::size_t newest_ = 3;
  int stored_ = 0;  // slopes in the ring that belong to the current run
  double h_ = 0.0;
};

}  // namespace cadmus::solve
