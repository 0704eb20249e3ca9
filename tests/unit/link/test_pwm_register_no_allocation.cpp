// The pwm registers run their emulators inside the step: after the map is built, commands
// written and sensors set must not touch the heap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "cadmus/link/register_map.hpp"
#include "support/allocation_counter.hpp"

namespace {

using namespace cadmus::link;
using cadmus::test::allocations;

TEST(PwmRegisterNoAllocation, CommandsAndEncoderCountsDoNotAllocate) {
  RegisterSpec torque{0, "torque", Direction::command, Encoding::pwm, 512, 35.0 / 512};
  torque.pwm_period_ticks = 50'000;
  RegisterSpec speed{1, "speed", Direction::sensor, Encoding::pwm, 512, 1};
  speed.pwm_period_ticks = 50'000;
  speed.encoder_pulses_per_rev = 1024;
  RegisterMap map({torque, speed});
  const long before = allocations.load();
  double sum = 0;
  for (int k = 0; k < 5000; ++k) {
    map.write_raw(0, static_cast<std::uint16_t>(k % 1024));
    sum += map.command_value(0);
    map.set_sensor(1, 0.5 * k * 0.001 * 125.0 * std::sin(k * 0.002));  // forwards and back
    sum += map.value(1);
    map.clear_written();
  }
  EXPECT_EQ(allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
