// The free-running PWM receiver: exact recovery of the high time from generated
// PWM, and agreement with a tick-by-tick count for arbitrary edge sequences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>

#include "cadmus/emulate/pwm_generator.hpp"
#include "cadmus/emulate/pwm_receiver.hpp"
#include "cadmus/error.hpp"
#include "unit/emulate/test_pwm_reference.hpp"

namespace {

using namespace cadmus::emulate;
using cadmus::emulate::test::LineHistory;

TEST(PwmReceiver, LatchesTheHighTimeAtTheEndOfEachPeriod) {
  PwmReceiver rx(1000, 5000);
  EXPECT_EQ(rx.on_edge(5200, true), 0);
  EXPECT_EQ(rx.on_edge(5450, false), 0);
  EXPECT_EQ(rx.advance_to(5999), 0);
  EXPECT_EQ(rx.advance_to(6000), 1);
  EXPECT_EQ(rx.high_ticks(), 250);
  EXPECT_DOUBLE_EQ(rx.duty(), 0.25);
  EXPECT_EQ(rx.next_latch_tick(), 7000);
}

TEST(PwmReceiver, AnEdgeOnAPeriodEndBelongsToTheNextPeriod) {
  PwmReceiver rx(100);
  EXPECT_EQ(rx.on_edge(60, true), 0);
  EXPECT_EQ(rx.on_edge(100, false), 1);  // closes [0, 100) first: 40 high ticks
  EXPECT_EQ(rx.high_ticks(), 40);
  EXPECT_EQ(rx.advance_to(200), 1);
  EXPECT_EQ(rx.high_ticks(), 0);
}

TEST(PwmReceiver, EdgesBeforeTheStartOnlySetTheLevel) {
  PwmReceiver rx(100, 1000);
  rx.on_edge(10, true);
  EXPECT_EQ(rx.advance_to(1100), 1);
  EXPECT_EQ(rx.high_ticks(), 100);
}

TEST(PwmReceiver, ALongSilenceLatchesEveryPeriodAtOnce) {
  PwmReceiver rx(100);
  rx.on_edge(30, true);
  EXPECT_EQ(rx.advance_to(1050), 10);  // periods ending 100..1000
  EXPECT_EQ(rx.high_ticks(), 100);     // the latest one was high throughout
  EXPECT_EQ(rx.latches(), 10);
  EXPECT_EQ(rx.on_edge(1080, false), 0);
  EXPECT_EQ(rx.advance_to(1100), 1);
  EXPECT_EQ(rx.high_ticks(), 80);
}

TEST(PwmReceiver, AnEdgeFromThePastIsCountedAndIgnored) {
  PwmReceiver rx(100);
  rx.on_edge(50, true);
  rx.advance_to(70);
  EXPECT_EQ(rx.on_edge(60, false), 0);
  EXPECT_EQ(rx.out_of_order_edges(), 1);
  EXPECT_TRUE(rx.level());
  rx.advance_to(100);
  EXPECT_EQ(rx.high_ticks(), 50);
}

TEST(PwmReceiver, RejectsANonPositivePeriod) {
  EXPECT_THROW(PwmReceiver(0), cadmus::Error);
  EXPECT_THROW(PwmReceiver(-5), cadmus::Error);
}

// Generated PWM aligned with the receiver's periods: every latch is exactly
// the high time sent in that period, for any duty, 0 and 100 % included.
TEST(PwmReceiver, RecoversEveryRandomDutyOfAnAlignedGenerator) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::int64_t> period(1, 50'000);
  for (int c = 0; c < 200; ++c) {
    const std::int64_t p = period(rng);
    const std::int64_t start = static_cast<std::int64_t>(rng() % 100'000);
    std::uniform_int_distribution<std::int64_t> high(0, p);
    PwmGenerator tx(p, start);
    PwmReceiver rx(p, start);
    for (int k = 0; k < 50; ++k) {
      const std::int64_t h = high(rng);
      for (const PwmEdge& e : tx.next_period(h)) ASSERT_EQ(rx.on_edge(e.tick, e.level), 0);
      ASSERT_EQ(rx.advance_to(tx.next_period_start_tick()), 1);
      ASSERT_EQ(rx.high_ticks(), h) << "period " << p << " cycle " << k;
    }
  }
}

// Any window of one period over a signal of that period holds exactly its high
// time, so a receiver out of phase with the generator also recovers it exactly.
TEST(PwmReceiver, RecoversAConstantDutyAtAnyPhase) {
  std::mt19937_64 rng(12);
  std::uniform_int_distribution<std::int64_t> period(1, 20'000);
  for (int c = 0; c < 200; ++c) {
    const std::int64_t p = period(rng);
    std::int64_t h = std::uniform_int_distribution<std::int64_t>(0, p)(rng);
    if (c % 10 == 0) h = 0;  // the ends, where no edges arrive at all
    if (c % 10 == 1) h = p;
    const std::int64_t phase = std::uniform_int_distribution<std::int64_t>(0, p - 1)(rng);
    PwmGenerator tx(p, 0);
    PwmReceiver rx(p, phase);
    std::int64_t checked = 0;
    auto check_latches_until = [&](std::int64_t tick) {
      while (rx.next_latch_tick() <= tick) {
        rx.advance_to(rx.next_latch_tick());
        ASSERT_EQ(rx.high_ticks(), h) << "period " << p << " phase " << phase;
        ++checked;
      }
    };
    for (int k = 0; k < 30; ++k) {
      for (const PwmEdge& e : tx.next_period(h)) {
        check_latches_until(e.tick);
        rx.on_edge(e.tick, e.level);
      }
    }
    check_latches_until(tx.next_period_start_tick());  // the signal is defined up to here
    EXPECT_GE(checked, 29);
  }
}

// Arbitrary edges, long silences and edges on period ends, against a count
// made one tick at a time.
TEST(PwmReceiver, AgreesWithATickByTickCountForRandomEdges) {
  std::mt19937_64 rng(13);
  for (int c = 0; c < 100; ++c) {
    const std::int64_t p = std::uniform_int_distribution<std::int64_t>(1, 300)(rng);
    const std::int64_t start = std::uniform_int_distribution<std::int64_t>(0, 500)(rng);
    LineHistory line{(rng() & 1U) != 0, {}};
    std::int64_t t = 0;
    bool level = line.initial;
    for (int i = 0; i < 200; ++i) {
      const auto kind = rng() % 10;
      t += kind == 0 ? 0 : (kind == 1 ? 4 * p : static_cast<std::int64_t>(rng() % (p + 1)));
      if (kind == 2) t = start + ((t - start) / p + 1) * p;  // exactly on a period end
      level = !level;
      line.edges.push_back({t, level});
    }
    PwmReceiver rx(p, start, line.initial);
    // A second receiver sees only the edges: several periods may end between
    // two of them, and it must still hold the latest window's count.
    PwmReceiver lazy(p, start, line.initial);
    std::int64_t checked = 0;
    auto check_latches_until = [&](std::int64_t tick) {
      while (rx.next_latch_tick() <= tick) {
        const std::int64_t end = rx.next_latch_tick();
        ASSERT_EQ(rx.advance_to(end), 1);
        ASSERT_EQ(rx.high_ticks(), line.high_ticks(end - p, end)) << "window ending " << end;
        ++checked;
      }
    };
    for (const PwmEdge& e : line.edges) {
      check_latches_until(e.tick);
      ASSERT_EQ(rx.on_edge(e.tick, e.level), 0);
      lazy.on_edge(e.tick, e.level);
      ASSERT_EQ(lazy.latches(), rx.latches());
      ASSERT_EQ(lazy.high_ticks(), rx.high_ticks());
    }
    check_latches_until(t + 3 * p);
    EXPECT_EQ(rx.latches(), checked);
    EXPECT_EQ(rx.out_of_order_edges(), 0);
  }
}

}  // namespace
