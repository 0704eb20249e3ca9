// The Verilated cores as a scenario gets them (cadmus/verilated/cores.hpp) against the
// C++ classes they stand in for: the encoder core against EncoderDifference and the
// receiver core against PwmLine, period by period, and a register map on the cores
// against one on the C++ classes, register by register. The cores are verified
// bit-exact in their own testbenches; here it is the adapters' timing (phase, the
// divider's latency, the encoder's first position and carried edges) that must agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "cadmus/emulate/encoder_difference.hpp"
#include "cadmus/emulate/pwm_line.hpp"
#include "cadmus/error.hpp"
#include "cadmus/link/register_map.hpp"
#include "cadmus/verilated/cores.hpp"
#include "support/allocation_counter.hpp"

namespace {

namespace verilated = cadmus::verilated;
using cadmus::emulate::EncoderDifference;
using cadmus::emulate::PwmLine;

// Angles a shaft passes through: creeping, fast, jumps far beyond an encoder period's
// 32767 edges, reversals, and a non-finite reading now and then.
std::vector<double> shaft_angles(std::int64_t counts_per_rev, int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const double per_count = 2.0 * std::numbers::pi / static_cast<double>(counts_per_rev);
  std::vector<double> out;
  double angle = -12345.6 * per_count;  // starts far from 0: the first position sets no edges
  double speed = 0.0;                    // counts per period
  for (int k = 0; k < n; ++k) {
    switch (rng() % 10) {
      case 0: speed = std::uniform_real_distribution<>(-200000.0, 200000.0)(rng); break;
      case 1: speed = -speed; break;
      case 2: speed = std::uniform_real_distribution<>(-3.0, 3.0)(rng); break;
      case 3: out.push_back(std::numeric_limits<double>::quiet_NaN()); continue;
      default: speed += std::uniform_real_distribution<>(-50.0, 50.0)(rng); break;
    }
    angle += speed * per_count;
    out.push_back(angle);
  }
  return out;
}

void same_counts(std::int64_t pulses, int periods, std::uint32_t seed) {
  EncoderDifference cpp(pulses);
  const auto core = verilated::encoder(pulses);
  int carried = 0;
  for (const double angle : shaft_angles(4 * pulses, periods, seed)) {
    const auto expected = cpp.period(angle);
    const auto got = core->period(angle);
    ASSERT_EQ(got, expected) << "angle " << angle << " (" << pulses << " lines)";
    if (expected && std::abs(*expected) == 32767) ++carried;
  }
  EXPECT_GT(carried, 0) << "no period hit the edge limit, so carrying was not compared";
}

TEST(VerilatedCores, TheEncoderCoreGivesEncoderDifferencesCountsEveryPeriod) {
  ASSERT_TRUE(verilated::built());
  EXPECT_TRUE(verilated::unavailable(verilated::Core::encoder, 0).empty());
  same_counts(1024, 700, 1);
  same_counts(1 << 20, 500, 2);  // 2^22 counts a turn: jumps of 2^16 counts and more
}

// Values a controller writes: anything 0..1023, the ends, runs of one value, and
// words above 1023 (100 %).
std::vector<std::uint16_t> pwm_values(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint16_t> out;
  std::uint16_t v = 512;
  for (int k = 0; k < n; ++k) {
    switch (rng() % 8) {
      case 0: v = 0; break;
      case 1: v = 1023; break;
      case 2: v = static_cast<std::uint16_t>(1024 + rng() % 64000); break;
      case 3: break;  // the same again
      default: v = static_cast<std::uint16_t>(rng() % 1024); break;
    }
    out.push_back(v);
  }
  return out;
}

void same_duty(std::int64_t period, std::int64_t phase, int periods) {
  PwmLine cpp(period, phase);
  const auto core = verilated::pwm_line(period, phase);
  int k = 0;
  for (const std::uint16_t v : pwm_values(periods, static_cast<std::uint32_t>(period + phase))) {
    ASSERT_EQ(core->transmit(v), cpp.transmit(v)) << "period " << k << " sending " << v << ", "
                                                  << period << " ticks, phase " << phase;
    ++k;
  }
}

TEST(VerilatedCores, TheReceiverCoreGivesPwmLinesValueEveryPeriodAtEveryPhase) {
  const auto periods = verilated::pwm_periods();
  ASSERT_FALSE(periods.empty());
  const std::int64_t shortest = *std::min_element(periods.begin(), periods.end());
  const std::int64_t longest = *std::max_element(periods.begin(), periods.end());
  // Phase 0: the window ends with the period, and its duty is ready 33 ticks later;
  // one tick before the end, and at the end's last 33 ticks, the same question again.
  for (const std::int64_t phase : {std::int64_t{0}, std::int64_t{1}, shortest / 4, shortest - 33, shortest - 1})
    same_duty(shortest, phase, 250);
  for (const std::int64_t phase : {std::int64_t{0}, longest / 4}) same_duty(longest, phase, 80);
}

TEST(VerilatedCores, APeriodTheBuildHasNoReceiverForIsRefusedWithHowToBuildIt) {
  const auto periods = verilated::pwm_periods();
  std::int64_t missing = 1023;
  while (std::find(periods.begin(), periods.end(), missing) != periods.end()) ++missing;
  const std::string why = verilated::unavailable(verilated::Core::pwm_receiver, missing);
  EXPECT_NE(why.find("not " + std::to_string(missing)), std::string::npos) << why;
  EXPECT_NE(why.find("CADMUS_HW_PWM_PERIODS"), std::string::npos) << why;
  EXPECT_THROW((void)verilated::pwm_line(missing, 0), cadmus::Error);
}

std::vector<cadmus::link::RegisterSpec> spindle_registers(std::int64_t period, bool cores) {
  using cadmus::link::Direction;
  using cadmus::link::Encoding;
  cadmus::link::RegisterSpec torque{.id = 0, .name = "torque", .direction = Direction::command,
                                    .encoding = Encoding::pwm, .offset = 512, .scale = 0.068359375,
                                    .pwm_period_ticks = period};
  cadmus::link::RegisterSpec speed{.id = 1, .name = "speed_counts", .direction = Direction::sensor,
                                   .encoding = Encoding::pwm, .offset = 512, .pwm_period_ticks = period,
                                   .pwm_phase_ticks = period / 3, .encoder_pulses_per_rev = 1024};
  torque.verilated_pwm_receiver = speed.verilated_pwm_receiver = speed.verilated_encoder = cores;
  return {torque, speed};
}

TEST(VerilatedCores, ARegisterMapOnTheCoresHoldsWhatOneOnTheCppClassesHolds) {
  const std::int64_t period = verilated::pwm_periods().front();
  cadmus::link::RegisterMap cpp(spindle_registers(period, false));
  cadmus::link::RegisterMap cores(spindle_registers(period, true));
  const auto values = pwm_values(150, 7);
  const auto angles = shaft_angles(4096, 150, 8);
  for (std::size_t k = 0; k < values.size(); ++k) {
    ASSERT_EQ(cores.write_raw(0, values[k]), cpp.write_raw(0, values[k]));
    ASSERT_EQ(cores.command_value(0), cpp.command_value(0)) << "step " << k;
    cpp.set_sensor(1, angles[k]);
    cores.set_sensor(1, angles[k]);
    ASSERT_EQ(cores.peek_raw(1), cpp.peek_raw(1)) << "step " << k;
  }
  EXPECT_EQ(cores.counters().saturated_sensors, cpp.counters().saturated_sensors);
  EXPECT_EQ(cores.counters().nonfinite_sensors, cpp.counters().nonfinite_sensors);
  EXPECT_GT(cpp.counters().saturated_sensors, 0u);  // big jumps clamp the 10-bit count
}

// The executive's step allocates nothing (docs/architecture.md); on the cores neither.
TEST(VerilatedCores, ARegisterMapOnTheCoresAllocatesNothingPerStep) {
  cadmus::link::RegisterMap map(spindle_registers(verilated::pwm_periods().front(), true));
  const auto values = pwm_values(40, 9);
  const auto angles = shaft_angles(4096, 40, 10);
  const long before = cadmus::test::allocations.load();
  for (std::size_t k = 0; k < values.size(); ++k) {
    (void)map.write_raw(0, values[k]);
    map.set_sensor(1, angles[k]);
  }
  EXPECT_EQ(cadmus::test::allocations.load() - before, 0);
}

TEST(VerilatedCores, ARegisterMapRefusesACoreForAPartTheRegisterLacks) {
  auto specs = spindle_registers(verilated::pwm_periods().front(), false);
  specs[0].verilated_encoder = true;  // a command has no encoder
  try {
    cadmus::link::RegisterMap map(specs);
    FAIL() << "accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_NE(std::string(e.what()).find("register 'torque' (id 0): the Verilated encoder core needs"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
