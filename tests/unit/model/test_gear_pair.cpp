// Ideal gear pair (eqs. 3.1-3.3): direction reverses, torque scales by N2/N1, power passes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/transmission/gear_pair.hpp"

namespace {

using cadmus::model::GearPair;
constexpr double eps = std::numeric_limits<double>::epsilon();

TEST(GearPair, ExternalMeshReversesTheDirection) {
  const GearPair g(20, 60);  // 3:1 reduction
  EXPECT_DOUBLE_EQ(g.ratio(), 3.0);
  EXPECT_DOUBLE_EQ(g.output_speed_rad_s(30.0), -10.0);
  EXPECT_DOUBLE_EQ(g.output_angle_rad(-1.5), 0.5);
  // Eqs. 3.2-3.3 as written: theta1/theta2 = omega1/omega2 = -N2/N1.
  EXPECT_DOUBLE_EQ(7.0 / g.output_speed_rad_s(7.0), -60.0 / 20.0);
  EXPECT_DOUBLE_EQ(0.2 / g.output_angle_rad(0.2), -60.0 / 20.0);
}

TEST(GearPair, TorqueIsMultipliedByTheRatioAndReversed) {
  const GearPair g(20, 60);
  EXPECT_DOUBLE_EQ(g.output_torque_nm(2.0), -6.0);  // eq. 3.1
  EXPECT_DOUBLE_EQ(g.output_torque_nm(-0.5), 1.5);
  EXPECT_DOUBLE_EQ(g.input_torque_nm(g.output_torque_nm(2.5)), 2.5);
  EXPECT_DOUBLE_EQ(g.input_speed_rad_s(g.output_speed_rad_s(-4.0)), -4.0);
}

TEST(GearPair, PowerOutEqualsPowerInAtEveryOperatingPoint) {
  // An ideal mesh loses nothing: T2 w2 = T1 w1, to the rounding of a few products.
  for (const auto& [n1, n2] : {std::pair{20, 60}, std::pair{17, 13}, std::pair{1, 150}}) {
    const GearPair g(n1, n2);
    for (const auto& [t1, w1] : {std::pair{2.0, 30.0}, std::pair{-7.5, 100.0},
                                 std::pair{0.3, -250.0}, std::pair{-12.0, -1.0}}) {
      const double p_in = t1 * w1;
      const double p_out = g.output_torque_nm(t1) * g.output_speed_rad_s(w1);
      EXPECT_NEAR(p_out, p_in, 8 * eps * std::abs(p_in)) << n1 << ":" << n2;
    }
  }
}

TEST(GearPair, ReflectedInertiaKeepsTheKineticEnergy) {
  const GearPair g(18, 54);
  const double j2 = 0.27, w1 = 40.0;
  const double w2 = g.output_speed_rad_s(w1);
  EXPECT_NEAR(0.5 * g.reflected_inertia_kg_m2(j2) * w1 * w1, 0.5 * j2 * w2 * w2,
              8 * eps * 0.5 * j2 * w2 * w2);
}

TEST(GearPair, RefusesToothCountsThatAreNotPositive) {
  try {
    GearPair(0, 40);
    FAIL() << "zero teeth accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(e.code(), cadmus::ErrorCode::invalid_argument);
    EXPECT_EQ(std::string(e.what()), "gear pair: input teeth must be positive, got 0");
  }
  EXPECT_THROW(GearPair(20, -3), cadmus::Error);
}

}  // namespace
