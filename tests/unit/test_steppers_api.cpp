// The stepper contract: bad step sizes are refused by name, substeps split a
// sampling period exactly, time is t0 + k h, and stages see the right times.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/solve/steppers.hpp"

namespace {

using namespace cadmus::solve;
using State = std::array<double, 2>;

void spring(const State& x, State& d, double) {
  d[0] = x[1];
  d[1] = -x[0];
}

template <class Method>
void expect_refuses(double h) {
  Method stepper;
  State x{1.0, 0.0};
  try {
    stepper.do_step(spring, x, 0.0, h);
    ADD_FAILURE() << "accepted h = " << h;
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(e.code(), cadmus::ErrorCode::invalid_argument);
    EXPECT_NE(std::string(e.what()).find("step size must be positive and finite"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(x, (State{1.0, 0.0})) << "a refused step must leave the state alone";
}

TEST(StepperContract, RefusesStepsThatAreNotPositiveAndFinite) {
  for (double h : {0.0, -1e-3, std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::infinity()}) {
    expect_refuses<Euler<State>>(h);
    expect_refuses<Heun<State>>(h);
    expect_refuses<Rk4<State>>(h);
    expect_refuses<Abm4<State>>(h);
  }
}

TEST(StepperContract, SubstepsSplitThePeriodExactly) {
  Rk4<State> a, b;
  State xa{1.0, 0.0}, xb = xa;
  advance_period(a, spring, xa, 0.2, 1e-3, 10);
  for (int i = 0; i < 10; ++i) b.do_step(spring, xb, 0.2 + i * 1e-4, 1e-4);
  EXPECT_EQ(xa, xb);
}

TEST(StepperContract, RefusesBadPeriodsAndSubstepCounts) {
  Rk4<State> s;
  State x{1.0, 0.0};
  EXPECT_THROW(advance_period(s, spring, x, 0.0, 1e-3, 0), cadmus::Error);
  EXPECT_THROW(advance_period(s, spring, x, 0.0, -1e-3, 1), cadmus::Error);
  EXPECT_THROW(advance_period(s, spring, x, 0.0, std::numeric_limits<double>::quiet_NaN(), 1),
               cadmus::Error);
}

TEST(StepperContract, TimeIsAnIntegerCountTimesH) {
  Euler<State> s;
  State x{1.0, 0.0};
  std::vector<double> seen;
  const double h = 0.1;  // not exact in binary: a summed time would drift
  integrate_const(s, spring, x, 0.0, h, 1000, [&](const State&, double t) { seen.push_back(t); });
  ASSERT_EQ(seen.size(), 1001u);
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], static_cast<double>(k) * h);
}

TEST(StepperContract, Rk4StagesSeeStartMidpointAndEnd) {
  Rk4<State> s;
  State x{0.0, 0.0};
  std::vector<double> times;
  auto f = [&](const State&, State& d, double t) {
    times.push_back(t);
    d = {0.0, 0.0};
  };
  s.do_step(f, x, 1.0, 0.5);
  EXPECT_EQ(times, (std::vector<double>{1.0, 1.25, 1.25, 1.5}));
}

TEST(StepperContract, SinglePrecisionStatesWork) {
  using F2 = std::array<float, 2>;
  Rk4<F2> s;
  F2 x{1.0f, 0.0f};
  auto f = [](const F2& v, F2& d, double) {
    d[0] = v[1];
    d[1] = -v[0];
  };
  integrate_const(s, f, x, 0.0, 0.01, 100);
  EXPECT_NEAR(x[0], std::cos(1.0), 1e-6);  // float rounding, not method error (~1e-10)
}

}  // namespace
