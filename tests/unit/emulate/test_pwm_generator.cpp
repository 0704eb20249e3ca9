// The PWM generator: a rise at the period's start and a fall after the high
// time, and no edge where the line does not change.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "cadmus/emulate/pwm_generator.hpp"
#include "cadmus/error.hpp"

namespace {

using namespace cadmus::emulate;

std::vector<std::pair<std::int64_t, bool>> as_list(const PwmPeriodEdges& edges) {
  std::vector<std::pair<std::int64_t, bool>> out;
  for (const PwmEdge& e : edges) out.emplace_back(e.tick, e.level);
  return out;
}
using List = std::vector<std::pair<std::int64_t, bool>>;

TEST(PwmGenerator, RisesAtThePeriodStartAndFallsAfterTheHighTime) {
  PwmGenerator tx(1000, 200);
  EXPECT_EQ(as_list(tx.next_period(300)), (List{{200, true}, {500, false}}));
  EXPECT_EQ(tx.next_period_start_tick(), 1200);
  EXPECT_EQ(as_list(tx.next_period(999)), (List{{1200, true}, {2199, false}}));
  EXPECT_FALSE(tx.level());
}

TEST(PwmGenerator, OnlyRealChangesAreEdges) {
  PwmGenerator tx(100);
  EXPECT_EQ(as_list(tx.next_period(0)), List{});
  EXPECT_EQ(as_list(tx.next_period(100)), (List{{100, true}}));
  EXPECT_EQ(as_list(tx.next_period(100)), List{});
  EXPECT_EQ(as_list(tx.next_period(40)), (List{{340, false}}));
  EXPECT_EQ(as_list(tx.next_period(0)), List{});
  EXPECT_EQ(as_list(tx.next_period(100)), (List{{500, true}}));
  EXPECT_EQ(as_list(tx.next_period(0)), (List{{600, false}}));
}

TEST(PwmGenerator, ClampsTheHighTimeAndRoundsADuty) {
  PwmGenerator tx(100);
  EXPECT_EQ(as_list(tx.next_period(-5)), List{});
  EXPECT_EQ(as_list(tx.next_period(500)), (List{{100, true}}));
  EXPECT_EQ(as_list(tx.next_period_duty(0.254)), (List{{225, false}}));
  EXPECT_EQ(as_list(tx.next_period_duty(0.256)), (List{{300, true}, {326, false}}));
}

TEST(PwmGenerator, RejectsANonPositivePeriod) { EXPECT_THROW(PwmGenerator(0), cadmus::Error); }

}  // namespace
