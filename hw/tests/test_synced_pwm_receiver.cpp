// The synchronised PWM receiver core against cadmus::emulate::SyncedPwmReceiver, for
// the sync source it was verilated with (HW_SYNC_SOURCE: 0 sync line, 1 input rising
// edge): each step trigger in the same tick with the same high time and duty, syncs
// inside a window ignored and counted alike, windows back to back and far apart.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "cadmus/emulate/pwm_duty.hpp"
#include "cadmus/emulate/synced_pwm_receiver.hpp"
#include "clocked.hpp"

#if HW_SYNC_SOURCE == 0
#include "Vsynced_pwm_receiver.h"
using Dut = Vsynced_pwm_receiver;
constexpr auto kSource = cadmus::emulate::PwmSyncSource::sync_line_falling_edge;
#else
#include "Vsynced_pwm_receiver_rise.h"
using Dut = Vsynced_pwm_receiver_rise;
constexpr auto kSource = cadmus::emulate::PwmSyncSource::input_rising_edge;
#endif

namespace {

constexpr std::int64_t kPeriod = 700;  // as verilated (hw/CMakeLists.txt)

struct SyncedBench {
  Clocked<Dut> dut;
  cadmus::emulate::SyncedPwmReceiver model{kPeriod, kSource};
  bool input = false, sync = true;
  std::int64_t triggers = 0, duties = 0, last_high = -1;

  void drive(bool next_input, bool next_sync) {
    const std::int64_t t = dut.ticks;
    if (next_sync != sync && kSource == cadmus::emulate::PwmSyncSource::sync_line_falling_edge) {
      model.on_sync_edge(t, next_sync);
    }
    if (next_input != input) model.on_input_edge(t, next_input);
    input = next_input;
    sync = next_sync;
    dut.m->pwm_in = input;
    dut.m->sync_in = sync;
    dut.tick();
    const bool hw = dut.m->latched != 0;
    ASSERT_EQ(hw, model.advance_to(t + 1)) << "tick " << t;
    if (hw) {
      ASSERT_EQ(static_cast<std::int64_t>(dut.m->high_ticks), model.high_ticks()) << "tick " << t;
      last_high = model.high_ticks();
      ++triggers;
    }
    ASSERT_EQ(dut.m->window_open != 0, model.window_open()) << "tick " << t;
    if (dut.m->duty_valid) {
      ASSERT_EQ(dut.m->duty, cadmus::emulate::high_ticks_to_10bit(last_high, kPeriod));
      ++duties;
    }
  }
};

TEST(HwSyncedPwmReceiver, RandomSyncsAndInputsMatchTheModel) {
  SyncedBench bench;
  std::mt19937_64 rng(kSource == cadmus::emulate::PwmSyncSource::input_rising_edge ? 11 : 13);
  std::uniform_int_distribution<int> pick(0, 99);
  std::uniform_int_distribution<int> high(0, kPeriod);
  for (int k = 0; k < 3000; ++k) {
    // A period as a controller sends it: sync (a one-tick low pulse) and a rise at its
    // start, high for h ticks; then a gap before the next, sometimes none at all,
    // sometimes a sync or a rise too early (inside the window).
    const int h = k < 3 ? std::vector<int>{0, static_cast<int>(kPeriod), 1}[k] : high(rng);
    const int r = pick(rng);
    const std::int64_t early = r < 10 ? std::uniform_int_distribution<int>(1, kPeriod - 1)(rng) : -1;
    for (std::int64_t i = 0; i < kPeriod; ++i) {
      const bool in = i < h || (early >= 0 && i >= early && i < early + 2);
      bench.drive(in, !(i == 0 || i == early));
    }
    const int gap = r < 30 ? 0 : r < 60 ? 1 : std::uniform_int_distribution<int>(2, 900)(rng);
    for (int i = 0; i < gap; ++i) bench.drive(false, true);
  }
  EXPECT_EQ(bench.triggers, bench.model.latches());
  EXPECT_EQ(bench.dut.m->ignored_syncs, bench.model.ignored_syncs());
  EXPECT_GT(bench.model.ignored_syncs(), 50);
  EXPECT_GT(bench.triggers, 2000);
  EXPECT_GE(bench.duties, bench.triggers - 1) << "the last may still be dividing";
}

}  // namespace
