// Servo-motor envelope B (eq. 6.14, departure D20) against Table 6.1, and its
// symmetric saturation (eq. 3.23 corrected).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/torque_envelope_b.hpp"

namespace {

using cadmus::model::TorqueEnvelopeB;
constexpr double eps = std::numeric_limits<double>::epsilon();

// Table 6.1, axes x, y, z.
constexpr std::array<double, 3> stall_nm{12.0, 22.0, 30.0};
constexpr double rated_rad_s = 209.44;
constexpr std::array<double, 3> slope_nm_s{-0.00955, -0.01910, -0.04297};
constexpr std::array<double, 3> power_printed_w{2094.4, 3769.9, 4398.2};

TEST(TorqueEnvelopeB, RatedPowerMatchesTable6_1) {
  // P_r = (T_r + m_T w_r) w_r. The table's inputs are rounded too: m_T to 5
  // decimals (+-5e-6) and w_r to 2 (+-5e-3); T_r is a whole catalogue value. So
  // ours may differ from the printed P_r by half its last digit (0.05 W) plus
  // |dP/dm_T| 5e-6 + |dP/dw_r| 5e-3, with dP/dm_T = w_r^2, dP/dw_r = T_r + 2 m_T w_r.
  for (std::size_t a = 0; a < 3; ++a) {
    const TorqueEnvelopeB motor(stall_nm[a], rated_rad_s, slope_nm_s[a]);
    const double tol_w = 0.05 + rated_rad_s * rated_rad_s * 5e-6 +
                         std::abs(stall_nm[a] + 2 * slope_nm_s[a] * rated_rad_s) * 5e-3;
    EXPECT_NEAR(motor.rated_power_w(), power_printed_w[a], tol_w) << "axis " << a;
  }
}

TEST(TorqueEnvelopeB, FallsLinearlyFromStallThenHoldsPower) {
  const TorqueEnvelopeB motor(30.0, rated_rad_s, -0.04297);
  EXPECT_EQ(motor.max_torque_nm(0.0), 30.0);  // stall torque at standstill
  for (double w : {10.0, 100.0, 200.0}) {
    EXPECT_NEAR(motor.max_torque_nm(w), 30.0 - 0.04297 * w, 4 * eps * 30.0);
    EXPECT_EQ(motor.max_torque_nm(-w), motor.max_torque_nm(w));
  }
  for (double w : {rated_rad_s, 300.0, 1000.0}) {
    EXPECT_NEAR(motor.max_torque_nm(w) * w, motor.rated_power_w(), 4 * eps * motor.rated_power_w());
    EXPECT_EQ(motor.max_torque_nm(-w), motor.max_torque_nm(w));
  }
  EXPECT_LT(motor.max_torque_nm(400.0), motor.max_torque_nm(300.0));
}

TEST(TorqueEnvelopeB, ContinuousAtTheRatedSpeed) {
  // Within a relative distance e of w_r each side moves by at most its slope
  // times e w_r: |m_T| on the left, P_r / w_r^2 on the right; plus rounding.
  for (std::size_t a = 0; a < 3; ++a) {
    const TorqueEnvelopeB motor(stall_nm[a], rated_rad_s, slope_nm_s[a]);
    const double e = 1e-9, dw = e * rated_rad_s;
    const double below = motor.max_torque_nm(rated_rad_s - dw);
    const double above = motor.max_torque_nm(rated_rad_s + dw);
    const double slopes =
        std::abs(slope_nm_s[a]) + motor.rated_power_w() / (rated_rad_s * rated_rad_s);
    EXPECT_NEAR(below, above, slopes * dw + 8 * eps * stall_nm[a]) << "axis " << a;
    EXPECT_NEAR(motor.max_torque_nm(rated_rad_s), motor.rated_torque_nm(), 4 * eps * stall_nm[a]);
  }
}

TEST(TorqueEnvelopeB, SaturationIsSymmetricInTheCommand) {
  const TorqueEnvelopeB motor(12.0, rated_rad_s, -0.00955);
  const double limit0 = motor.max_torque_nm(0.0), limit300 = motor.max_torque_nm(300.0);
  EXPECT_EQ(motor.output_torque_nm(50.0, 0.0), limit0);
  EXPECT_EQ(motor.output_torque_nm(-50.0, 0.0), -limit0);  // the thesis's T* >= T_max let this pass
  EXPECT_EQ(motor.output_torque_nm(-50.0, -300.0), -limit300);
  EXPECT_EQ(motor.output_torque_nm(50.0, -300.0), limit300);
  EXPECT_EQ(motor.output_torque_nm(-5.0, 300.0), -5.0);  // inside the envelope: passes
  EXPECT_EQ(motor.output_torque_nm(5.0, 100.0), 5.0);
  EXPECT_EQ(motor.output_torque_nm(-limit300, 300.0), -limit300);
}

TEST(TorqueEnvelopeB, RefusesImpossibleRatingsByName) {
  try {
    TorqueEnvelopeB(12.0, rated_rad_s, 0.01);
    FAIL() << "rising slope accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(e.code(), cadmus::ErrorCode::invalid_argument);
    EXPECT_EQ(std::string(e.what()),
              "envelope B: torque-speed slope must be zero or negative, got 0.01 N m s/rad");
  }
  EXPECT_THROW(TorqueEnvelopeB(0.0, rated_rad_s, -0.01), cadmus::Error);
  EXPECT_THROW(TorqueEnvelopeB(12.0, -1.0, -0.01), cadmus::Error);
  EXPECT_THROW(TorqueEnvelopeB(12.0, rated_rad_s, std::nan("")), cadmus::Error);
  EXPECT_THROW(TorqueEnvelopeB(12.0, rated_rad_s, -0.1), cadmus::Error);  // 12 - 20.9 < 0
  EXPECT_NO_THROW(TorqueEnvelopeB(12.0, rated_rad_s, 0.0));
}

}  // namespace
