// Measured convergence order of each stepper on problems with known solutions.
// Halving h must divide the global error at a fixed end time by 2^p, p being
// the method's order; a wrong coefficient anywhere drops p to 1 or 2.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "cadmus/solve/steppers.hpp"

namespace {

using cadmus::solve::Abm4;
using cadmus::solve::Euler;
using cadmus::solve::Heun;
using cadmus::solve::Rk4;

// A test problem: right-hand side, initial state, end time and exact end state.
template <class S>
struct Problem {
  std::function<void(const S&, S&, double)> f;
  S x0;
  double t_end;
  S exact;
};

// y' = lambda y, lambda = -1.5: y(t) = exp(lambda t).
template <class S>
Problem<S> decay() {
  S x0{};
  if constexpr (requires { x0.resize(1); }) x0.resize(1);
  x0[0] = 1.0;
  S exact = x0;
  exact[0] = std::exp(-1.5 * 2.0);
  return {[](const S& x, S& d, double) { d[0] = -1.5 * x[0]; }, x0, 2.0, exact};
}

// x'' = -w^2 x, x(0) = 1, x'(0) = 0: x = cos(w t), x' = -w sin(w t).
template <class S>
Problem<S> oscillator() {
  constexpr double w = 2.0;
  constexpr double t_end = 3.0;
  S x0{};
  if constexpr (requires { x0.resize(2); }) x0.resize(2);
  x0[0] = 1.0;
  x0[1] = 0.0;
  S exact = x0;
  exact[0] = std::cos(w * t_end);
  exact[1] = -w * std::sin(w * t_end);
  return {[](const S& x, S& d, double) {
            d[0] = x[1];
            d[1] = -w * w * x[0];
          },
          x0, t_end, exact};
}

// A forced linear system, y' = -y + sin t, y(0) = 0:
// y = (sin t - cos t + exp(-t)) / 2. The forcing checks each stage's time.
template <class S>
Problem<S> forced() {
  constexpr double t_end = 4.0;
  S x0{};
  if constexpr (requires { x0.resize(1); }) x0.resize(1);
  x0[0] = 0.0;
  S exact = x0;
  exact[0] = (std::sin(t_end) - std::cos(t_end) + std::exp(-t_end)) / 2.0;
  return {[](const S& x, S& d, double t) { d[0] = -x[0] + std::sin(t); }, x0, t_end, exact};
}

template <template <class> class Method, class S>
double global_error(const Problem<S>& p, double h) {
  Method<S> stepper(p.x0);
  S x = p.x0;
  const auto steps = static_cast<std::int64_t>(std::llround(p.t_end / h));
  cadmus::solve::integrate_const(stepper, p.f, x, 0.0, h, steps);
  double err = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) err = std::max(err, std::abs(x[i] - p.exact[i]));
  return err;
}

// Order measured from each halving of h0; every one must be within 0.15 of p.
template <template <class> class Method, class S>
void expect_order(const Problem<S>& p, double h0, double expected) {
  double h = h0;
  double previous = global_error<Method>(p, h);
  for (int halving = 0; halving < 3; ++halving) {
    h /= 2;
    const double e = global_error<Method>(p, h);
    const double order = std::log2(previous / e);
    EXPECT_NEAR(order, expected, 0.15) << "from h = " << 2 * h << " to h = " << h
                                       << ", errors " << previous << " and " << e;
    previous = e;
  }
}

using Fixed1 = std::array<double, 1>;
using Fixed2 = std::array<double, 2>;
using Dynamic = std::vector<double>;

// The step sizes are chosen so that the coarsest is in the asymptotic regime
// and the finest error stays far above rounding (about 1e-12 at least).
TEST(Convergence, EulerIsFirstOrder) {
  expect_order<Euler>(decay<Fixed1>(), 0.01, 1.0);
  expect_order<Euler>(oscillator<Fixed2>(), 0.001, 1.0);
  expect_order<Euler>(forced<Dynamic>(), 0.01, 1.0);
}

TEST(Convergence, HeunIsSecondOrder) {
  expect_order<Heun>(decay<Fixed1>(), 0.02, 2.0);
  expect_order<Heun>(oscillator<Dynamic>(), 0.01, 2.0);
  expect_order<Heun>(forced<Fixed1>(), 0.02, 2.0);
}

TEST(Convergence, Rk4IsFourthOrder) {
  expect_order<Rk4>(decay<Dynamic>(), 0.1, 4.0);
  expect_order<Rk4>(oscillator<Fixed2>(), 0.05, 4.0);
  expect_order<Rk4>(forced<Fixed1>(), 0.1, 4.0);
}

// ABM4's error constant is larger than RK4's and its next term (h^5) reaches
// further, so the measured order is 4 + O(h) and settles within 0.15 of 4
// only from h of about 0.025 here (at 0.05 it reads 4.2 to 4.4).
TEST(Convergence, Abm4IsFourthOrder) {
  expect_order<Abm4>(decay<Fixed1>(), 0.0125, 4.0);
  expect_order<Abm4>(oscillator<Dynamic>(), 0.025, 4.0);
  expect_order<Abm4>(forced<Fixed1>(), 0.025, 4.0);
}

// The same method on a fixed-size and a runtime-size state gives the same bits.
TEST(Convergence, FixedAndRuntimeSizeStatesAgreeExactly) {
  EXPECT_EQ(global_error<Rk4>(oscillator<Fixed2>(), 0.01),
            global_error<Rk4>(oscillator<Dynamic>(), 0.01));
  EXPECT_EQ(global_error<Abm4>(oscillator<Fixed2>(), 0.01),
            global_error<Abm4>(oscillator<Dynamic>(), 0.01));
}

}  // namespace
