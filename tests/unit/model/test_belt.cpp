// Belt drive (eqs. 3.17-3.21): rigid ratios (T2/T1 = r2/r1, departure D5) and the
// elastic creep-theory belt integrated with RK4.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/transmission/belt.hpp"
#include "cadmus/solve/rk4.hpp"

namespace {

using cadmus::model::ElasticBelt;
using cadmus::model::RigidBelt;
constexpr double eps = std::numeric_limits<double>::epsilon();

TEST(RigidBelt, SpeedFallsAndTorqueRisesByTheRadiusRatio) {
  const RigidBelt belt(0.02, 0.06);
  EXPECT_DOUBLE_EQ(belt.ratio(), 3.0);
  EXPECT_DOUBLE_EQ(belt.output_speed_rad_s(30.0), 10.0);  // eq. 3.18, same direction
  EXPECT_DOUBLE_EQ(belt.output_angle_rad(-0.9), -0.3);
  EXPECT_DOUBLE_EQ(belt.output_torque_nm(2.0), 6.0);  // r2/r1; the thesis's r1/r2 gives 0.67
  EXPECT_DOUBLE_EQ(belt.output_torque_nm(-1.0), -3.0);
}

TEST(RigidBelt, PowerOutEqualsPowerIn) {
  for (const auto& [r1, r2] :
       {std::pair{0.02, 0.06}, std::pair{0.05, 0.05}, std::pair{0.11, 0.013}}) {
    const RigidBelt belt(r1, r2);
    for (const auto& [t, w] :
         {std::pair{2.0, 30.0}, std::pair{-35.0, 157.0}, std::pair{0.4, -800.0}}) {
      const double p_in = t * w;
      EXPECT_NEAR(belt.output_torque_nm(t) * belt.output_speed_rad_s(w), p_in,
                  8 * eps * std::abs(p_in));
    }
    const double j2 = 0.05, w1 = 12.0, w2 = belt.output_speed_rad_s(w1);
    EXPECT_NEAR(belt.reflected_inertia_kg_m2(j2) * w1 * w1, j2 * w2 * w2, 8 * eps * j2 * w2 * w2);
  }
}

TEST(ElasticBelt, BothSpansPullEachPulleyBackTowardsNoStretch) {
  const ElasticBelt belt(0.03, 0.06, 1e4);
  const double th1 = 0.01, th2 = 0.002;  // driving rim leads by 0.18 mm
  EXPECT_DOUBLE_EQ(belt.stretch_m(th1, th2), 0.03 * th1 - 0.06 * th2);
  const double f = belt.span_force_n(th1, th2);
  EXPECT_DOUBLE_EQ(f, 1e4 * (0.03 * th1 - 0.06 * th2));  // eq. 3.21
  const auto t = belt.torques_nm(th1, th2);
  EXPECT_DOUBLE_EQ(t.input_nm, -2 * 0.03 * f);  // eq. 3.19
  EXPECT_DOUBLE_EQ(t.output_nm, 2 * 0.06 * f);  // eq. 3.20
  EXPECT_LT(t.input_nm, 0.0);
  EXPECT_GT(t.output_nm, 0.0);
}

TEST(ElasticBelt, TorquesAreMinusTheGradientOfTheSpanEnergy) {
  // k s^2 is quadratic: central differences are exact but for rounding, eps E / delta.
  const ElasticBelt belt(0.03, 0.06, 1e4);
  const double th1 = 0.01, th2 = 0.002, delta = 1e-6;
  const double e0 = belt.energy_j(th1, th2);
  const auto t = belt.torques_nm(th1, th2);
  EXPECT_NEAR(t.input_nm,
              -(belt.energy_j(th1 + delta, th2) - belt.energy_j(th1 - delta, th2)) / (2 * delta),
              8 * eps * e0 / delta);
  EXPECT_NEAR(t.output_nm,
              -(belt.energy_j(th1, th2 + delta) - belt.energy_j(th1, th2 - delta)) / (2 * delta),
              8 * eps * e0 / delta);
}

// Two pulleys on the elastic belt with viscous bearing loss b_i on each shaft;
// state (theta1, omega1, theta2, omega2).
struct TwoPulleys {
  const ElasticBelt& belt;
  double j1, j2, b1, b2, drive_nm;
  void operator()(const std::array<double, 4>& x, std::array<double, 4>& dxdt, double) const {
    const auto t = belt.torques_nm(x[0], x[2]);
    dxdt = {x[1], (drive_nm + t.input_nm - b1 * x[1]) / j1, x[3], (t.output_nm - b2 * x[3]) / j2};
  }
  [[nodiscard]] double energy_j(const std::array<double, 4>& x) const {
    return 0.5 * j1 * x[1] * x[1] + 0.5 * j2 * x[3] * x[3] + belt.energy_j(x[0], x[2]);
  }
  // Kinetic energy of the common motion (zero stretch rate): the rims' shared
  // speed u carries the momentum L = J1 w1/r1 + J2 w2/r2 = M u, M = J1/r1^2 + J2/r2^2,
  // which the belt conserves; the rest of the energy is in the swinging mode.
  [[nodiscard]] double common_energy_j(const std::array<double, 4>& x) const {
    const double r1 = belt.driving_radius_m(), r2 = belt.driven_radius_m();
    const double momentum = j1 * x[1] / r1 + j2 * x[3] / r2;
    return momentum * momentum / (2 * (j1 / (r1 * r1) + j2 / (r2 * r2)));
  }
};

// RK4's growth factor on the oscillator x' = i w x, |R(i w h)|^2 = 1 - (wh)^6/72 + (wh)^8/576.
double rk4_energy_factor(double wh) {
  const std::complex<double> z(0.0, wh);
  const std::complex<double> r = 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
  return std::norm(r);
}

constexpr double r1_m = 0.03, r2_m = 0.06, k_n_per_m = 1e4, j1 = 2e-3, j2 = 8e-3;

TEST(ElasticBelt, NaturalFrequencyOfTheSwingingMode) {
  const ElasticBelt belt(r1_m, r2_m, k_n_per_m);
  EXPECT_DOUBLE_EQ(belt.natural_frequency_rad_s(j1, j2),
                   std::sqrt(2 * k_n_per_m * (r1_m * r1_m / j1 + r2_m * r2_m / j2)));
}

TEST(ElasticBelt, WithoutDampingEnergyIsKeptToRk4sError) {
  // Linear and undamped: the common motion is integrated exactly (polynomial in
  // t), and the swinging mode's energy is multiplied by |R(i w h)|^2 <= 1 each step,
  // so |E_n - E_0| <= n (1 - |R|^2) E_swing < n (wh)^6/72 E_swing, plus rounding.
  const ElasticBelt belt(r1_m, r2_m, k_n_per_m);
  const TwoPulleys plant{belt, j1, j2, 0.0, 0.0, 0.0};
  const double w = belt.natural_frequency_rad_s(j1, j2);
  const double h = 0.05 / w;
  const int steps = 20000;  // about 160 swings
  std::array<double, 4> x{0.01, 5.0, 0.0, 1.0};
  const double e0 = plant.energy_j(x);
  const double swing0 = e0 - plant.common_energy_j(x);
  cadmus::solve::Rk4<std::array<double, 4>> rk4;
  for (int n = 0; n < steps; ++n) rk4.do_step(plant, x, n * h, h);
  const double bound = steps * std::pow(w * h, 6) / 72 * swing0 + steps * 16 * eps * e0;
  EXPECT_LE(std::abs(plant.energy_j(x) - e0), bound);
  EXPECT_LT(plant.energy_j(x), e0);  // RK4 dissipates, never adds
}

TEST(ElasticBelt, EnergyLossIsExactlyRk4sAmplitudeFactor) {
  // At a coarse step the loss is large enough to see: E_n = E_common + E_swing
  // |R(i w h)|^{2n}, to the rounding of n steps. A wrong spring factor (f instead
  // of 2 f) or radius would change w, and with it (wh)^6, severalfold.
  const ElasticBelt belt(r1_m, r2_m, k_n_per_m);
  const TwoPulleys plant{belt, j1, j2, 0.0, 0.0, 0.0};
  const double w = belt.natural_frequency_rad_s(j1, j2);
  const double h = 0.3 / w;
  const int steps = 4000;
  std::array<double, 4> x{0.01, 1.0, 0.0, 0.0};  // most energy in the swinging mode
  const double e0 = plant.energy_j(x);
  const double common = plant.common_energy_j(x);
  cadmus::solve::Rk4<std::array<double, 4>> rk4;
  for (int n = 0; n < steps; ++n) rk4.do_step(plant, x, n * h, h);
  const double predicted = common + (e0 - common) * std::pow(rk4_energy_factor(w * h), steps);
  ASSERT_LT(predicted, 0.99 * e0);  // the effect is measurable here
  EXPECT_NEAR(plant.energy_j(x), predicted, steps * 16 * eps * e0);
  EXPECT_NEAR(plant.common_energy_j(x), common, steps * 16 * eps * common);
}

TEST(ElasticBelt, WithDampingSettlesToTheRigidRatios) {
  // Mass-proportional bearing loss b_i = a J_i keeps the modes apart: the common
  // speed settles at rate a, the swinging mode at a/2. After t = 60/a the
  // transient is e^-30 ~ 1e-13 of its start, far below the 1e-9 asked; the
  // equilibrium itself is a fixed point of RK4 (all stages vanish there).
  const ElasticBelt belt(r1_m, r2_m, k_n_per_m);
  const double a = 20.0, drive_nm = 1.0;
  const TwoPulleys plant{belt, j1, j2, a * j1, a * j2, drive_nm};
  const double h = 1e-3;  // w h = 0.13
  const int steps = static_cast<int>(60 / a / h);
  std::array<double, 4> x{0.0, 0.0, 0.0, 0.0};
  cadmus::solve::Rk4<std::array<double, 4>> rk4;
  for (int n = 0; n < steps; ++n) rk4.do_step(plant, x, n * h, h);

  const double w1 = drive_nm / (plant.b1 + plant.b2 * (r1_m / r2_m) * (r1_m / r2_m));
  EXPECT_NEAR(x[1], w1, 1e-9 * w1);
  EXPECT_NEAR(x[3] / x[1], r1_m / r2_m, 1e-9);  // omega2/omega1 = r1/r2
  // The torque the belt delivers to the load over what enters it: r2/r1.
  const auto t = belt.torques_nm(x[0], x[2]);
  EXPECT_NEAR(t.output_nm / (drive_nm - plant.b1 * x[1]), r2_m / r1_m, 1e-9 * r2_m / r1_m);
  EXPECT_NEAR(t.output_nm, plant.b2 * x[3], 1e-9 * plant.b2 * x[3]);
}

TEST(Belt, RefusesBadParametersByName) {
  try {
    RigidBelt(0.02, 0.0);
    FAIL() << "zero radius accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(std::string(e.what()), "belt: driven pulley radius must be positive, got 0 m");
  }
  EXPECT_THROW(RigidBelt(-0.02, 0.05), cadmus::Error);
  EXPECT_THROW(ElasticBelt(0.02, 0.05, -1.0), cadmus::Error);
  EXPECT_THROW(ElasticBelt(0.02, 0.05, 0.0), cadmus::Error);
  EXPECT_THROW(ElasticBelt(0.0, 0.05, 1e4), cadmus::Error);
  const ElasticBelt belt(0.02, 0.05, 1e4);
  try {
    (void)belt.natural_frequency_rad_s(-1e-3, 1e-3);
    FAIL() << "negative inertia accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "belt: driving pulley inertia must be positive, got -0.001 kg m^2");
  }
}

}  // namespace
