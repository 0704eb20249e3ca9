// Wind on the antenna dish (thesis eqs. 4.4-4.13, listing B.4): drag
// coefficient and area by wind angle, the torques' axes and signs, and the seeded
// gusting wind.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/model/antenna/dish_wind_load.hpp"
#include "cadmus/model/antenna/wind_field.hpp"

using cadmus::model::antenna::Direction;
using cadmus::model::antenna::DishGeometry;
using cadmus::model::antenna::DishWindLoad;
using cadmus::model::antenna::WindField;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double eps = 0x1p-52;

// gamma = 0: the wind blows into the concave face (travels against the facing u).
TEST(DishWindLoad, DragCoefficientAtZeroNinetyAndOneEighty) {
  const Direction u = Direction::from_angles(0.4, 0.3);
  const Direction into_face = Direction::from_angles(0.4 + pi, -0.3);  // -u
  const Direction onto_back = u;
  const Direction side = Direction::from_angles(0.4 + pi / 2, 0.0);  // perpendicular to u
  auto cd = [&](const Direction& w) {
    return DishWindLoad::drag_coefficient(DishWindLoad::cos_wind_angle(u, w));
  };
  EXPECT_NEAR(cd(into_face), 1.42, 4 * eps * 1.42);
  EXPECT_NEAR(cd(onto_back), 0.95, 4 * eps);
  EXPECT_NEAR(cd(side), 0.4, 4 * eps);
  // Continuous through 90 degrees from both sides.
  EXPECT_NEAR(DishWindLoad::drag_coefficient(1e-9), 0.4, 1e-17 + 4 * eps);
  EXPECT_NEAR(DishWindLoad::drag_coefficient(-1e-9), 0.4, 1e-17 + 4 * eps);
}

TEST(DishWindLoad, AreasFromTheDishGeometry) {
  const DishWindLoad dish;
  // Eq. 4.6 with r = 0.45, r_c = 0.75: alpha = asin 0.6, cos alpha = 0.8 exactly.
  const double alpha = std::asin(0.6);
  EXPECT_NEAR(dish.side_area_m2(), 0.5625 * (alpha - 0.48), 1e-15);
  EXPECT_NEAR(dish.frontal_area_m2(), pi * 0.2025, 1e-15);
  EXPECT_DOUBLE_EQ(dish.drag_area_m2(1.0), dish.frontal_area_m2());
  EXPECT_DOUBLE_EQ(dish.drag_area_m2(-1.0), dish.frontal_area_m2());
  EXPECT_DOUBLE_EQ(dish.drag_area_m2(0.0), dish.side_area_m2());
  // Eq. 4.10 head-on at 30 m/s: 0.602 x 900 x 1.42 x A.
  EXPECT_NEAR(dish.drag_force_n(1.0, 30.0), 0.602 * 900 * 1.42 * pi * 0.2025, 1e-10);
  EXPECT_THROW(DishWindLoad(DishGeometry{.frontal_radius_m = 0.8}), cadmus::Error);
}

// The torque is r_m u x F_d u_w. A horizontal side wind on a dish looking east at
// the horizon turns it in azimuth only, towards the wind's direction of travel;
// a downward wind turns it in elevation only, downwards.
TEST(DishWindLoad, TorquesActAboutTheAxisEachDriveTurns) {
  const DishWindLoad dish;
  const double f_side = dish.drag_force_n(0.0, 20.0) * 0.3;
  const auto north_wind = dish.torques_nm(0.0, 0.0, Direction::from_angles(pi / 2, 0.0), 20.0);
  EXPECT_NEAR(north_wind.azimuth_nm, f_side, 1e-12);
  EXPECT_NEAR(north_wind.elevation_nm, 0.0, 1e-12);
  const auto down_wind = dish.torques_nm(0.0, 0.0, Direction::from_angles(0.0, -pi / 2), 20.0);
  EXPECT_NEAR(down_wind.azimuth_nm, 0.0, 1e-12);
  EXPECT_NEAR(down_wind.elevation_nm, -f_side, 1e-12);
  // The same holds for a dish looking north-west and up: only the relative
  // geometry matters (the two axes rotate with psi).
  const double psi = 2.3, theta = 0.6;
  const Direction left = Direction::from_angles(psi + pi / 2, 0.0);
  const auto t = dish.torques_nm(psi, theta, left, 20.0);
  EXPECT_GT(t.azimuth_nm, 0.0);
  // Head-on and tail winds give no torque (the force passes through the pivot).
  const Direction u = Direction::from_angles(psi, theta);
  const auto tail = dish.torques_nm(psi, theta, u, 25.0);
  EXPECT_NEAR(tail.azimuth_nm, 0.0, 1e-12);
  EXPECT_NEAR(tail.elevation_nm, 0.0, 1e-12);
}

std::vector<double> speeds(double strength, std::uint64_t seed, int steps, double dt) {
  WindField w(strength, seed);
  std::vector<double> v;
  for (int k = 0; k < steps; ++k) {
    w.step(dt);
    v.push_back(w.speed_m_s());
    v.push_back(w.yaw_rad());
    v.push_back(w.pitch_rad());
  }
  return v;
}

TEST(WindField, SameSeedSameWindOtherSeedOtherWind) {
  const auto a = speeds(30.0, 7, 60000, 1e-3);  // one minute at 1 ms
  EXPECT_EQ(a, speeds(30.0, 7, 60000, 1e-3));
  EXPECT_NE(a, speeds(30.0, 8, 60000, 1e-3));
}

TEST(WindField, StaysWithinItsStrengthAndPitchSwing) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    WindField w(25.0, seed);
    double top = 0.0;
    for (int k = 0; k < 300000; ++k) {  // five minutes at 1 ms
      w.step(1e-3);
      ASSERT_GE(w.speed_m_s(), 0.0);
      ASSERT_LE(w.speed_m_s(), 25.0);
      ASSERT_LE(std::abs(w.pitch_rad()), WindField::pitch_swing_rad);
      top = std::max(top, w.speed_m_s());
    }
    // Intervals of 0.5..1.5 x (10 + 25/6) s: at least 14 changes in 300 s, at most 43.
    EXPECT_GE(w.changes(), 14);
    EXPECT_LE(w.changes(), 43);
    EXPECT_GT(top, 0.0);
  }
}

TEST(WindField, ApproachesItsTargetsAtTheListedRates) {
  WindField w(30.0, 3);
  w.step(1e-3);  // draws the first targets and moves 1 ms towards them
  const double target = w.speed_target_m_s();
  // x' = 0.4 (target - x) from 0, solved exactly: after t, x = target (1 - e^{-0.4 t}).
  for (int k = 1; k < 2000; ++k) w.step(1e-3);
  EXPECT_NEAR(w.speed_m_s(), target * (1 - std::exp(-0.4 * 2.0)), 1e-12 * 30);
  EXPECT_THROW(WindField(31.0, 1), cadmus::Error);
  WindField calm(0.0, 1);
  for (int k = 0; k < 1000; ++k) calm.step(1e-3);
  EXPECT_EQ(calm.speed_m_s(), 0.0);
}

}  // namespace
