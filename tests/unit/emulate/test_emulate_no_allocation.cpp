// The emulators run inside the real-time step: after construction, their
// per-period and per-edge calls must not touch the heap. This binary replaces
// global operator new to count every allocation while each one is driven.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "cadmus/emulate/encoder_command.hpp"
#include "cadmus/emulate/encoder_emulator.hpp"
#include "cadmus/emulate/input_signaller.hpp"
#include "cadmus/emulate/pwm_duty.hpp"
#include "cadmus/emulate/pwm_generator.hpp"
#include "cadmus/emulate/pwm_receiver.hpp"
#include "cadmus/emulate/quadrature_decoder.hpp"
#include "cadmus/emulate/synced_pwm_receiver.hpp"
#include "support/allocation_counter.hpp"

namespace {

using cadmus::test::allocations;
using namespace cadmus::emulate;

TEST(EmulateNoAllocation, CounterSeesAnAllocation) {
  const long before = allocations.load();
  // Stored through a volatile pointer so that the pair cannot be elided.
  int* volatile p = new int(3);
  delete p;
  EXPECT_GE(allocations.load() - before, 1) << "the counting operator new is not in use";
}

TEST(EmulateNoAllocation, EncoderPeriodsAndEdgesDoNotAllocate) {
  EncoderEmulator e(10'000, 5000, 1);
  QuadratureDecoder decoder;
  const long before = allocations.load();
  std::uint32_t words = 0;
  for (int k = 0; k < 2000; ++k) {
    // Fast enough to carry, with cut-short periods and reversals.
    const double theta = 2.0 * std::sin(k * 0.01) * std::numbers::pi;
    e.begin_period(theta, k % 7 == 0 ? 1200 : 5000);
    words ^= e.command_word();
    while (auto edge = e.next_edge()) decoder.on_edge(*edge);
  }
  words ^= pack_encoder_command(-40'000, 70'000).word;
  EXPECT_EQ(allocations.load() - before, 0);
  EXPECT_EQ(decoder.illegal_transitions(), 0);
  EXPECT_NE(words, 1U);  // keeps the words from being optimised away
}

TEST(EmulateNoAllocation, PwmPathDoesNotAllocate) {
  PwmGenerator tx(5000);
  PwmReceiver rx(5000);
  SyncedPwmReceiver synced(5000, PwmSyncSource::input_rising_edge);
  const long before = allocations.load();
  std::int64_t sum = 0;
  for (int k = 0; k < 2000; ++k) {
    const auto v = static_cast<std::uint16_t>(1 + k % 1000);
    for (const PwmEdge& edge : tx.next_period(high_ticks_for_10bit(v, 5000))) {
      rx.on_edge(edge.tick, edge.level);
      synced.on_input_edge(edge.tick, edge.level);
    }
    rx.advance_to(tx.next_period_start_tick());
    sum += high_ticks_to_10bit(rx.high_ticks(), 5000) + duty_to_10bit(synced.duty());
  }
  EXPECT_EQ(allocations.load() - before, 0);
  EXPECT_GT(sum, 0);
}

TEST(EmulateNoAllocation, InputSignallerDoesNotAllocateAfterConstruction) {
  InputSignaller s{0, 1, 2};
  const long before = allocations.load();
  int steps = 0;
  for (int k = 0; k < 3000; ++k) {
    if (s.received(static_cast<std::uint16_t>(k % 5))) {
      ++steps;
      s.reset();
    }
  }
  EXPECT_EQ(allocations.load() - before, 0);
  EXPECT_GT(steps, 0);
}

}  // namespace
