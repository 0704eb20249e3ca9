// The friction models run inside the step, which must not touch the heap. This binary
// counts every global operator new around steps of each model; only construction may
// allocate (the bristle array, a std::function's target).
#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"

#include <array>
#include <atomic>
#include <cstdlib>
#include <functional>
#include <new>
#include <vector>

#include "cadmus/model/friction/friction.hpp"
#include "cadmus/solve/steppers.hpp"

namespace {
using cadmus::test::allocations;
}

namespace {

using namespace cadmus::model;
using State = std::array<double, 3>;  // position m, velocity m/s, friction state

// Steps a 130 kg table pushed by a swinging force (up to 1500 N, enough to slide), with
// `friction(s, applied)` giving the friction force and `rate(s)` the friction state's derivative;
// returns the allocations.
template <class Force, class Rate, class BetweenSteps>
long allocations_while_stepping(Force&& friction, Rate&& rate, BetweenSteps&& between) {
  const auto applied = [](double t) { return 1500.0 * std::sin(200.0 * t); };
  const auto rhs = [&](const State& s, State& d, double t) {
    d[0] = s[1];
    d[1] = (applied(t) - friction(s, applied(t))) / 130.0;
    d[2] = rate(s);
  };
  cadmus::solve::Rk4<State> rk4;
  State s{0.0, 0.0, 0.0};
  const long before = allocations.load();
  for (int k = 0; k < 2000; ++k) {
    between(s, applied(k * 1e-5));
    rk4.do_step(rhs, s, k * 1e-5, 1e-5);
  }
  return allocations.load() - before;
}

constexpr auto no_state = [](const State&) { return 0.0; };
constexpr auto nothing_between = [](State&, double) {};

TEST(FrictionNoAllocation, CounterSeesAnAllocation) {
  const long before = allocations.load();
  std::vector<double>* volatile p = new std::vector<double>(8);  // volatile: not optimised out
  delete p;
  EXPECT_GE(allocations.load() - before, 1) << "the counting operator new is not in use";
}

TEST(FrictionNoAllocation, StaticLawsAndCombined) {
  const CoulombFriction coulomb(200.0);
  const ViscousFriction viscous(0.0005, 2.0 / 3.0);
  const CombinedFriction combined({.coulomb_force_n = 200.0,
                                   .stiction_force_n = 250.0,
                                   .viscous_coefficient = 5.0,
                                   .viscous_exponent = 2.0 / 3.0,
                                   .zero_band_m_s = 1e-4});
  const auto force = [&](const State& s, double applied) {
    return coulomb.force_n(s[1]) + viscous.force_n(s[1]) + combined.evaluate(s[1], applied).force_n;
  };
  const auto hold = [&](State& s, double applied) { combined.hold_if_stuck(s[1], applied); };
  EXPECT_EQ(allocations_while_stepping(force, no_state, hold), 0);
}

TEST(FrictionNoAllocation, Dahl) {
  const DahlFriction dahl(2e6, 200.0, 0.5);
  EXPECT_EQ(
      allocations_while_stepping(
          [](const State& s, double) { return s[2]; },
          [&](const State& s) { return dahl.force_rate_n_per_s(s[2], s[1]); }, nothing_between),
      0);
}

TEST(FrictionNoAllocation, BristleUpdatesAndForces) {
  BristleFriction bristles(100, 6e5, 1e-5, 42);
  EXPECT_EQ(
      allocations_while_stepping([&](const State& s, double) { return bristles.force_n(s[0]); },
                                 no_state, [&](State& s, double) { bristles.update(s[0]); }),
      0);
  EXPECT_GT(bristles.break_count(), 0u);  // the re-bonding path ran too
}

TEST(FrictionNoAllocation, ResetIntegratorWithStdFunctionStiffness) {
  const ResetIntegratorFriction reset(std::function<double(double)>([](double v) {
                                        return 2e7 * (1.0 + 0.2 * std::exp(-v * v * 1e4));
                                      }),
                                      1e5, 0.25, 1e-5);
  EXPECT_EQ(allocations_while_stepping(
                [&](const State& s, double) { return reset.force_n(s[2], s[1]); },
                [&](const State& s) { return reset.deflection_rate_m_s(s[2], s[1]); },
                [&](State& s, double) { s[2] = reset.clamp_deflection_m(s[2]); }),
            0);
}

TEST(FrictionNoAllocation, LuGre) {
  const LuGreFriction lugre({.stiffness_n_per_m = 1e7,
                             .damping_n_s_per_m = 3e4,
                             .viscous_n_s_per_m = 40.0,
                             .coulomb_force_n = 200.0,
                             .stiction_force_n = 250.0,
                             .stribeck_velocity_m_s = 0.01,
                             .damping_velocity_m_s = 0.1});
  EXPECT_EQ(
      allocations_while_stepping(
          [&](const State& s, double) { return lugre.force_n(s[2], s[1]); },
          [&](const State& s) { return lugre.deflection_rate_m_s(s[2], s[1]); }, nothing_between),
      0);
}

}  // namespace
