// Haessig-Friedland reset integrator (eqs. 3.33-3.35): the strain z follows the
// motion up to +-z0 and stays there; the force steps from the stiction level
// (1 + a) sigma0 z0 down to the sliding level sigma0(v) z0 at rupture.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>

#include "cadmus/model/friction/reset_integrator.hpp"
#include "cadmus/solve/steppers.hpp"

namespace {

using cadmus::model::ResetIntegratorFriction;

// Chosen so that the sliding level sigma0 z0 is the CNC guideway's 200 N and the
// break-away level (1 + a) sigma0 z0 is 250 N.
constexpr double coulomb_n = 200.0;
constexpr double stiction_n = 250.0;
constexpr double z0 = 1e-5;                // m
constexpr double sigma0 = coulomb_n / z0;  // 2e7 N/m
constexpr double gain = stiction_n / coulomb_n - 1.0;
constexpr double sigma1 = 1e5;  // N s/m: 0.88 of critical damping on a 130 kg table

// Driven at constant velocity v, forward Euler integrates dz/dt = v exactly (the rate is
// constant until saturation), so z after k steps is k v h until it reaches z0.
TEST(ResetIntegratorFriction, StrainSaturatesAtZ0AndForceDropsToTheSlidingLevel) {
  const ResetIntegratorFriction f(sigma0, sigma1, gain, z0);
  const double v = 1e-4;  // m/s, slow, so the damping term sigma1 v is 10 N
  const double h = 1e-4;  // z grows 1e-8 m per step: 1000 steps to z0
  const auto rhs = [&](const std::array<double, 1>& z, std::array<double, 1>& d, double) {
    d[0] = f.deflection_rate_m_s(z[0], v);
  };
  cadmus::solve::Euler<std::array<double, 1>> euler;
  std::array<double, 1> z{0.0};
  double peak_n = 0.0;
  for (int k = 0; k < 3000; ++k) {
    euler.do_step(rhs, z, k * h, h);
    EXPECT_LE(z[0], z0 + v * h);  // at most one step past the limit
    peak_n = std::max(peak_n, f.force_n(z[0], v));
  }
  // Sticking just below z0: (1 + a) sigma0 z + sigma1 v, the stiction level plus damping.
  EXPECT_NEAR(peak_n, stiction_n + sigma1 * v, (1.0 + gain) * sigma0 * v * h);
  z[0] = f.clamp_deflection_m(z[0]);
  EXPECT_EQ(z[0], z0);
  EXPECT_EQ(f.deflection_rate_m_s(z0, v), 0.0);  // saturated: no more strain, no damping
  EXPECT_DOUBLE_EQ(f.force_n(z0, v), coulomb_n);
}

TEST(ResetIntegratorFriction, ReversalLeavesSaturationAndSaturatesAtMinusZ0) {
  const ResetIntegratorFriction f(sigma0, sigma1, gain, z0);
  const double v = -1e-4;
  EXPECT_EQ(f.deflection_rate_m_s(z0, v), v);  // moving back: the strain unwinds at once
  // Back inside the band the stiction gain and the damping return.
  EXPECT_DOUBLE_EQ(f.force_n(0.5 * z0, v), (1.0 + gain) * sigma0 * 0.5 * z0 + sigma1 * v);
  EXPECT_EQ(f.deflection_rate_m_s(-z0, v), 0.0);
  EXPECT_DOUBLE_EQ(f.force_n(-z0, v), -coulomb_n);
  EXPECT_EQ(f.clamp_deflection_m(-1.3 * z0), -z0);
  EXPECT_EQ(f.clamp_deflection_m(0.3 * z0), 0.3 * z0);
}

// sigma0(v) as a function of speed: a Stribeck curve falling from 240 N to 200 N
// sliding level, once as a lambda (template parameter), once as a std::function.
TEST(ResetIntegratorFriction, VelocityDependentStiffnessSetsTheSlidingLevel) {
  const auto stribeck = [](double v) noexcept {
    const double r = v / 0.01;
    return (coulomb_n + 40.0 * std::exp(-r * r)) / z0;
  };
  const ResetIntegratorFriction lambda_model(stribeck, sigma1, gain, z0);
  const ResetIntegratorFriction function_model(std::function<double(double)>(stribeck), sigma1,
                                               gain, z0);
  for (const double v : {1e-4, 0.01, 0.1}) {
    const double level = stribeck(v) * z0;
    EXPECT_DOUBLE_EQ(lambda_model.force_n(z0, v), level) << v;
    EXPECT_DOUBLE_EQ(function_model.force_n(-z0, -v), -stribeck(-v) * z0) << v;
  }
  EXPECT_NEAR(lambda_model.force_n(z0, 1e-4), 240.0, 0.005);  // 40 (1 - e^-1e-4) = 4 mN low
  EXPECT_NEAR(lambda_model.force_n(z0, 0.1), 200.0, 1e-9);
}

// A 130 kg table on the reset integrator, state (x, v, z), the plant pattern: RK4 on all
// three, the strain clamped to +-z0 between steps.
struct Table {
  ResetIntegratorFriction<> friction{sigma0, sigma1, gain, z0};
  double applied_n = 0.0;
  std::array<double, 3> s{0.0, 0.0, 0.0};
  cadmus::solve::Rk4<std::array<double, 3>> rk4;

  void step(double t, double h) {
    const auto rhs = [&](const std::array<double, 3>& x, std::array<double, 3>& d, double) {
      d[0] = x[1];
      d[1] = (applied_n - friction.force_n(x[2], x[1])) / 130.0;
      d[2] = friction.deflection_rate_m_s(x[2], x[1]);
    };
    rk4.do_step(rhs, s, t, h);
    s[2] = friction.clamp_deflection_m(s[2]);
  }
};

// Below the break-away force the strain spring (1 + a) sigma0 holds the table at
// x = F / ((1 + a) sigma0) = 9.6 um: the damped transient (0.88 of critical, overshoot
// 0.3 %) never reaches z0 = 10 um. It decays as exp(-386 t), gone after 0.1 s; RK4 keeps
// the equilibrium exactly, so only rounding remains: 1e-9 relative allowed.
TEST(ResetIntegratorFriction, TableBelowBreakAwayIsHeldOnTheStrainSpring) {
  Table table;
  table.applied_n = 240.0;
  const double h = 1e-5;  // h w = 0.0044 for w = 438 rad/s
  double largest_strain = 0.0;
  for (int k = 0; k < 10000; ++k) {
    table.step(k * h, h);
    largest_strain = std::max(largest_strain, table.s[2]);
  }
  const double rest_m = 240.0 / ((1.0 + gain) * sigma0);
  EXPECT_LT(largest_strain, z0);
  EXPECT_NEAR(table.s[0], rest_m, 1e-9 * rest_m);
  EXPECT_NEAR(table.s[2], rest_m, 1e-9 * rest_m);  // the strain is the displacement
  EXPECT_NEAR(table.s[1], 0.0, 1e-12);
}

// Above it the strain ruptures, and from then on the friction is exactly sigma0 z0 =
// 200 N: the table accelerates at (260 - 200) / 130 m/s^2, which RK4 integrates exactly.
TEST(ResetIntegratorFriction, TableAboveBreakAwaySlidesAgainstTheSlidingLevel) {
  Table table;
  table.applied_n = 260.0;
  const double h = 1e-5;
  int ruptured_at = -1;
  double v_at_rupture = 0.0;
  const int steps = 10000;
  for (int k = 0; k < steps; ++k) {
    table.step(k * h, h);
    if (ruptured_at < 0 && table.s[2] == z0) {
      ruptured_at = k + 1;
      v_at_rupture = table.s[1];
    }
  }
  ASSERT_GE(ruptured_at, 0);
  EXPECT_LT(ruptured_at, 1000);  // within 10 ms: a fraction of the spring's period
  const double sliding_s = (steps - ruptured_at) * h;
  EXPECT_NEAR(table.s[1] - v_at_rupture, (260.0 - coulomb_n) / 130.0 * sliding_s, 1e-12);
  EXPECT_EQ(table.s[2], z0);
}

}  // namespace
