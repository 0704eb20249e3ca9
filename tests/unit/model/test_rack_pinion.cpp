// Rack and pinion (eqs. 3.8-3.12, with F = T/r, departure D3) with and without backlash.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/transmission/rack_pinion.hpp"

namespace {

using cadmus::model::RackPinion;
using cadmus::model::RackPinionBacklash;
constexpr double eps = std::numeric_limits<double>::epsilon();

TEST(RackPinion, ToothForceIsTorqueOverRadius) {
  const RackPinion rp(0.02);
  EXPECT_DOUBLE_EQ(rp.rack_force_n(4.0), 200.0);  // the thesis's T r would give 0.08 N
  EXPECT_DOUBLE_EQ(rp.rack_force_n(-1.0), -50.0);
  EXPECT_DOUBLE_EQ(rp.pinion_torque_nm(200.0), 4.0);
}

TEST(RackPinion, RackTravelsOnePitchRadiusPerRadian) {
  const RackPinion rp(0.02);
  EXPECT_DOUBLE_EQ(rp.rack_position_m(2 * std::numbers::pi),
                   2 * std::numbers::pi * 0.02);  // one turn: circumference
  EXPECT_DOUBLE_EQ(rp.rack_speed_m_s(-10.0), -0.2);
}

TEST(RackPinion, PowerOutEqualsPowerIn) {
  for (double r : {0.005, 0.02, 0.31}) {
    const RackPinion rp(r);
    for (const auto& [t, w] :
         {std::pair{4.0, 10.0}, std::pair{-0.7, 300.0}, std::pair{25.0, -2.0}}) {
      const double p_in = t * w;
      EXPECT_NEAR(rp.rack_force_n(t) * rp.rack_speed_m_s(w), p_in, 8 * eps * std::abs(p_in));
    }
    // Reflected mass: same kinetic energy at the same motion.
    const double m = 12.0, w = 5.0, v = rp.rack_speed_m_s(w);
    EXPECT_NEAR(rp.reflected_inertia_kg_m2(m) * w * w, m * v * v, 8 * eps * m * v * v);
  }
}

TEST(RackPinionBacklash, PinionThatLeadsPushesTheRackAndIsHeldBack) {
  const double r = 0.02, gap = 1e-4, k = 2e6;
  const RackPinionBacklash rp(RackPinion(r), gap, k);
  const double x = 0.1;
  const double theta = (x + gap / 2 + 3e-6) / r;  // pinion 3 um past the contact
  EXPECT_NEAR(rp.offset_m(theta, x), gap / 2 + 3e-6, 4 * eps * x);
  const auto loads = rp.loads(theta, x);
  // 3 um of compression, known to the rounding of r theta - x near x = 0.1 m.
  EXPECT_NEAR(loads.linear_force_n, k * 3e-6, 4 * eps * x * k);
  EXPECT_LT(loads.shaft_torque_nm, 0.0);
  EXPECT_DOUBLE_EQ(loads.shaft_torque_nm, -loads.linear_force_n * r);  // eq. 3.12, T = F_t r

  const auto lagging = rp.loads((x - gap / 2 - 3e-6) / r, x);  // other flank
  EXPECT_LT(lagging.linear_force_n, 0.0);
  EXPECT_GT(lagging.shaft_torque_nm, 0.0);

  const auto free = rp.loads((x + 0.3 * gap) / r, x);  // inside the play
  EXPECT_EQ(free.linear_force_n, 0.0);
  EXPECT_EQ(free.shaft_torque_nm, 0.0);
}

TEST(RackPinionBacklash, LoadsAreMinusTheGradientOfTheContactEnergy) {
  // Quadratic energy: central differences exact but for rounding, eps E / delta.
  const RackPinionBacklash rp(RackPinion(0.02), 1e-4, 2e6);
  const double theta = 0.0035, x = 0.0;  // d = 70 um - 0 = 20 um past contact
  const double dth = 1e-6, dx = 1e-8;
  const double e0 = rp.energy_j(theta, x);
  ASSERT_GT(e0, 0.0);
  const auto loads = rp.loads(theta, x);
  const double de_dth = (rp.energy_j(theta + dth, x) - rp.energy_j(theta - dth, x)) / (2 * dth);
  const double de_dx = (rp.energy_j(theta, x + dx) - rp.energy_j(theta, x - dx)) / (2 * dx);
  EXPECT_NEAR(loads.shaft_torque_nm, -de_dth, 8 * eps * e0 / dth);
  EXPECT_NEAR(loads.linear_force_n, -de_dx, 8 * eps * e0 / dx);
}

TEST(RackPinion, RefusesBadParametersByName) {
  try {
    RackPinion(0.0);
    FAIL() << "zero radius accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(std::string(e.what()), "rack and pinion: pitch radius must be positive, got 0 m");
  }
  EXPECT_THROW(RackPinion(-0.01), cadmus::Error);
  EXPECT_THROW(RackPinionBacklash(RackPinion(0.02), -1e-4, 1e6), cadmus::Error);
  EXPECT_THROW(RackPinionBacklash(RackPinion(0.02), 1e-4, -1e6), cadmus::Error);
  try {
    RackPinionBacklash(RackPinion(0.02), -1e-4, 1e6);
  } catch (const cadmus::Error& e) {
    EXPECT_NE(std::string(e.what()).find("rack and pinion: backlash"), std::string::npos);
  }
}

}  // namespace
