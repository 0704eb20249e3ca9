// Static friction laws: Coulomb (eqs. 3.24-3.25), viscous with exponent (eq. 3.26)
// and stiction at rest (eq. 3.27), each checked by its sign, ratio or a simulation.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "cadmus/model/friction/coulomb.hpp"
#include "cadmus/model/friction/stiction.hpp"
#include "cadmus/model/friction/viscous.hpp"
#include "cadmus/solve/steppers.hpp"

namespace {

using cadmus::model::CoulombFriction;
using cadmus::model::Stiction;
using cadmus::model::ViscousFriction;

// CNC guideways (thesis chapter 6, Table 6.1): 200 N dry friction on every axis.
constexpr double guideway_friction_n = 200.0;
constexpr double x_table_mass_kg = 130.0;

TEST(CoulombFriction, OpposesTheMotionWithConstantMagnitude) {
  const CoulombFriction f(guideway_friction_n);
  EXPECT_EQ(f.force_n(0.1), 200.0);
  EXPECT_EQ(f.force_n(1e-9), 200.0);  // no speed dependence at all
  EXPECT_EQ(f.force_n(-0.1), -200.0);
  EXPECT_EQ(f.force_n(0.0), 0.0);  // at rest stiction decides, not this law
}

TEST(CoulombFriction, LevelIsCoefficientTimesNormalLoad) {
  // The x table resting on its guideways: N = m g.
  const double normal_n = x_table_mass_kg * 9.81;
  const auto f = CoulombFriction::from_coefficient(0.15, normal_n);
  EXPECT_DOUBLE_EQ(f.friction_force_n(), 0.15 * normal_n);
  EXPECT_DOUBLE_EQ(f.force_n(-0.2), -0.15 * normal_n);
}

// A table pushed off at 0.1 m/s with no drive slows at F_f / m and stops after
// m v0 / F_f = 65 ms. The rate is constant while sliding, so forward Euler is exact
// up to rounding: a wrong sign would speed the table up instead.
TEST(CoulombFriction, SlidingTableDeceleratesAtFrictionOverMass) {
  const CoulombFriction f(guideway_friction_n);
  const auto rhs = [&](const std::array<double, 2>& s, std::array<double, 2>& d, double) {
    d[0] = s[1];
    d[1] = -f.force_n(s[1]) / x_table_mass_kg;
  };
  std::array<double, 2> s{0.0, 0.1};
  cadmus::solve::Euler<std::array<double, 2>> euler;
  const double h = 1e-4;
  for (int k = 0; k < 500; ++k) euler.do_step(rhs, s, k * h, h);  // 50 ms, still sliding
  const double t = 500 * h;
  EXPECT_NEAR(s[1], 0.1 - guideway_friction_n / x_table_mass_kg * t, 1e-12);
  EXPECT_GT(s[1], 0.0);
}

TEST(ViscousFriction, LinearByDefaultAndOdd) {
  const ViscousFriction f(0.008);  // the spindle's b_eq, N m s/rad (thesis chapter 5)
  EXPECT_DOUBLE_EQ(f.force_n(100.0), 0.8);
  EXPECT_DOUBLE_EQ(f.force_n(-100.0), -0.8);
  EXPECT_EQ(f.force_n(0.0), 0.0);
}

// Doubling the speed multiplies the force by 2^delta: the signature of the exponent.
TEST(ViscousFriction, DoublingTheSpeedScalesTheForceByTwoToTheExponent) {
  for (const double delta : {2.0 / 3.0, 1.0, 1.5}) {
    const ViscousFriction f(0.0005, delta);
    for (const double w : {0.3, 20.0, -209.44}) {
      EXPECT_NEAR(f.force_n(2 * w) / f.force_n(w), std::pow(2.0, delta), 1e-14) << delta;
    }
  }
}

TEST(ViscousFriction, CncScrewAtRatedSpeed) {
  // 0.0005 N m s/rad with exponent 2/3 at 209.44 rad/s (Table 6.1); 209.44^(2/3) =
  // 35.267371 (Python), so the drag is about 17.6 mN m, small beside T_f = 1.1 N m.
  const ViscousFriction f(0.0005, 2.0 / 3.0);
  EXPECT_NEAR(f.force_n(209.44), 0.0005 * 35.267371, 1e-9);
  EXPECT_NEAR(f.force_n(-209.44), -0.0005 * 35.267371, 1e-9);
}

// The x screw (J = 7.9941e-3 kg m^2) coasting from rated speed against b |w|^(2/3):
// J w' = -b w^(2/3) has w^(1/3) = w0^(1/3) - b t / (3 J), a law a linear or a wrong
// exponent cannot follow. RK4 on this smooth, slow decay (rate b w^(-1/3) / J < 0.05/s,
// so h lambda < 1e-3 for h = 0.01 s) has a global error far below the 1e-9 relative
// allowed, which is set by rounding over 10^4 steps.
TEST(ViscousFriction, CoastingScrewFollowsTheCubeRootLaw) {
  const double inertia = 7.9941e-3;
  const double b = 0.0005;
  const ViscousFriction f(b, 2.0 / 3.0);
  const auto rhs = [&](const std::array<double, 1>& w, std::array<double, 1>& d, double) {
    d[0] = -f.force_n(w[0]) / inertia;
  };
  std::array<double, 1> w{209.44};
  cadmus::solve::Rk4<std::array<double, 1>> rk4;
  const double h = 0.01;
  const int steps = 10000;  // 100 s
  for (int k = 0; k < steps; ++k) rk4.do_step(rhs, w, k * h, h);
  const double root = std::cbrt(209.44) - b * (steps * h) / (3 * inertia);
  EXPECT_NEAR(w[0], root * root * root, 1e-9 * w[0]);
}

TEST(Stiction, HoldsBelowTheBreakAwayForceAndCapsAbove) {
  const Stiction s(250.0);
  EXPECT_TRUE(s.holds(249.0));
  EXPECT_EQ(s.force_n(249.0), 249.0);  // all of it: net force exactly zero
  EXPECT_EQ(s.force_n(-120.5), -120.5);
  EXPECT_FALSE(s.holds(250.0));  // at the threshold the body breaks loose
  EXPECT_EQ(s.force_n(250.0), 250.0);
  EXPECT_EQ(s.force_n(400.0), 250.0);
  EXPECT_EQ(s.force_n(-400.0), -250.0);  // the sign of F_tot the thesis drops
}

}  // namespace
