// A step must not touch the heap: the real-time loop cannot afford it. This
// binary replaces global operator new to count every allocation, then steps
// runtime-size states (the case that could allocate) and the CCDE block.
#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "cadmus/solve/difference_equation.hpp"
#include "cadmus/solve/discretise.hpp"
#include "cadmus/solve/steppers.hpp"

namespace {
using cadmus::test::allocations;
}

namespace {

using State = std::vector<double>;

void spring_damper(const State& x, State& d, double t) {
  d[0] = x[1];
  d[1] = -9.0 * x[0] - 0.2 * x[1] + (t > 0.5 ? 1.0 : 0.0);
}

template <class Method>
long allocations_in_steps() {
  State x{1.0, 0.0};
  Method stepper(x);  // sized here, outside the loop
  const long before = allocations.load();
  for (int k = 0; k < 200; ++k) stepper.do_step(spring_damper, x, k * 1e-3, 1e-3);
  cadmus::solve::advance_period(stepper, spring_damper, x, 0.2, 1e-3, 10);
  return allocations.load() - before;
}

TEST(NoAllocation, CounterSeesAnAllocation) {
  const long before = allocations.load();
  auto* p = new std::vector<double>(8);
  delete p;
  EXPECT_GE(allocations.load() - before, 2) << "the counting operator new is not in use";
}

TEST(NoAllocation, EulerStepsDoNotAllocate) {
  EXPECT_EQ(allocations_in_steps<cadmus::solve::Euler<State>>(), 0);
}
TEST(NoAllocation, HeunStepsDoNotAllocate) {
  EXPECT_EQ(allocations_in_steps<cadmus::solve::Heun<State>>(), 0);
}
TEST(NoAllocation, Rk4StepsDoNotAllocate) {
  EXPECT_EQ(allocations_in_steps<cadmus::solve::Rk4<State>>(), 0);
}
TEST(NoAllocation, Abm4StepsIncludingStartUpAndRestartDoNotAllocate) {
  using Abm4 = cadmus::solve::Abm4<State>;
  EXPECT_EQ(allocations_in_steps<Abm4>(), 0);
  State x{1.0, 0.0};
  Abm4 stepper(x);
  const long before = allocations.load();
  for (int k = 0; k < 20; ++k) {
    if (k == 10) stepper.restart();
    stepper.do_step(spring_damper, x, k * 1e-3, 1e-3);
  }
  EXPECT_EQ(allocations.load() - before, 0);
}

TEST(NoAllocation, DifferenceEquationStepsDoNotAllocate) {
  const auto g = cadmus::solve::TransferFunction::continuous({1.0, 2.0}, {1.0, 0.5, 4.0, 1.0});
  cadmus::solve::DifferenceEquation ccde(cadmus::solve::zoh(g, 0.01));
  cadmus::solve::DifferenceEquation filter(cadmus::solve::tustin(g, 0.01));
  const long before = allocations.load();
  for (int k = 0; k < 1000; ++k) {
    ccde.advance(1.0);
    filter.step(1.0);
  }
  ccde.reset();
  EXPECT_EQ(allocations.load() - before, 0);
}

}  // namespace
