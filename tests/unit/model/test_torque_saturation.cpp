// The shared saturation rule (eq. 3.23 corrected) and how envelopes A (eq. 3.22) and
// B (eq. 6.14) use it; the spindle motor's corner of envelope A.
#include <gtest/gtest.h>

#include <numbers>

#include "cadmus/model/torque_envelope_a.hpp"
#include "cadmus/model/torque_envelope_b.hpp"
#include "cadmus/model/torque_saturation.hpp"

namespace {

using cadmus::model::saturate_torque_nm;
using cadmus::model::TorqueEnvelopeA;
using cadmus::model::TorqueEnvelopeB;
constexpr double rpm = 2.0 * std::numbers::pi / 60.0;

TEST(TorqueSaturation, LimitsBothSignsAndPassesWhatFits) {
  EXPECT_EQ(saturate_torque_nm(50.0, 35.0), 35.0);
  EXPECT_EQ(saturate_torque_nm(-50.0, 35.0), -35.0);
  EXPECT_EQ(saturate_torque_nm(35.0, 35.0), 35.0);
  EXPECT_EQ(saturate_torque_nm(-35.0, 35.0), -35.0);
  EXPECT_EQ(saturate_torque_nm(-34.9, 35.0), -34.9);
  EXPECT_EQ(saturate_torque_nm(0.0, 35.0), 0.0);
  EXPECT_EQ(saturate_torque_nm(10.0, 0.0), 0.0);  // beyond the peak speed nothing is left
  EXPECT_EQ(saturate_torque_nm(-10.0, 0.0), 0.0);
}

TEST(TorqueSaturation, BothEnvelopesApplyTheSameRule) {
  const TorqueEnvelopeA a(35.0, 1500 * rpm, 8000 * rpm);
  const TorqueEnvelopeB b(12.0, 209.44, -0.00955);
  for (double w : {0.0, 100.0, -250.0, 600.0, -900.0}) {
    for (double cmd : {-60.0, -11.0, -1.0, 0.0, 3.0, 20.0, 80.0}) {
      EXPECT_EQ(a.output_torque_nm(cmd, w), saturate_torque_nm(cmd, a.max_torque_nm(w)));
      EXPECT_EQ(b.output_torque_nm(cmd, w), saturate_torque_nm(cmd, b.max_torque_nm(w)));
    }
  }
}

TEST(TorqueEnvelopeA, SpindleCornerIs5point5KilowattsAndContinuous) {
  // thesis chapter 5: 35 N m at 1500 rpm, "about 5.5 kW": within 0.05 kW of it.
  const double w_r = 1500 * rpm;
  const TorqueEnvelopeA spindle(35.0, w_r, 8000 * rpm);
  EXPECT_NEAR(spindle.max_torque_nm(w_r) * w_r, 5500.0, 50.0);
  EXPECT_DOUBLE_EQ(spindle.max_torque_nm(w_r) * w_r, 1750.0 * std::numbers::pi);  // 35 x 50 pi
  // Just past the corner the constant-power branch starts at the same torque.
  EXPECT_NEAR(spindle.max_torque_nm(w_r * (1 + 1e-9)), 35.0, 35.0 * 2e-9);
}

TEST(TorqueEnvelopeB, WithAFlatSlopeItIsEnvelopeABelowThePeakSpeed) {
  const double w_r = 1500 * rpm, w_p = 8000 * rpm;
  const TorqueEnvelopeA a(35.0, w_r, w_p);
  const TorqueEnvelopeB b(35.0, w_r, 0.0);
  for (double w : {0.0, 0.5 * w_r, w_r, 1.01 * w_r, 3 * w_r, w_p}) {
    EXPECT_DOUBLE_EQ(b.max_torque_nm(w), a.max_torque_nm(w)) << "w = " << w;
  }
}

}  // namespace
