// The spindle's 10-bit PWM value: ends, clamping, rounding, and exact round
// trips through high ticks for periods of at least 1023 ticks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "cadmus/emulate/pwm_duty.hpp"
#include "cadmus/emulate/pwm_generator.hpp"
#include "cadmus/emulate/pwm_receiver.hpp"

namespace {

using namespace cadmus::emulate;

TEST(PwmDuty, EndsAndMiddle) {
  EXPECT_EQ(duty_to_10bit(0.0), 0);
  EXPECT_EQ(duty_to_10bit(1.0), 1023);
  EXPECT_EQ(duty_to_10bit(0.5), 512);  // 511.5 rounds away from zero
  EXPECT_DOUBLE_EQ(duty_from_10bit(0), 0.0);
  EXPECT_DOUBLE_EQ(duty_from_10bit(1023), 1.0);
}

TEST(PwmDuty, OutOfRangeClampsAndNanIsZero) {
  EXPECT_EQ(duty_to_10bit(-0.3), 0);
  EXPECT_EQ(duty_to_10bit(7.0), 1023);
  EXPECT_EQ(duty_to_10bit(std::nan("")), 0);
  EXPECT_DOUBLE_EQ(duty_from_10bit(5000), 1.0);
  EXPECT_EQ(high_ticks_to_10bit(-4, 1000), 0);
  EXPECT_EQ(high_ticks_to_10bit(2000, 1000), 1023);
  EXPECT_EQ(high_ticks_to_10bit(5, 0), 0);
  EXPECT_EQ(high_ticks_for_10bit(4000, 1023), 1023);
}

TEST(PwmDuty, EveryValueRoundTripsThroughDuty) {
  for (std::uint16_t v = 0; v <= 1023; ++v) EXPECT_EQ(duty_to_10bit(duty_from_10bit(v)), v);
}

TEST(PwmDuty, IntegerConversionIsTheNearestValue) {
  std::mt19937_64 rng(31);
  for (int i = 0; i < 100'000; ++i) {
    const std::int64_t p = std::uniform_int_distribution<std::int64_t>(1, 1'000'000)(rng);
    const std::int64_t h = std::uniform_int_distribution<std::int64_t>(0, p)(rng);
    const double exact = static_cast<double>(h) * 1023.0 / static_cast<double>(p);
    // Nearest: within half a step (a tie may go up).
    EXPECT_LE(std::abs(high_ticks_to_10bit(h, p) - exact), 0.5 + 1e-9) << h << "/" << p;
  }
}

TEST(PwmDuty, EveryValueRoundTripsThroughHighTicksWhenTicksAreFiner) {
  std::mt19937_64 rng(32);
  for (int c = 0; c < 200; ++c) {
    const std::int64_t p =
        c == 0 ? 1023 : std::uniform_int_distribution<std::int64_t>(1023, 5'000'000)(rng);
    for (std::uint16_t v = 0; v <= 1023; ++v) {
      ASSERT_EQ(high_ticks_to_10bit(high_ticks_for_10bit(v, p), p), v) << "period " << p;
    }
  }
}

// The whole path a spindle command takes: a 10-bit value, the controller's
// PWM, the simulator's receiver, back to the same 10-bit value.
TEST(PwmDuty, ValueSurvivesGeneratorAndReceiver) {
  const std::int64_t p = 5000;  // 1 ms at 5 MHz
  PwmGenerator tx(p);
  PwmReceiver rx(p);
  for (std::uint16_t v = 0; v <= 1023; ++v) {
    for (const PwmEdge& e : tx.next_period(high_ticks_for_10bit(v, p))) rx.on_edge(e.tick, e.level);
    ASSERT_EQ(rx.advance_to(tx.next_period_start_tick()), 1);
    ASSERT_EQ(high_ticks_to_10bit(rx.high_ticks(), p), v);
  }
}

}  // namespace
