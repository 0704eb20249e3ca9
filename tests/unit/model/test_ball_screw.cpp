// Ball screw (eqs. 3.13-3.16, departure D4: d = x_s - x) and the rigid-axis reduction
// (eqs. 6.5-6.7) against Table 6.1.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/transmission/ball_screw.hpp"

namespace {

using cadmus::model::BallScrew;
using cadmus::model::BallScrewBacklash;
constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double pi = std::numbers::pi;
constexpr double lead_m = 0.010;  // Table 6.1
constexpr double efficiency = 0.95;

TEST(BallScrew, APositiveTurnMovesTheNutForwardOneLead) {
  const BallScrew s(lead_m, efficiency);
  EXPECT_DOUBLE_EQ(s.nut_position_m(2 * pi), lead_m);
  EXPECT_DOUBLE_EQ(s.nut_position_m(-pi), -lead_m / 2);
  EXPECT_DOUBLE_EQ(s.nut_speed_m_s(209.44), 209.44 * lead_m / (2 * pi));
  EXPECT_GT(s.nut_force_n(1.0), 0.0);  // forward torque, forward push
}

TEST(BallScrew, NutForceAndReactionTorqueFollowTheLeadAndEfficiency) {
  const BallScrew s(lead_m, efficiency);
  EXPECT_DOUBLE_EQ(s.nut_force_n(1.0), 2 * pi * efficiency / lead_m);  // eq. 3.13: ~596.9 N
  EXPECT_NEAR(s.nut_force_n(1.0), 596.9, 0.05);
  EXPECT_DOUBLE_EQ(s.screw_torque_nm(200.0), 200.0 * lead_m / (2 * pi * efficiency));  // 3.16
  EXPECT_NEAR(s.screw_torque_nm(s.nut_force_n(3.7)), 3.7, 4 * eps * 3.7);
}

TEST(BallScrew, NutGetsEfficiencyTimesTheScrewPower) {
  // Power flowing from screw to nut (torque and speed of one sign): P_nut = eta P_screw.
  for (double eta : {1.0, 0.95, 0.6}) {
    for (double lead : {0.005, 0.010, 0.04}) {
      const BallScrew s(lead, eta);
      for (const auto& [t, w] :
           {std::pair{2.0, 100.0}, std::pair{-30.0, -209.44}, std::pair{0.01, 3.0}}) {
        const double p_screw = t * w;
        const double p_nut = s.nut_force_n(t) * s.nut_speed_m_s(w);
        EXPECT_NEAR(p_nut, eta * p_screw, 8 * eps * std::abs(p_screw));
        // The same balance seen from the load: the torque a nut force F takes.
        const double f = 500.0 * (t > 0 ? 1 : -1);
        EXPECT_NEAR(f * s.nut_speed_m_s(w), eta * s.screw_torque_nm(f) * w,
                    8 * eps * std::abs(f * s.nut_speed_m_s(w)));
      }
    }
  }
}

TEST(BallScrew, RigidAxisReductionMatchesTable6_1) {
  // Inputs of Table 6.1 for x, y, z. The printed J_eq (5 decimals) and T_f,eq
  // (3 decimals) are rounded, so they may differ from ours by half their last
  // digit, plus what the rounding of the printed inputs can move them: J printed
  // to 1e-7 (+-0.5e-7 in J_eq) and y's mass to 0.01 kg (+-0.005 kg times
  // h^2/(4 pi^2 eta)). Lead, efficiency and the friction values are taken as exact.
  const BallScrew s(lead_m, efficiency);
  const double j_eq_tol = 0.5e-5 + 0.5e-7 + 0.005 * lead_m * lead_m / (4 * pi * pi * efficiency);
  const double tf_eq_tol = 0.5e-3;
  const std::array<double, 3> mass_kg{130.0, 331.97, 260.0};
  const std::array<double, 3> inertia_kg_m2{7.9941e-3, 16.4838e-3, 19.7446e-3};
  const std::array<double, 3> friction_nm{1.1, 1.5, 2.1};
  const std::array<double, 3> j_eq_printed{0.00834, 0.01737, 0.02044};
  const std::array<double, 3> tf_eq_printed{1.435, 1.835, 2.435};
  for (std::size_t a = 0; a < 3; ++a) {
    EXPECT_NEAR(s.rigid_axis_inertia_kg_m2(inertia_kg_m2[a], mass_kg[a]), j_eq_printed[a], j_eq_tol)
        << "axis " << a;
    EXPECT_NEAR(s.rigid_axis_friction_torque_nm(friction_nm[a], 200.0), tf_eq_printed[a], tf_eq_tol)
        << "axis " << a;
  }
}

TEST(BallScrew, RigidAxisInertiaKeepsTheKineticEnergyOfALosslessScrew) {
  // With eta = 1 the reduction is pure kinematics: 1/2 J_eq w^2 = 1/2 J w^2 + 1/2 m v^2.
  const BallScrew s(lead_m, 1.0);
  const double j = 8e-3, m = 130.0, w = 150.0, v = s.nut_speed_m_s(w);
  const double kinetic = 0.5 * j * w * w + 0.5 * m * v * v;
  EXPECT_NEAR(0.5 * s.rigid_axis_inertia_kg_m2(j, m) * w * w, kinetic, 8 * eps * kinetic);
  EXPECT_DOUBLE_EQ(s.rigid_axis_inertia_kg_m2(j, 0.0), j);
  EXPECT_DOUBLE_EQ(s.rigid_axis_friction_torque_nm(1.1, 0.0), 1.1);
}

TEST(BallScrewBacklash, ThreadThatLeadsPushesTheNutAndTheNutHoldsTheScrewBack) {
  const double gap = 20e-6, k = 1e7;
  const BallScrewBacklash bs(BallScrew(lead_m, efficiency), gap, k);
  const double x = 0.05;
  const double theta = (x + gap / 2 + 1e-6) * 2 * pi / lead_m;      // thread 1 um past contact
  EXPECT_NEAR(bs.offset_m(theta, x), gap / 2 + 1e-6, 4 * eps * x);  // d = x_s - x
  const auto loads = bs.loads(theta, x);
  EXPECT_NEAR(loads.linear_force_n, k * 1e-6, 8 * eps * x * k);
  EXPECT_GT(loads.linear_force_n, 0.0);   // nut pushed forward
  EXPECT_LT(loads.shaft_torque_nm, 0.0);  // the reaction opposes the turn (eq. 6.2)
  EXPECT_DOUBLE_EQ(loads.shaft_torque_nm, -loads.linear_force_n * lead_m / (2 * pi * efficiency));

  const auto ahead = bs.loads(theta, x + gap + 2e-6);  // nut ahead: other flank
  EXPECT_LT(ahead.linear_force_n, 0.0);
  EXPECT_GT(ahead.shaft_torque_nm, 0.0);

  const auto free = bs.loads(x * 2 * pi / lead_m, x + 0.4 * gap);  // inside the play
  EXPECT_EQ(free.linear_force_n, 0.0);
  EXPECT_EQ(free.shaft_torque_nm, 0.0);
}

TEST(BallScrewBacklash, ContactForceOnTheNutIsMinusTheGradientOfItsEnergy) {
  // Along x the contact is a plain dead-zone spring; quadratic, so the central
  // difference is exact but for rounding, eps E / delta.
  const BallScrewBacklash bs(BallScrew(lead_m, efficiency), 20e-6, 1e7);
  const double theta = 0.02, x = 0.0;  // x_s = 31.8 um, 21.8 um past contact
  const double dx = 1e-9, e0 = bs.energy_j(theta, x);
  ASSERT_GT(e0, 0.0);
  const double de_dx = (bs.energy_j(theta, x + dx) - bs.energy_j(theta, x - dx)) / (2 * dx);
  EXPECT_NEAR(bs.force_n(theta, x), -de_dx, 8 * eps * e0 / dx);
}

TEST(BallScrew, RefusesBadParametersByName) {
  try {
    BallScrew(lead_m, 1.2);
    FAIL() << "efficiency 1.2 accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(e.code(), cadmus::ErrorCode::invalid_argument);
    EXPECT_EQ(std::string(e.what()), "ball screw: efficiency must be in (0, 1], got 1.2");
  }
  try {
    BallScrew(0.0, 0.9);
    FAIL() << "zero lead accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(std::string(e.what()), "ball screw: lead must be positive, got 0 m");
  }
  EXPECT_THROW(BallScrew(lead_m, 0.0), cadmus::Error);
  EXPECT_THROW(BallScrew(lead_m, -0.5), cadmus::Error);
  EXPECT_THROW(BallScrew(lead_m, std::nan("")), cadmus::Error);
  EXPECT_THROW(BallScrew(-0.01, 0.9), cadmus::Error);
  EXPECT_NO_THROW(BallScrew(lead_m, 1.0));

  const BallScrew s(lead_m, efficiency);
  try {
    (void)s.rigid_axis_inertia_kg_m2(8e-3, -130.0);
    FAIL() << "negative mass accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(std::string(e.what()), "ball screw: table mass must be non-negative, got -130 kg");
  }
  EXPECT_THROW((void)s.rigid_axis_inertia_kg_m2(-1e-3, 130.0), cadmus::Error);
  EXPECT_THROW((void)s.rigid_axis_friction_torque_nm(-1.1, 200.0), cadmus::Error);
  EXPECT_THROW((void)s.rigid_axis_friction_torque_nm(1.1, -200.0), cadmus::Error);
  EXPECT_THROW(BallScrewBacklash(BallScrew(lead_m, efficiency), -1e-6, 1e7), cadmus::Error);
  EXPECT_THROW(BallScrewBacklash(BallScrew(lead_m, efficiency), 1e-6, -1e7), cadmus::Error);
  EXPECT_THROW(BallScrewBacklash(BallScrew(lead_m, 1.5), 1e-6, 1e7), cadmus::Error);
}

}  // namespace
