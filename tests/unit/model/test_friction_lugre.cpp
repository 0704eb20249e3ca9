// LuGre friction (eqs. 3.36-3.42): the steady-state Stribeck curve at several speeds,
// spring-like pre-sliding for small displacements, and a table held or sliding.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "cadmus/model/friction/lugre.hpp"
#include "cadmus/solve/steppers.hpp"

namespace {

using cadmus::model::LuGreFriction;

// CNC-like guideway: Coulomb 200 N, stiction 250 N, pre-sliding range g / sigma0 of
// 20-25 um, bristle damping 3e4 N s/m (0.42 of critical on a 130 kg table).
constexpr double sigma0 = 1e7;   // N/m
constexpr double sigma1 = 3e4;   // N s/m
constexpr double alpha2 = 40.0;  // N s/m
constexpr double coulomb_n = 200.0;
constexpr double stiction_n = 250.0;
constexpr double v0 = 0.01;  // m/s
constexpr double vd = 0.1;   // m/s

LuGreFriction guideway() {
  return LuGreFriction({.stiffness_n_per_m = sigma0,
                        .damping_n_s_per_m = sigma1,
                        .viscous_n_s_per_m = alpha2,
                        .coulomb_force_n = coulomb_n,
                        .stiction_force_n = stiction_n,
                        .stribeck_velocity_m_s = v0,
                        .damping_velocity_m_s = vd});
}

// Eq. 3.38 written out here, independently of the model.
double g_n(double v) {
  return coulomb_n + (stiction_n - coulomb_n) * std::exp(-(v / v0) * (v / v0));
}

// At constant v, eq. 3.36 is linear in z with rate lambda = sigma0 |v| / g(v) and the
// fixed point z = g sgn(v) / sigma0. RK4 keeps a fixed point exactly (the slope is zero
// there), so from z = 0 the error is the transient, |R(-h lambda)|^n ~ exp(-40) after
// n = 800 steps of h lambda = 0.05, plus rounding, some n eps |F| = 2e-11 N. 1e-9 N allowed.
TEST(LuGreFriction, SteadyStateForceIsTheStribeckCurvePlusViscous) {
  const auto f = guideway();
  for (const double v : {1e-3, 5e-3, 1e-2, 2e-2, 0.1, -1e-3, -5e-3, -1e-2, -2e-2, -0.1}) {
    const double lambda = sigma0 * std::abs(v) / g_n(v);
    const double h = 0.05 / lambda;
    const auto rhs = [&](const std::array<double, 1>& z, std::array<double, 1>& d, double) {
      d[0] = f.deflection_rate_m_s(z[0], v);
    };
    cadmus::solve::Rk4<std::array<double, 1>> rk4;
    std::array<double, 1> z{0.0};
    for (int k = 0; k < 800; ++k) rk4.do_step(rhs, z, k * h, h);
    const double expected = std::copysign(g_n(v), v) + alpha2 * v;
    EXPECT_NEAR(f.force_n(z[0], v), expected, 1e-9) << v;
    EXPECT_NEAR(f.steady_state_force_n(v), expected, 1e-12) << v;
  }
  // The Stribeck effect itself: slower sliding, more friction (below v0 nearly F_s).
  EXPECT_GT(f.steady_state_force_n(1e-3) - alpha2 * 1e-3, 249.0);
  EXPECT_LT(f.steady_state_force_n(0.1) - alpha2 * 0.1, 200.0 + 1e-9);
}

// Moving x = A sin(w t) from rest with A far below the pre-sliding range, the model
// is the spring and damper of eq. 3.41, F = sigma0 x + (sigma1 + alpha2) v (the thesis
// prints sigma2 for alpha2). The deviation comes from dz/dx = 1 - c |z| (c = sigma0 / g
// ~ sigma0 / F_s at these speeds): over the 4 A of path in one cycle |z - x| <= 4 c A^2,
// with a little margin 5 c A^2; the damping term adds sigma1 c |v| |z| <= sigma1 w c A^2.
// For c A = 0.002 that is 1 % of the force amplitude sigma0 A; a Coulomb law would give
// +-200 N here instead of +-0.5 N, and the force returns with the displacement.
TEST(LuGreFriction, SmallDisplacementFromRestIsSpringLike) {
  const auto f = guideway();
  const double c = sigma0 / stiction_n;
  const double amplitude = 0.002 / c;  // 50 nm
  const double w = 2 * std::numbers::pi;
  const auto velocity = [&](double t) { return amplitude * w * std::cos(w * t); };
  const auto rhs = [&](const std::array<double, 1>& z, std::array<double, 1>& d, double t) {
    d[0] = f.deflection_rate_m_s(z[0], velocity(t));
  };
  cadmus::solve::Rk4<std::array<double, 1>> rk4;
  std::array<double, 1> z{0.0};
  const double h = 1e-4;  // smooth and slow: RK4's error is negligible beside the bound
  const double bound_n = c * amplitude * amplitude * (5 * sigma0 + sigma1 * w);
  double worst_n = 0.0;
  double force_at_peak_n = 0.0;
  for (int k = 0; k < 10000; ++k) {  // one period
    const double t = (k + 1) * h;
    rk4.do_step(rhs, z, k * h, h);
    const double x = amplitude * std::sin(w * t);
    const double v = velocity(t);
    const double force = f.force_n(z[0], v);
    worst_n = std::max(worst_n, std::abs(force - (sigma0 * x + (sigma1 + alpha2) * v)));
    if (k + 1 == 2500) force_at_peak_n = force;  // x = A, v = 0
  }
  EXPECT_LT(worst_n, bound_n);
  EXPECT_NEAR(force_at_peak_n, sigma0 * amplitude, bound_n);
  EXPECT_NEAR(f.force_n(z[0], velocity(1.0)), (sigma1 + alpha2) * velocity(1.0), bound_n);
}

// A 130 kg table, state (x, v, z), integrated together with RK4.
std::array<double, 3> table_after(double applied_n, int steps, double h) {
  const auto f = guideway();
  const auto rhs = [&](const std::array<double, 3>& s, std::array<double, 3>& d, double) {
    d[0] = s[1];
    d[1] = (applied_n - f.force_n(s[2], s[1])) / 130.0;
    d[2] = f.deflection_rate_m_s(s[2], s[1]);
  };
  cadmus::solve::Rk4<std::array<double, 3>> rk4;
  std::array<double, 3> s{0.0, 0.0, 0.0};
  for (int k = 0; k < steps; ++k) rk4.do_step(rhs, s, k * h, h);
  return s;
}

// Half the Coulomb force cannot make the table slide (no steady speed has
// g(v) + alpha2 v = 100 N): it settles after the damped transient (rate 115/s, gone
// after 0.3 s) with the bristles carrying the whole force, sigma0 z = F, and has moved
// only within the pre-sliding range. RK4 keeps the equilibrium exactly: 1e-9 relative.
TEST(LuGreFriction, TableUnderHalfTheCoulombForceStaysInPreSliding) {
  const auto s = table_after(100.0, 30000, 1e-5);
  EXPECT_NEAR(sigma0 * s[2], 100.0, 1e-7);
  EXPECT_NEAR(s[1], 0.0, 1e-12);
  EXPECT_GT(s[0], 0.0);
  EXPECT_LT(s[0], stiction_n / sigma0);
}

// Beyond the stiction force it breaks away: after 0.1 s it has slid far beyond the
// pre-sliding range, at about (300 - 200) / 130 m/s^2 less viscous and Stribeck losses.
TEST(LuGreFriction, TableAboveTheStictionForceBreaksAway) {
  const auto s = table_after(300.0, 10000, 1e-5);
  EXPECT_GT(s[0], 100 * stiction_n / sigma0);
  EXPECT_GT(s[1], 0.0);
  EXPECT_LT(s[1], (300.0 - coulomb_n) / 130.0 * 0.1);
  EXPECT_GT(s[1], (300.0 - stiction_n - alpha2 * 0.1) / 130.0 * 0.1);
}

}  // namespace
