// Dahl's model (eqs. 3.29-3.31): the friction force is a state that rises along the
// displacement with slope sigma and saturates at the Coulomb level F_c.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "cadmus/model/friction/dahl.hpp"
#include "cadmus/solve/steppers.hpp"

namespace {

using cadmus::model::DahlFriction;
using State = std::array<double, 1>;  // the friction force F, N

// CNC guideway level F_c = 200 N; sigma = 2e6 N/m puts the pre-sliding range
// F_c / sigma at 0.1 mm.
constexpr double coulomb_n = 200.0;
constexpr double sigma_n_per_m = 2e6;

// Integrates F over `steps` RK4 steps at constant velocity, from force_n.
double force_after(const DahlFriction& dahl, double force_n, double velocity_m_s, double h,
                   int steps) {
  const auto rhs = [&](const State& f, State& dfdt, double) {
    dfdt[0] = dahl.force_rate_n_per_s(f[0], velocity_m_s);
  };
  State f{force_n};
  cadmus::solve::Rk4<State> rk4;
  for (int k = 0; k < steps; ++k) rk4.do_step(rhs, f, k * h, h);
  return f[0];
}

// With alpha = 1 and steady motion dF/dx = sigma (1 - F/F_c) gives
// F(x) = F_c (1 - exp(-sigma x / F_c)); in time the rate is lambda = sigma v / F_c = 100/s.
// RK4's per-step error on this linear equation is (h lambda)^5 / 120 of the distance to
// F_c, so after n steps the error is at most F_c n (h lambda)^5 / 120 = 3.3e-7 N for
// h lambda = 0.01 and n = 2000; 1e-6 N is allowed.
TEST(DahlFriction, SteadyMotionApproachesTheCoulombLevelBothWays) {
  const DahlFriction dahl(sigma_n_per_m, coulomb_n);
  const double v = 0.01;  // m/s
  const double h = 1e-4;
  const int steps = 2000;  // 0.2 s, 2 mm: twenty times F_c / sigma
  const double x = v * steps * h;
  const double expected = coulomb_n * (1.0 - std::exp(-sigma_n_per_m * x / coulomb_n));
  EXPECT_NEAR(force_after(dahl, 0.0, v, h, steps), expected, 1e-6);
  EXPECT_NEAR(force_after(dahl, 0.0, -v, h, steps), -expected, 1e-6);
  EXPECT_NEAR(expected, coulomb_n, 1e-6);  // e^-20 of the way left: at the Coulomb level
}

// Near the rest state F ~ sigma x: F(x)/x = sigma (1 - u/2 + ...) with u = sigma x / F_c,
// so over a displacement of 1e-3 F_c / sigma the secant slope is within sigma u of sigma.
TEST(DahlFriction, ForceDisplacementCurveStartsWithSlopeSigma) {
  const DahlFriction dahl(sigma_n_per_m, coulomb_n);
  const double v = 1e-4;
  const double h = 1e-5;
  const int steps = 100;
  const double x = v * h * steps;  // 1e-7 m
  const double u = sigma_n_per_m * x / coulomb_n;
  EXPECT_NEAR(force_after(dahl, 0.0, v, h, steps) / x, sigma_n_per_m, sigma_n_per_m * u);
  EXPECT_NEAR(dahl.slope_n_per_m(0.0, v), sigma_n_per_m, 0.0);
  EXPECT_NEAR(dahl.slope_n_per_m(0.0, -v), sigma_n_per_m, 0.0);
}

// Reversing at the Coulomb level: the base 1 - F/F_c sgn(v) becomes 2, so the force
// falls back with twice the initial stiffness: the hysteresis loop of Fig. 3.12.
TEST(DahlFriction, ReversalFromTheCoulombLevelHasSlopeTwoSigma) {
  const DahlFriction dahl(sigma_n_per_m, coulomb_n);
  EXPECT_DOUBLE_EQ(dahl.slope_n_per_m(coulomb_n, -0.01), 2 * sigma_n_per_m);
  EXPECT_DOUBLE_EQ(dahl.slope_n_per_m(coulomb_n, 0.01), 0.0);  // saturated going forward
  EXPECT_DOUBLE_EQ(dahl.force_rate_n_per_s(coulomb_n, -0.01), -0.01 * 2 * sigma_n_per_m);
}

// alpha = 1/2: the force reaches F_c in finite displacement,
// F(x) = F_c (1 - (1 - sigma x / (2 F_c))^2) for x <= 2 F_c / sigma.
// Halfway there the curve is smooth and RK4 is accurate to far below the 1e-6 N allowed.
TEST(DahlFriction, SquareRootSharpnessReachesCoulombInFiniteDisplacement) {
  const DahlFriction dahl(sigma_n_per_m, coulomb_n, 0.5);
  const double v = 0.01;
  const double h = 1e-5;
  const int steps = 1000;  // x = 1e-4 m, half of 2 F_c / sigma
  const double x = v * h * steps;
  const double w = 1.0 - sigma_n_per_m * x / (2 * coulomb_n);
  EXPECT_NEAR(force_after(dahl, 0.0, v, h, steps), coulomb_n * (1.0 - w * w), 1e-6);
}

// Beyond that point, and from a start above F_c, the base 1 - F/F_c is negative or
// hovers at zero. A plain pow() of a negative base with alpha = 1/2 is NaN; the signed
// power drives F back to F_c. Near u = 1 - F/F_c = 0 the rate k sgn(u) |u|^(1/2), with
// k = sigma v / F_c, is not Lipschitz: an explicit step settles where its stages, which
// straddle u = 0, cancel, at |u| of the order of (k h)^2 (the u for which one step of
// k h |u|^(1/2) is as large as u itself). So F may end up to F_c (k h)^2 = 0.02 N off.
TEST(DahlFriction, NonIntegerExponentSettlesAtCoulombFromAboveAndBeyond) {
  const DahlFriction dahl(sigma_n_per_m, coulomb_n, 0.5);
  const double v = 0.01;
  const double h = 1e-4;  // k h = (sigma v / F_c) h = 0.01
  const double kh = sigma_n_per_m * v / coulomb_n * h;
  const double settle_bound_n = coulomb_n * kh * kh;
  for (const double start_n : {0.0, 1.5 * coulomb_n}) {
    const double f = force_after(dahl, start_n, v, h, 1000);  // 1 cm: far past 2 F_c / sigma
    ASSERT_TRUE(std::isfinite(f)) << start_n;
    EXPECT_NEAR(f, coulomb_n, settle_bound_n) << start_n;
    EXPECT_NEAR(force_after(dahl, -start_n, -v, h, 1000), -coulomb_n, settle_bound_n);
  }
}

}  // namespace
