// Received signal strength (thesis eq. 4.3) and the azimuth wrap.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cadmus/model/antenna/signal_strength.hpp"

using cadmus::model::antenna::signal_strength_v;
using cadmus::model::antenna::wrap_angle_rad;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double eps = 0x1p-52;

TEST(AntennaSignal, TenVoltsOnTarget) {
  EXPECT_EQ(signal_strength_v(0.3, 0.7, 0.3, 0.7), 10.0);
  EXPECT_EQ(signal_strength_v(-2.0, 0.0, -2.0, 0.0), 10.0);
}

// At an error of one beam width (0.04 rad) the exponent is -1: U = 10/e. The
// inputs 0.54 and 1.04 are not doubles: their rounding (half an ulp, 2^-54 and
// 2^-53) over the 0.04 error, twice for the square, is the exponent's relative
// error, plus about 4 eps for 0.04^2, the division and exp; U carries the same.
TEST(AntennaSignal, TenOverEAtOneBeamWidth) {
  const double expected = 10.0 / std::numbers::e;
  const double el_tol = (2 * 0x1p-54 / 0.04 + 4 * eps) * expected;
  const double az_tol = (2 * 0x1p-53 / 0.04 + 4 * eps) * expected;
  EXPECT_NEAR(signal_strength_v(1.0, 0.5, 1.0, 0.54), expected, el_tol);
  EXPECT_NEAR(signal_strength_v(1.04, 0.5, 1.0, 0.5), expected, az_tol);
  // Both errors at 0.04 / sqrt(2): the same circle.
  const double d = 0.04 / std::sqrt(2.0);
  EXPECT_NEAR(signal_strength_v(1.0 + d, 0.5 + d, 1.0, 0.5), expected, 1e-13);
}

TEST(AntennaSignal, AzimuthErrorIsWrapped) {
  // The satellite at 179.9 degrees, the antenna at -179.9: 0.2 degrees apart, not 359.8.
  const double a = 179.9 * pi / 180, b = -179.9 * pi / 180;
  const double err = 0.2 * pi / 180;
  EXPECT_NEAR(signal_strength_v(a, 0.2, b, 0.2), 10.0 * std::exp(-err * err / 0.0016), 1e-12);
  // A whole turn apart is on target (to the rounding of 2 pi).
  EXPECT_NEAR(signal_strength_v(0.5, 0.2, 0.5 + 2 * pi, 0.2), 10.0, 1e-12);
}

TEST(AntennaSignal, WrapLandsInMinusPiToPi) {
  EXPECT_EQ(wrap_angle_rad(pi), pi);
  EXPECT_EQ(wrap_angle_rad(-pi), pi);
  EXPECT_EQ(wrap_angle_rad(0.25), 0.25);
  EXPECT_NEAR(wrap_angle_rad(3 * pi / 2), -pi / 2, 4 * eps * 2 * pi);
  EXPECT_NEAR(wrap_angle_rad(-7.0), -7.0 + 2 * pi, 4 * eps * 8);
  for (int k = -50; k <= 50; ++k) {
    const double w = wrap_angle_rad(0.1 * k * k - 3.0 * k);
    ASSERT_GT(w, -pi);
    ASSERT_LE(w, pi);
  }
}

}  // namespace
