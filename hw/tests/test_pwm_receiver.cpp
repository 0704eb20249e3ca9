// The free-running PWM receiver core against cadmus::emulate::PwmReceiver: the same
// latch in the same tick with the same high time, and the 10-bit duty of
// high_ticks_to_10bit, over PWM periods at every phase against the receiver's and
// over random edges, including 0 % and 100 % and a line that never changes.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "Vpwm_receiver.h"
#include "cadmus/emulate/pwm_duty.hpp"
#include "cadmus/emulate/pwm_generator.hpp"
#include "cadmus/emulate/pwm_receiver.hpp"
#include "clocked.hpp"

namespace {

constexpr std::int64_t kPeriod = 1500;  // as verilated (hw/CMakeLists.txt)

// Drives a level per tick into the core and the model and compares every latch.
struct ReceiverBench {
  Clocked<Vpwm_receiver> dut;
  cadmus::emulate::PwmReceiver model{kPeriod};
  bool level = false;
  std::int64_t latches = 0, duties = 0;
  std::int64_t last_high = -1;

  void drive(bool next) {
    const std::int64_t t = dut.ticks;
    if (next != level) model.on_edge(t, next);
    level = next;
    dut.m->pwm_in = next;
    dut.tick();
    const bool hw_latched = dut.m->latched != 0;
    const bool model_latched = model.advance_to(t + 1) > 0;
    ASSERT_EQ(hw_latched, model_latched) << "tick " << t;
    if (hw_latched) {
      ASSERT_EQ(static_cast<std::int64_t>(dut.m->high_ticks), model.high_ticks()) << "tick " << t;
      last_high = model.high_ticks();
      ++latches;
    }
    if (dut.m->duty_valid) {
      ASSERT_GE(last_high, 0);
      ASSERT_EQ(dut.m->duty, cadmus::emulate::high_ticks_to_10bit(last_high, kPeriod))
          << "tick " << t;
      ++duties;
    }
  }
};

TEST(HwPwmReceiver, GeneratedPeriodsAtEveryPhaseGiveTheModelsDuty) {
  ReceiverBench bench;
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> value(0, 1023);
  // Each block: a generator whose periods start `phase` ticks after the receiver's.
  for (std::int64_t phase : {0, 1, 749, 1499, 3}) {
    while (bench.dut.ticks % kPeriod != phase) bench.drive(false);
    cadmus::emulate::PwmGenerator gen(kPeriod, bench.dut.ticks, false);
    for (int k = 0; k < 200; ++k) {
      const int v = k < 4 ? std::vector<int>{0, 1023, 1, 1022}[k] : value(rng);
      const auto edges = gen.next_period(cadmus::emulate::high_ticks_for_10bit(v, kPeriod));
      const std::int64_t end = gen.next_period_start_tick();
      std::size_t next = 0;
      bool level = bench.level;
      while (bench.dut.ticks < end) {
        while (next < static_cast<std::size_t>(edges.count) && edges.edges[next].tick <= bench.dut.ticks) {
          level = edges.edges[next++].level;
        }
        bench.drive(level);
      }
    }
  }
  EXPECT_EQ(bench.latches, bench.model.latches());
  EXPECT_GT(bench.duties, 900);
}

TEST(HwPwmReceiver, RandomEdgesAndLongConstantLevels) {
  ReceiverBench bench;
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> run(1, 400);
  bool level = false;
  for (int k = 0; k < 6000; ++k) {
    const int n = k % 1000 == 999 ? 4 * kPeriod : run(rng);  // now and then several whole periods
    for (int i = 0; i < n; ++i) bench.drive(level);
    level = !level;
  }
  EXPECT_EQ(bench.latches, bench.model.latches());
  EXPECT_GE(bench.duties, bench.latches - 1) << "the last may still be dividing";
}

}  // namespace
