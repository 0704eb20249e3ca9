// Envelope A (eq. 3.22) and its symmetric saturation (eq. 3.23 corrected).
#include <gtest/gtest.h>

#include <numbers>

#include "cadmus/error.hpp"
#include "cadmus/model/torque_envelope_a.hpp"

namespace {

using cadmus::model::TorqueEnvelopeA;
constexpr double rpm = 2.0 * std::numbers::pi / 60.0;  // rpm -> rad/s

TEST(TorqueEnvelopeA, SpindleMotorIsAbout5point5Kilowatts) {
  const TorqueEnvelopeA m(35.0, 1500 * rpm, 8000 * rpm);
  EXPECT_NEAR(m.rated_power_w(), 5497.8, 0.1);  // thesis chapter 5: about 5.5 kW
  EXPECT_DOUBLE_EQ(m.max_torque_nm(1500 * rpm), 35.0);
  EXPECT_DOUBLE_EQ(m.max_torque_nm(3000 * rpm), 17.5);
  EXPECT_DOUBLE_EQ(m.max_torque_nm(-3000 * rpm), 17.5);
  EXPECT_EQ(m.max_torque_nm(8001 * rpm), 0.0);
}

TEST(TorqueEnvelopeA, SaturationIsSymmetric) {
  const TorqueEnvelopeA m(35.0, 1500 * rpm, 8000 * rpm);
  EXPECT_DOUBLE_EQ(m.output_torque_nm(50.0, 0.0), 35.0);
  EXPECT_DOUBLE_EQ(m.output_torque_nm(-50.0, 0.0), -35.0);
  EXPECT_DOUBLE_EQ(m.output_torque_nm(-20.0, 3000 * rpm), -17.5);
  EXPECT_DOUBLE_EQ(m.output_torque_nm(10.0, 3000 * rpm), 10.0);
  EXPECT_DOUBLE_EQ(m.output_torque_nm(-10.0, -3000 * rpm), -10.0);
}

TEST(TorqueEnvelopeA, RefusesImpossibleRatings) {
  EXPECT_THROW(TorqueEnvelopeA(0.0, 100.0, 200.0), cadmus::Error);
  EXPECT_THROW(TorqueEnvelopeA(35.0, -1.0, 200.0), cadmus::Error);
  EXPECT_THROW(TorqueEnvelopeA(35.0, 300.0, 200.0), cadmus::Error);
}

}  // namespace
