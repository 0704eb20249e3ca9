// ABM4's start-up and restart: it cannot start itself, so its first three
// steps (and the three after restart() or a change of h) must be exactly RK4.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "cadmus/solve/steppers.hpp"

namespace {

using cadmus::solve::Abm4;
using cadmus::solve::Rk4;
using State = std::array<double, 2>;

// A damped oscillator: nothing special, just not trivially linear in t.
void oscillator(const State& x, State& d, double) {
  d[0] = x[1];
  d[1] = -4.0 * x[0] - 0.3 * x[1];
}

TEST(Abm4, FirstThreeStepsAreRk4BitForBit) {
  Abm4<State> abm;
  Rk4<State> rk4;
  State a{1.0, 0.5}, r = a;
  const double h = 0.05;
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(abm.starting());
    abm.do_step(oscillator, a, k * h, h);
    rk4.do_step(oscillator, r, k * h, h);
    EXPECT_EQ(a, r) << "step " << k;
  }
  EXPECT_FALSE(abm.starting());
  abm.do_step(oscillator, a, 3 * h, h);
  rk4.do_step(oscillator, r, 3 * h, h);
  EXPECT_NE(a, r) << "the fourth step must be a true Adams step";
  EXPECT_NEAR(a[0], r[0], 1e-5) << "but close to RK4's (both are fourth order)";
}

TEST(Abm4, RestartRunsThreeRk4StepsAgain) {
  Abm4<State> abm;
  State a{1.0, 0.0};
  const double h = 0.05;
  int k = 0;
  for (; k < 10; ++k) abm.do_step(oscillator, a, k * h, h);
  abm.restart();
  Rk4<State> rk4;
  State r = a;
  for (int j = 0; j < 3; ++j, ++k) {
    EXPECT_TRUE(abm.starting());
    abm.do_step(oscillator, a, k * h, h);
    rk4.do_step(oscillator, r, k * h, h);
    EXPECT_EQ(a, r) << "restart step " << j;
  }
  EXPECT_FALSE(abm.starting());
}

TEST(Abm4, ChangeOfStepRestartsByItself) {
  Abm4<State> abm;
  State a{1.0, 0.0};
  for (int k = 0; k < 10; ++k) abm.do_step(oscillator, a, k * 0.05, 0.05);
  EXPECT_FALSE(abm.starting());
  Rk4<State> rk4;
  State r = a;
  abm.do_step(oscillator, a, 0.5, 0.025);
  rk4.do_step(oscillator, r, 0.5, 0.025);
  EXPECT_EQ(a, r);
  EXPECT_TRUE(abm.starting());
}

// x' = u with u switched from 0 to 1 between steps at t = 1. Slopes from
// before the switch poison the Adams formula; a restart at the switch gives
// RK4, which is exact for a constant slope.
TEST(Abm4, RestartAfterADiscontinuityRemovesItsError) {
  using S1 = std::array<double, 1>;
  const double h = 0.01;
  auto run = [&](bool restart_at_switch) {
    double u = 0.0;
    auto f = [&u](const S1&, S1& d, double) { d[0] = u; };
    Abm4<S1> abm;
    S1 x{0.0};
    for (int k = 0; k < 200; ++k) {
      if (k == 100) {
        u = 1.0;
        if (restart_at_switch) abm.restart();
      }
      abm.do_step(f, x, k * h, h);
    }
    return x[0];  // exact: 1.0
  };
  const double with_restart = std::abs(run(true) - 1.0);
  const double without = std::abs(run(false) - 1.0);
  EXPECT_LT(with_restart, 1e-12);
  // The stale slopes cost (59 - 37 + 9)/24 h on the predictor, about h/3 on the result.
  EXPECT_GT(without, 0.1 * h);
}

}  // namespace
