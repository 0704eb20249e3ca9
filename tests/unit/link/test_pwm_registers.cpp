// The spindle's register path (thesis chapter 5): a 10-bit duty through the PWM generator
// and receiver to a torque, and a shaft angle through the encoder emulator and the
// quadrature counter to a count difference per period, coded as a 10-bit duty.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "cadmus/emulate/encoder_difference.hpp"
#include "cadmus/emulate/pwm_line.hpp"
#include "cadmus/error.hpp"
#include "cadmus/link/register_map.hpp"

namespace {

using namespace cadmus::link;
using cadmus::emulate::EncoderDifference;
using cadmus::emulate::PwmLine;

constexpr double kTorquePerCount = 35.0 / 512.0;  // the spindle scenario's command scale
constexpr std::int64_t kTicks = 50'000;           // 50 MHz clock, 1 kHz PWM
constexpr double kCountsPerRad = 4096.0 / (2.0 * std::numbers::pi);

RegisterSpec torque_command(std::int64_t period_ticks = kTicks, std::int64_t phase = 0) {
  RegisterSpec s{0, "torque", Direction::command, Encoding::pwm, 512, kTorquePerCount};
  s.pwm_period_ticks = period_ticks;
  s.pwm_phase_ticks = phase;
  return s;
}

RegisterSpec speed_counts(double scale = 1.0) {
  RegisterSpec s{1, "speed_counts", Direction::sensor, Encoding::pwm, 512, scale};
  s.pwm_period_ticks = kTicks;
  s.encoder_pulses_per_rev = 1024;
  return s;
}

// The angle of the middle of count bin c, so that rounding never decides a bin.
double angle_of_count(double c) { return (c + 0.5) / kCountsPerRad; }

TEST(PwmLine, FineClockCarriesEveryTenBitValueExactly) {
  PwmLine line(kTicks);
  for (std::uint16_t v : {0, 1, 511, 512, 513, 1022, 1023}) EXPECT_EQ(line.transmit(v), v);
  EXPECT_EQ(line.transmit(4000), 1023) << "above 1023 is a 100 % duty";
}

TEST(PwmLine, CoarseClockQuantisesToItsTicks) {
  PwmLine line(100);  // 100 ticks a period: steps of 10.23 in the 10-bit value
  // 700 -> round(700 x 100 / 1023) = 68 ticks high -> round(68 x 1023 / 100) = 696.
  EXPECT_EQ(line.transmit(700), 696);
  EXPECT_EQ(line.transmit(5), 0);     // 0.49 ticks rounds to none
  EXPECT_EQ(line.transmit(6), 10);    // 0.59 ticks rounds to one: 10.23 -> 10
}

TEST(PwmLine, ReceiverOutOfStepMixesTwoPeriods) {
  PwmLine line(1000, 500);  // the receiver's periods start half a period late
  EXPECT_EQ(line.transmit(1023), 0) << "no window has ended by the end of period 0";
  // Window [500, 1500): the high second half of period 0, the low first half of period 1.
  EXPECT_EQ(line.transmit(0), 512);
  EXPECT_EQ(line.transmit(0), 0);
  EXPECT_THROW(PwmLine(1000, 1000), cadmus::Error);
  EXPECT_THROW(PwmLine(0), cadmus::Error);
}

TEST(PwmRegister, KnownDutyGivesKnownTorque) {
  RegisterMap map({torque_command()});
  EXPECT_EQ(map.peek_raw(0), 512) << "an unwritten command is duty 512: no torque";
  EXPECT_EQ(map.command_value(0), 0.0);
  const struct { std::uint16_t duty; double torque; } cases[] = {
      {0, -35.0}, {512, 0.0}, {768, 17.5}, {256, -17.5}, {1023, 511 * kTorquePerCount},
      {1500, 511 * kTorquePerCount}};
  for (const auto& c : cases) {
    ASSERT_TRUE(map.write_raw(0, c.duty));
    EXPECT_EQ(map.command_value(0), c.torque) << "duty " << c.duty;
    EXPECT_EQ(map.value(0), c.torque);
  }
  EXPECT_TRUE(map.commands_complete()) << "a pwm command triggers the step as any command";
}

TEST(PwmRegister, TorqueIsWhatACoarseReceiverMeasured) {
  RegisterMap map({torque_command(100)});
  ASSERT_TRUE(map.write_raw(0, 700));
  EXPECT_EQ(map.command_value(0), (696 - 512) * kTorquePerCount);
  EXPECT_EQ(map.peek_raw(0), 700) << "the register keeps what the controller wrote";
}

TEST(EncoderRegister, KnownMotionGivesKnownCountDifference) {
  RegisterMap map({speed_counts()});
  map.set_sensor(1, angle_of_count(0));
  EXPECT_EQ(map.peek_raw(1), 512) << "the first period only sets where the shaft starts";
  map.set_sensor(1, angle_of_count(82));  // about 1200 rpm: 81.9 counts per 1 ms
  EXPECT_EQ(map.peek_raw(1), 512 + 82);
  map.set_sensor(1, angle_of_count(82));
  EXPECT_EQ(map.peek_raw(1), 512) << "standing still";
  map.set_sensor(1, angle_of_count(82 - 300));  // reversing
  EXPECT_EQ(map.peek_raw(1), 512 - 300);
  EXPECT_EQ(map.value(1), -300.0);
  EXPECT_EQ(map.counters().saturated_sensors, 0u);
}

TEST(EncoderRegister, CountIsRightAcrossTheSixteenBitCounterWrap) {
  EncoderDifference encoder(1024);
  const double start = 65536.0 - 40.0;  // 16 turns less 40 counts
  ASSERT_EQ(encoder.period(angle_of_count(start)), 0);
  EXPECT_EQ(encoder.counter(), 65496);
  EXPECT_EQ(encoder.period(angle_of_count(start + 100)), 100);
  EXPECT_EQ(encoder.counter(), 60) << "the counter wrapped";
  EXPECT_EQ(encoder.period(angle_of_count(start - 20)), -120) << "and back down through it";
  EXPECT_EQ(encoder.illegal_transitions(), 0);
}

TEST(EncoderRegister, NegativeAnglesUseTheFloorBins) {
  RegisterMap map({speed_counts()});
  map.set_sensor(1, -0.4 / kCountsPerRad);  // bin -1
  map.set_sensor(1, 0.4 / kCountsPerRad);   // bin 0: one count up through zero
  EXPECT_EQ(map.peek_raw(1), 513);
  map.set_sensor(1, -1.6 / kCountsPerRad);  // bin -2
  EXPECT_EQ(map.peek_raw(1), 510);
}

TEST(EncoderRegister, BeyondTenBitsSaturatesAndNonFiniteKeepsTheRegister) {
  RegisterMap map({speed_counts()});
  map.set_sensor(1, 0.0);
  map.set_sensor(1, angle_of_count(600));
  EXPECT_EQ(map.peek_raw(1), 1023);
  map.set_sensor(1, angle_of_count(0));
  EXPECT_EQ(map.peek_raw(1), 0) << "-600 counts: the low end";
  EXPECT_EQ(map.counters().saturated_sensors, 2u);
  map.set_sensor(1, std::nan(""));
  EXPECT_EQ(map.peek_raw(1), 0);
  EXPECT_EQ(map.counters().nonfinite_sensors, 1u);
  map.set_sensor(1, angle_of_count(5));
  EXPECT_EQ(map.peek_raw(1), 512 + 5) << "a NaN is no period: the next one counts from 0";
}

TEST(EncoderRegister, ScaleGivesTheSpeedTheControllerDecodes) {
  const double speed_per_count = 2.0 * std::numbers::pi / (4096 * 0.001);
  RegisterMap map({speed_counts(speed_per_count)});
  map.set_sensor(1, 0.0);
  map.set_sensor(1, angle_of_count(10));
  EXPECT_EQ(map.peek_raw(1), 522);
  EXPECT_DOUBLE_EQ(map.value(1), 10 * speed_per_count);
}

TEST(PwmRegister, PlainPwmSensorGoesThroughItsLine) {
  RegisterSpec s{2, "level", Direction::sensor, Encoding::pwm, 0, 0.01};
  s.pwm_period_ticks = 100;
  RegisterMap map({s});
  map.set_sensor(2, 7.0);  // 700 -> 696 through a 100-tick line
  EXPECT_EQ(map.peek_raw(2), 696);
}

std::string refusal(RegisterSpec s) {
  try {
    RegisterMap map({s});
  } catch (const cadmus::Error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(PwmRegister, BadSpecsAreRefusedNamingTheRegister) {
  EXPECT_NE(refusal(torque_command(0)).find("'torque' (id 0): a pwm register needs a PWM period"),
            std::string::npos) << refusal(torque_command(0));
  EXPECT_NE(refusal(torque_command(100, 100)).find("phase must be 0..99"), std::string::npos);
  RegisterSpec encoder_command = torque_command();
  encoder_command.encoder_pulses_per_rev = 1024;
  EXPECT_NE(refusal(encoder_command).find("an encoder is a sensor"), std::string::npos);
  RegisterSpec unsigned_with_period{0, "u", Direction::command, Encoding::unsigned_offset, 512, 1};
  unsigned_with_period.pwm_period_ticks = 10;
  EXPECT_NE(refusal(unsigned_with_period).find("pwm encoding only"), std::string::npos);
}

}  // namespace
