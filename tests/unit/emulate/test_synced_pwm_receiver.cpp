// The synchronised PWM receiver: one window and one step trigger per sync, the
// high time in the window exactly, with a sync line or the input's rising edge.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "cadmus/emulate/pwm_generator.hpp"
#include "cadmus/emulate/synced_pwm_receiver.hpp"
#include "cadmus/error.hpp"
#include "unit/emulate/test_pwm_reference.hpp"

namespace {

using namespace cadmus::emulate;
using cadmus::emulate::test::LineHistory;

TEST(SyncedPwmReceiver, AFallingSyncOpensAWindowThatLatchesOnePeriodLater) {
  SyncedPwmReceiver rx(1000, PwmSyncSource::sync_line_falling_edge);
  rx.on_input_edge(100, true);  // before the window: not counted
  EXPECT_FALSE(rx.on_sync_edge(500, false));
  EXPECT_TRUE(rx.window_open());
  EXPECT_EQ(rx.window_end_tick(), 1500);
  rx.on_input_edge(900, false);
  EXPECT_FALSE(rx.advance_to(1499));
  EXPECT_TRUE(rx.advance_to(1500));
  EXPECT_EQ(rx.high_ticks(), 400);  // [500, 900)
  EXPECT_DOUBLE_EQ(rx.duty(), 0.4);
  EXPECT_FALSE(rx.advance_to(5000));  // the time until the next sync is ignored
  EXPECT_EQ(rx.latches(), 1);
}

TEST(SyncedPwmReceiver, ARisingSyncLineDoesNotSync) {
  SyncedPwmReceiver rx(100, PwmSyncSource::sync_line_falling_edge, false, false);
  rx.on_sync_edge(10, true);
  EXPECT_FALSE(rx.window_open());
  rx.on_sync_edge(20, false);
  EXPECT_TRUE(rx.window_open());
}

TEST(SyncedPwmReceiver, ASyncInsideAnOpenWindowIsCountedAndIgnored) {
  SyncedPwmReceiver rx(100, PwmSyncSource::sync_line_falling_edge);
  rx.on_sync_edge(0, false);
  rx.on_sync_edge(30, true);
  rx.on_sync_edge(50, false);
  EXPECT_EQ(rx.ignored_syncs(), 1);
  EXPECT_EQ(rx.window_end_tick(), 100);
  EXPECT_TRUE(rx.advance_to(100));
  EXPECT_EQ(rx.latches(), 1);
}

TEST(SyncedPwmReceiver, ASyncExactlyAtTheWindowEndLatchesThenReopens) {
  SyncedPwmReceiver rx(100, PwmSyncSource::sync_line_falling_edge, true);
  rx.on_sync_edge(0, false);
  rx.on_sync_edge(50, true);
  EXPECT_TRUE(rx.on_sync_edge(100, false));
  EXPECT_EQ(rx.high_ticks(), 100);
  EXPECT_TRUE(rx.window_open());
  EXPECT_EQ(rx.window_end_tick(), 200);
  EXPECT_EQ(rx.ignored_syncs(), 0);
}

TEST(SyncedPwmReceiver, SyncLineEdgesAreIgnoredWhenTheInputSyncs) {
  SyncedPwmReceiver rx(100, PwmSyncSource::input_rising_edge);
  EXPECT_FALSE(rx.on_sync_edge(0, false));
  EXPECT_FALSE(rx.window_open());
  EXPECT_EQ(rx.ignored_syncs(), 1);
}

TEST(SyncedPwmReceiver, ZeroAndFullDutyNeverTriggerWithoutASyncLine) {
  for (const std::int64_t h : {std::int64_t{0}, std::int64_t{100}}) {
    SyncedPwmReceiver rx(100, PwmSyncSource::input_rising_edge, h == 100);
    PwmGenerator tx(100, 0, h == 100);
    for (int k = 0; k < 10; ++k) {
      for (const PwmEdge& e : tx.next_period(h)) EXPECT_FALSE(rx.on_input_edge(e.tick, e.level));
    }
    EXPECT_FALSE(rx.advance_to(tx.next_period_start_tick()));
    EXPECT_EQ(rx.latches(), 0);
  }
}

TEST(SyncedPwmReceiver, AnEdgeFromThePastIsCountedAndIgnored) {
  SyncedPwmReceiver rx(100, PwmSyncSource::sync_line_falling_edge);
  rx.on_sync_edge(50, false);
  EXPECT_FALSE(rx.on_input_edge(40, true));
  EXPECT_EQ(rx.out_of_order_edges(), 1);
  EXPECT_TRUE(rx.advance_to(150));
  EXPECT_EQ(rx.high_ticks(), 0);
}

TEST(SyncedPwmReceiver, RejectsANonPositivePeriod) {
  EXPECT_THROW(SyncedPwmReceiver(0, PwmSyncSource::input_rising_edge), cadmus::Error);
}

// A controller that sends one pulse per command with a sync line falling at
// its start, then idles for a random time: every sync triggers exactly once,
// at the window's end, with exactly the high time that was sent.
TEST(SyncedPwmReceiver, SyncLineRecoversEveryRandomPulseAndTriggersOncePerSync) {
  std::mt19937_64 rng(21);
  for (int c = 0; c < 100; ++c) {
    const std::int64_t p = std::uniform_int_distribution<std::int64_t>(1, 20'000)(rng);
    SyncedPwmReceiver rx(p, PwmSyncSource::sync_line_falling_edge);
    std::int64_t t = std::uniform_int_distribution<std::int64_t>(0, 10'000)(rng);
    int triggers = 0;
    const int syncs = 50;
    for (int k = 0; k < syncs; ++k) {
      const std::int64_t h = std::uniform_int_distribution<std::int64_t>(0, p)(rng);
      // The sync line rises some time before, then falls at the pulse's start.
      if (rx.on_sync_edge(t - std::min<std::int64_t>(t, 1), true)) ++triggers;
      if (rx.on_sync_edge(t, false)) ++triggers;
      PwmGenerator tx(p, t, false);  // the input idles low between pulses
      for (const PwmEdge& e : tx.next_period(h)) {
        ASSERT_FALSE(rx.on_input_edge(e.tick, e.level));
      }
      ASSERT_FALSE(rx.advance_to(t + p - 1));
      ASSERT_TRUE(rx.advance_to(t + p)) << "no trigger at the window's end";
      ++triggers;
      ASSERT_EQ(rx.high_ticks(), h) << "period " << p << " pulse " << k;
      // The line goes low (if it was high) and idles, 0 to 2 periods.
      rx.on_input_edge(t + p, false);
      t += p + std::uniform_int_distribution<std::int64_t>(0, 2 * p)(rng);
    }
    EXPECT_EQ(triggers, syncs);
    EXPECT_EQ(rx.accepted_syncs(), syncs);
    EXPECT_EQ(rx.latches(), syncs);
    EXPECT_EQ(rx.ignored_syncs(), 0);
  }
}

// Free-running PWM with 0 < duty < 100 % and no sync line: the rising edges
// sync back to back, each period triggers once with its own high time.
TEST(SyncedPwmReceiver, InputRisingEdgeSyncsContinuousPwm) {
  std::mt19937_64 rng(22);
  for (int c = 0; c < 100; ++c) {
    const std::int64_t p = std::uniform_int_distribution<std::int64_t>(2, 20'000)(rng);
    SyncedPwmReceiver rx(p, PwmSyncSource::input_rising_edge);
    PwmGenerator tx(p, std::uniform_int_distribution<std::int64_t>(0, 10'000)(rng));
    std::vector<std::int64_t> sent;
    std::vector<std::int64_t> received;
    for (int k = 0; k < 60; ++k) {
      const std::int64_t h = std::uniform_int_distribution<std::int64_t>(1, p - 1)(rng);
      sent.push_back(h);
      for (const PwmEdge& e : tx.next_period(h)) {
        if (rx.on_input_edge(e.tick, e.level)) received.push_back(rx.high_ticks());
      }
    }
    if (rx.advance_to(tx.next_period_start_tick())) received.push_back(rx.high_ticks());
    EXPECT_EQ(received, sent) << "period " << p;
    EXPECT_EQ(rx.latches(), static_cast<std::int64_t>(sent.size()));
    EXPECT_EQ(rx.ignored_syncs(), 0);
  }
}

// Arbitrary input edges and syncs (some inside open windows) against a count
// made one tick at a time: each accepted sync's window, and only those.
TEST(SyncedPwmReceiver, AgreesWithATickByTickCountForRandomEdgesAndSyncs) {
  std::mt19937_64 rng(23);
  for (int c = 0; c < 100; ++c) {
    const std::int64_t p = std::uniform_int_distribution<std::int64_t>(1, 200)(rng);
    LineHistory input{(rng() & 1U) != 0, {}};
    SyncedPwmReceiver rx(p, PwmSyncSource::sync_line_falling_edge, input.initial);
    // Events in time order; a sync is a fall of the sync line (rise, then fall).
    struct Event {
      std::int64_t tick;
      bool sync;
      bool level;
    };
    std::vector<Event> events;
    std::int64_t t = 0;
    bool level = input.initial;
    for (int i = 0; i < 300; ++i) {
      t += static_cast<std::int64_t>(rng() % (p + 2));
      if (rng() % 4 == 0) {
        events.push_back({t, true, true});
        events.push_back({t, true, false});
      } else {
        level = !level;
        input.edges.push_back({t, level});
        events.push_back({t, false, level});
      }
    }
    std::vector<std::int64_t> expected_windows;  // start ticks of accepted syncs
    std::int64_t open_until = INT64_MIN;
    int triggers = 0;
    for (const Event& e : events) {
      // The window's end is checked at the exact tick, before anything at it.
      if (rx.window_open() && rx.window_end_tick() <= e.tick) {
        const std::int64_t end = rx.window_end_tick();
        ASSERT_TRUE(rx.advance_to(end));
        ++triggers;
        ASSERT_EQ(rx.high_ticks(), input.high_ticks(end - p, end));
      }
      if (e.sync) {
        ASSERT_FALSE(rx.on_sync_edge(e.tick, e.level));
        if (!e.level && e.tick >= open_until) {
          expected_windows.push_back(e.tick);
          open_until = e.tick + p;
        }
      } else {
        ASSERT_FALSE(rx.on_input_edge(e.tick, e.level));
      }
    }
    if (rx.advance_to(t + p)) ++triggers;
    EXPECT_EQ(rx.accepted_syncs(), static_cast<std::int64_t>(expected_windows.size()));
    EXPECT_EQ(triggers, static_cast<int>(expected_windows.size()));
    EXPECT_EQ(rx.latches(), triggers);
  }
}

}  // namespace
