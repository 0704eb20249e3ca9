// The combined law of eq. 3.28 with Karnopp's zero-velocity band, driven the way a
// plant uses it: hold_if_stuck in the pre-solve, evaluate + body_rates in the RK4
// derivative. The x table of the CNC (130 kg, 200 N dry friction, thesis chapter 6).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>

#include "cadmus/model/friction/combined.hpp"
#include "cadmus/solve/steppers.hpp"

namespace {

using cadmus::model::body_rates;
using cadmus::model::CombinedFriction;
using State = std::array<double, 2>;  // position m, velocity m/s

constexpr double mass_kg = 130.0;
constexpr double coulomb_n = 200.0;
constexpr double stiction_n = 250.0;  // not in Table 6.1: 25 % above the dry level
constexpr double h = 1e-4;            // s
// The band must be wider than one step can carry the velocity, or a stopping body
// jumps across it and chatters: 2 eps > h (|F_applied| + F_s) / m = 3.9e-4 m/s here.
constexpr double eps = 5e-4;  // m/s

CombinedFriction table_friction(double band_m_s = eps) {
  return CombinedFriction({.coulomb_force_n = coulomb_n,
                           .stiction_force_n = stiction_n,
                           .viscous_coefficient = 0.0,  // the guideways have only dry friction
                           .viscous_exponent = 1.0,
                           .zero_band_m_s = band_m_s});
}

// The plant pattern of docs/models/friction.md. observer(k, state) sees the state after
// every step k; stuck_steps counts the steps the pre-solve found the table stuck.
struct Table {
  CombinedFriction friction = table_friction();
  std::function<double(double)> applied_force_n;  // drive force at time t
  bool use_karnopp_hold = true;

  template <class Observer>
  std::int64_t run(State& s, std::int64_t steps, Observer&& observer) {
    const auto rhs = [&](const State& x, State& dxdt, double t) {
      const double applied = applied_force_n(t);
      const auto r = body_rates(friction.evaluate(x[1], applied), x[1], applied, mass_kg);
      dxdt[0] = r.position_rate_m_s;
      dxdt[1] = r.acceleration_m_s2;
    };
    cadmus::solve::Rk4<State> rk4;
    std::int64_t stuck_steps = 0;
    for (std::int64_t k = 0; k < steps; ++k) {
      const double t = static_cast<double>(k) * h;
      if (use_karnopp_hold && friction.hold_if_stuck(s[1], applied_force_n(t)).stuck) {
        ++stuck_steps;
      }
      rk4.do_step(rhs, s, t, h);
      observer(k, s);
    }
    return stuck_steps;
  }
};

TEST(CombinedFriction, DecidesStickOrSlipFromVelocityAndAppliedForce) {
  const auto f = table_friction();
  const auto held = f.evaluate(0.0, 180.0);
  EXPECT_TRUE(held.stuck);
  EXPECT_EQ(held.force_n, 180.0);                     // exactly the applied force
  EXPECT_TRUE(f.evaluate(-0.5 * eps, -249.0).stuck);  // inside the band counts as rest
  EXPECT_EQ(f.evaluate(0.0, 300.0).force_n, 250.0);   // break-away: F_s with F's sign
  EXPECT_FALSE(f.evaluate(0.0, 300.0).stuck);
  EXPECT_EQ(f.evaluate(0.0, -300.0).force_n, -250.0);
  EXPECT_EQ(f.evaluate(1.01 * eps, 100.0).force_n, 200.0);  // sliding: Coulomb
  EXPECT_EQ(f.evaluate(-0.2, 100.0).force_n, -200.0);
  EXPECT_FALSE(f.evaluate(-0.2, 100.0).stuck);
}

TEST(CombinedFriction, SlidingAddsViscousToCoulomb) {
  // The x screw as a rotary body: T_f = 1.1 N m, b = 0.0005 N m s/rad, exponent 2/3.
  const CombinedFriction f({.coulomb_force_n = 1.1,
                            .stiction_force_n = 1.3,
                            .viscous_coefficient = 0.0005,
                            .viscous_exponent = 2.0 / 3.0,
                            .zero_band_m_s = 1e-3});
  EXPECT_NEAR(f.evaluate(-209.44, 0.0).force_n, -(1.1 + 0.0005 * 35.267371), 1e-9);
}

TEST(CombinedFriction, HoldsTheTableUnderAForceJustBelowBreakAway) {
  Table table;
  table.applied_force_n = [](double) { return 249.0; };
  State s{0.0, 0.0};
  bool moved = false;
  const auto stuck = table.run(
      s, 10000, [&](std::int64_t, const State& x) { moved = moved || x[0] != 0.0 || x[1] != 0.0; });
  EXPECT_FALSE(moved);
  EXPECT_EQ(stuck, 10000);
}

// Just above F_s the table breaks loose. While |v| <= eps the friction is F_s (eq. 3.28's
// second line), after that F_f, so v(t) = eps + (F - F_f)/m (t - t_band) with
// t_band = eps m / (F - F_s). The acceleration is constant on each side of the band
// edge, which RK4 follows exactly; only the one step that straddles the edge mixes the
// two, which bounds the error by h (a_slide - a_band).
TEST(CombinedFriction, ReleasesTheTableUnderAForceJustAboveBreakAway) {
  for (const double force_n : {251.0, -251.0}) {
    Table table;
    table.applied_force_n = [force_n](double) { return force_n; };
    State s{0.0, 0.0};
    table.run(s, 10000, [](std::int64_t, const State&) {});
    const double a_band = (std::abs(force_n) - stiction_n) / mass_kg;
    const double a_slide = (std::abs(force_n) - coulomb_n) / mass_kg;
    const double t_band = eps / a_band;
    const double expected = std::copysign(eps + a_slide * (1.0 - t_band), force_n);
    EXPECT_NEAR(s[1], expected, h * (a_slide - a_band)) << force_n;
    EXPECT_GT(s[0] * force_n, 0.0);  // moved the way it was pushed
  }
}

// Between 110 and 190 N: below F_f, so a sliding table slows down, and below F_s, so a
// stopped one sticks.
double drive_below_friction(double t) { return 150.0 + 40.0 * std::sin(2 * std::numbers::pi * t); }

// A table coasting at 5 cm/s against a drive force that varies but stays below F_f
// (so it slows down) and below F_s (so it sticks once stopped). After the pre-solve
// first finds it stuck, velocity and position must never change again: exactly.
TEST(CombinedFriction, StuckTableStaysExactlyAtRestFor100000Steps) {
  Table table;
  table.applied_force_n = drive_below_friction;
  State s{0.0, 0.05};
  std::int64_t first_stuck = -1;
  double rest_position_m = 0.0;
  std::int64_t disturbed = 0;
  const std::int64_t steps = 100000;
  const auto stuck = table.run(s, steps, [&](std::int64_t k, const State& x) {
    if (first_stuck < 0 && x[1] == 0.0) {
      first_stuck = k;
      rest_position_m = x[0];
    } else if (first_stuck >= 0 && (x[1] != 0.0 || x[0] != rest_position_m)) {
      ++disturbed;
    }
  });
  ASSERT_GE(first_stuck, 0) << "the table never stopped";
  // It slows at (F_f - F)/m >= 10/130 m/s^2, so it stops within 0.65 s = 6500 steps.
  EXPECT_LT(first_stuck, 6500);
  EXPECT_GT(rest_position_m, 0.0);
  EXPECT_EQ(disturbed, 0);
  EXPECT_EQ(s[1], 0.0);
  EXPECT_GE(stuck, steps - 6500);
}

// The same run without the band (eps = 0, eq. 3.28 read literally) and without the
// hold: the velocity never lands on exactly zero, so the table is never found at rest;
// RK4's stages straddle v = 0 and the table creeps on at a fraction of a mm/s, long
// after it should have stopped. This is what the band and the hold are for.
TEST(CombinedFriction, WithoutTheBandTheStoppedTableCreeps) {
  Table table;
  table.friction = table_friction(0.0);
  table.use_karnopp_hold = false;
  table.applied_force_n = drive_below_friction;
  State s{0.0, 0.05};
  std::int64_t exactly_zero = 0;
  std::int64_t moved = 0;
  double previous_x = 0.0;
  double x_after_1s = 0.0;
  table.run(s, 100000, [&](std::int64_t k, const State& x) {
    if (k == 10000) x_after_1s = x[0];
    if (k > 10000) {  // long after it stopped with the band (first test: < 6500 steps)
      exactly_zero += x[1] == 0.0 ? 1 : 0;
      moved += x[0] != previous_x ? 1 : 0;
    }
    previous_x = x[0];
  });
  EXPECT_EQ(exactly_zero, 0);
  EXPECT_GT(moved, 89000);
  EXPECT_GT(s[0] - x_after_1s, 1e-4);  // 0.1 mm of creep in 9 s, at least
  // The chatter itself stays within one step's worth of velocity change.
  EXPECT_LT(std::abs(s[1]), h * (190.0 + coulomb_n) / mass_kg);
}

}  // namespace
