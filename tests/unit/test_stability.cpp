// Linear stability on y' = lambda y: each method multiplies y by its
// stability polynomial R(h lambda) per step, so just inside the theoretical
// boundary the solution decays and just outside it grows without bound.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>

#include "cadmus/solve/steppers.hpp"

namespace {

using cadmus::solve::Euler;
using cadmus::solve::Heun;
using cadmus::solve::Rk4;
using State = std::array<double, 1>;
using State2 = std::array<double, 2>;

constexpr double lambda = -10.0;
constexpr int steps = 4000;

// R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 equals 1 again at the real root of
// z^3 + 4 z^2 + 12 z + 24 = 0 (computed with numpy.roots).
constexpr double rk4_real_boundary = -2.785293563405285;

template <template <class> class Method>
double magnitude_after(double z) {
  const double h = z / lambda;
  Method<State> stepper;
  State y{1.0};
  auto f = [](const State& x, State& d, double) { d[0] = lambda * x[0]; };
  cadmus::solve::integrate_const(stepper, f, y, 0.0, h, steps);
  return std::abs(y[0]);
}

// With |R| = 1 -/+ about 1 %, 4000 steps shrink or grow y by more than 1e10
// and 1e-10; the thresholds sit far from both.
template <template <class> class Method>
void expect_boundary(double z_boundary) {
  EXPECT_LT(magnitude_after<Method>(0.99 * z_boundary), 1e-3) << "just inside " << z_boundary;
  EXPECT_GT(magnitude_after<Method>(1.01 * z_boundary), 1e3) << "just outside " << z_boundary;
}

TEST(Stability, EulerBoundaryAtMinusTwo) { expect_boundary<Euler>(-2.0); }
TEST(Stability, HeunBoundaryAtMinusTwo) { expect_boundary<Heun>(-2.0); }
TEST(Stability, Rk4RealBoundary) { expect_boundary<Rk4>(rk4_real_boundary); }

// On the imaginary axis (an undamped oscillator) RK4 is stable up to
// |h w| = 2 sqrt(2), where |R(i y)| = 1; forward Euler is unstable for every h.
template <template <class> class Method>
double amplitude_after(double hw) {
  constexpr double w = 3.0;
  Method<State2> stepper;
  State2 x{1.0, 0.0};
  auto f = [](const State2& s, State2& d, double) {
    d[0] = w * s[1];
    d[1] = -w * s[0];
  };
  cadmus::solve::integrate_const(stepper, f, x, 0.0, hw / w, steps);
  return std::hypot(x[0], x[1]);
}

TEST(Stability, Rk4ImaginaryBoundary) {
  const double boundary = 2.0 * std::sqrt(2.0);
  EXPECT_LT(amplitude_after<Rk4>(0.99 * boundary), 1.0);
  EXPECT_GT(amplitude_after<Rk4>(1.01 * boundary), 1e3);
}

TEST(Stability, EulerGrowsOnAnUndampedOscillator) {
  EXPECT_GT(amplitude_after<Euler>(0.05), 1.0);  // |1 + i 0.05|^4000 = e^5
}

}  // namespace
