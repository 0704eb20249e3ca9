// The revised encoder emulator: quantisation, even spreading, carrying of edges
// that do not fit, and a property test against a quadrature decoder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "cadmus/emulate/encoder_command.hpp"
#include "cadmus/emulate/encoder_emulator.hpp"
#include "cadmus/emulate/quadrature_decoder.hpp"
#include "cadmus/error.hpp"

namespace {

using namespace cadmus::emulate;
constexpr double two_pi = 2.0 * std::numbers::pi;

// A position inside count bin k, away from its edges by `fraction` of a bin, so
// that the expected count is known by construction, not by the same formula.
double position_in_bin(std::int64_t k, std::int64_t counts_per_rev, double fraction = 0.5) {
  return (static_cast<double>(k) + fraction) * two_pi / static_cast<double>(counts_per_rev);
}

std::vector<EncoderEdge> drain(EncoderEmulator& e) {
  std::vector<EncoderEdge> edges;
  while (auto edge = e.next_edge()) edges.push_back(*edge);
  return edges;
}

TEST(EncoderEmulator, TenThousandPulsesGiveFortyThousandCountsPerRevolution) {
  const EncoderEmulator e(10'000, 5000);
  EXPECT_EQ(e.counts_per_revolution(), 40'000);
  EXPECT_EQ(e.quantise(two_pi * 0.5 + 1e-9), 20'000);
  EXPECT_EQ(e.quantise(-two_pi + 1e-9), -40'000);
}

TEST(EncoderEmulator, QuantisationRoundsTowardMinusInfinityOnBothSides) {
  const EncoderEmulator e(1, 100);  // 4 counts per revolution: bins of pi/2
  const double bin = two_pi / 4;
  EXPECT_EQ(e.quantise(0.0), 0);
  EXPECT_EQ(e.quantise(0.25 * bin), 0);
  EXPECT_EQ(e.quantise(0.99 * bin), 0);
  EXPECT_EQ(e.quantise(1.01 * bin), 1);
  // Truncation would give 0 here and make bin 0 twice as wide.
  EXPECT_EQ(e.quantise(-0.25 * bin), -1);
  EXPECT_EQ(e.quantise(-0.99 * bin), -1);
  EXPECT_EQ(e.quantise(-1.01 * bin), -2);
}

TEST(EncoderEmulator, RejectsPositionsItCannotQuantiseAndKeepsTheTarget) {
  EncoderEmulator e(100, 1000);
  e.begin_period(position_in_bin(7, 400));
  EXPECT_EQ(e.target_count(), 7);
  e.begin_period(std::nan(""));
  e.begin_period(INFINITY);
  e.begin_period(1e300);
  EXPECT_EQ(e.target_count(), 7);
  EXPECT_EQ(e.rejected_positions(), 3);
  EXPECT_FALSE(e.quantise(std::nan("")).has_value());
}

TEST(EncoderEmulator, CountingUpWalksTheGrayCodeWithALeadingB) {
  EncoderEmulator e(1, 400);
  e.begin_period(position_in_bin(4, 4));
  const auto edges = drain(e);
  ASSERT_EQ(edges.size(), 4U);
  // c = 1, 2, 3, 0: A = c0 xor c1, B = c1, so AB = 10, 11, 01, 00: A leads.
  EXPECT_EQ(edges[0].levels, (QuadratureLevels{true, false}));
  EXPECT_EQ(edges[1].levels, (QuadratureLevels{true, true}));
  EXPECT_EQ(edges[2].levels, (QuadratureLevels{false, true}));
  EXPECT_EQ(edges[3].levels, (QuadratureLevels{false, false}));
}

TEST(EncoderEmulator, CountingDownWalksItBackward) {
  EncoderEmulator e(1, 400);
  e.begin_period(position_in_bin(-2, 4));
  const auto edges = drain(e);
  ASSERT_EQ(edges.size(), 2U);
  EXPECT_EQ(edges[0].levels, (QuadratureLevels{false, true}));  // c = -1 = 3
  EXPECT_EQ(edges[1].levels, (QuadratureLevels{true, true}));   // c = -2 = 2
  EXPECT_EQ(edges[1].count, -2);
  EXPECT_EQ(e.direction(), -1);
}

TEST(EncoderEmulator, EdgesAreSpreadEvenlyOverTheNominalPeriod) {
  EncoderEmulator e(100, 5000, 1, 0.0, 20'000);
  e.begin_period(position_in_bin(5, 400));
  EXPECT_EQ(e.delay_ticks(), 1000);
  const auto edges = drain(e);
  ASSERT_EQ(edges.size(), 5U);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    EXPECT_EQ(edges[i].tick, 20'000 + 1000 * static_cast<std::int64_t>(i + 1));
  }
  // 3 edges in 5000 ticks: the integer delay 1666 leaves the last at 4998.
  e.begin_period(position_in_bin(8, 400));
  EXPECT_EQ(e.period_start_tick(), 25'000);
  const auto three = drain(e);
  ASSERT_EQ(three.size(), 3U);
  EXPECT_EQ(three[0].tick, 25'000 + 1666);
  EXPECT_EQ(three[2].tick, 25'000 + 4998);
}

TEST(EncoderEmulator, ABurstBeyondTheEdgeRateIsCarriedNotLost) {
  EncoderEmulator e(100, 100, 10);  // at most 10 edges per period
  EXPECT_EQ(e.max_edges_per_period(), 10);
  const double pos = position_in_bin(25, 400);
  e.begin_period(pos);
  EXPECT_EQ(drain(e).size(), 10U);
  EXPECT_EQ(e.carried_edges(), 15);
  e.begin_period(pos);
  EXPECT_EQ(drain(e).size(), 10U);
  e.begin_period(pos);
  EXPECT_EQ(e.delay_ticks(), 20);
  EXPECT_EQ(drain(e).size(), 5U);
  EXPECT_EQ(e.carried_edges(), 0);
  EXPECT_EQ(e.period_end_count(), 25);
}

TEST(EncoderEmulator, APeriodCutShortCarriesTheEdgesThatDidNotFit) {
  EncoderEmulator e(100, 1000);
  e.begin_period(position_in_bin(10, 400), 450);  // delay 100: edges at 100..400 fit
  EXPECT_EQ(e.planned_edges(), 10);
  EXPECT_EQ(e.deliverable_edges(), 4);
  const auto first = drain(e);
  ASSERT_EQ(first.size(), 4U);
  EXPECT_EQ(first.back().tick, 400);
  EXPECT_EQ(e.carried_edges(), 6);
  // The next period starts when the cut-short one ended.
  e.begin_period(position_in_bin(10, 400));
  EXPECT_EQ(e.period_start_tick(), 450);
  EXPECT_EQ(e.delay_ticks(), 1000 / 6);
  EXPECT_EQ(drain(e).size(), 6U);
  EXPECT_EQ(e.period_end_count(), 10);
}

TEST(EncoderEmulator, AReversalNetsAgainstPendingEdges) {
  EncoderEmulator e(100, 100, 10);
  e.begin_period(position_in_bin(16, 400));
  (void)drain(e);
  EXPECT_EQ(e.carried_edges(), 6);
  // The shaft comes back by 4 counts: 6 owed up, 4 new down, 2 up remain.
  e.begin_period(position_in_bin(12, 400));
  EXPECT_EQ(e.direction(), 1);
  EXPECT_EQ(e.planned_edges(), 2);
  // And past the start: 12 emitted, target -3, so 15 down in two periods.
  (void)drain(e);
  e.begin_period(position_in_bin(-3, 400));
  EXPECT_EQ(e.direction(), -1);
  EXPECT_EQ(e.planned_edges(), 10);
  EXPECT_EQ(e.carried_edges(), -5);
}

TEST(EncoderEmulator, UnreadEdgesAreStillEmitted) {
  EncoderEmulator e(100, 1000);
  e.begin_period(position_in_bin(3, 400));
  ASSERT_TRUE(e.next_edge().has_value());
  EXPECT_EQ(e.unread_edges(), 2);
  e.begin_period(position_in_bin(3, 400));
  EXPECT_EQ(e.period_start_count(), 3);
  EXPECT_EQ(e.planned_edges(), 0);
  EXPECT_FALSE(e.next_edge().has_value());
}

TEST(EncoderEmulator, NextEdgeUntilStopsAtTheGivenTick) {
  EncoderEmulator e(100, 1000);
  e.begin_period(position_in_bin(4, 400));  // edges at 250, 500, 750, 1000
  EXPECT_FALSE(e.next_edge_until(249).has_value());
  EXPECT_EQ(e.next_edge_until(500)->tick, 250);
  EXPECT_EQ(e.next_edge_until(500)->tick, 500);
  EXPECT_FALSE(e.next_edge_until(500).has_value());
  EXPECT_EQ(e.next_edge_until(2000)->tick, 750);
}

TEST(EncoderEmulator, CommandWordDescribesThePeriod) {
  EncoderEmulator e(10'000, 5000);
  e.begin_period(position_in_bin(-40, 40'000));
  const EncoderCommand c = unpack_encoder_command(e.command_word());
  EXPECT_TRUE(c.count_down);
  EXPECT_EQ(c.edge_count, 40);
  EXPECT_EQ(c.delay_ticks, 125);
  e.begin_period(position_in_bin(-40, 40'000));
  EXPECT_EQ(e.command_word(), 0U);
}

TEST(EncoderEmulator, PerPeriodCapIsTheCommandWordCount) {
  const EncoderEmulator e(1000, 1'000'000);
  EXPECT_EQ(e.max_edges_per_period(), kMaxCommandEdges);
}

TEST(EncoderEmulator, BadConfigurationNamesTheParameter) {
  auto message_of = [](auto make) {
    try {
      make();
    } catch (const cadmus::Error& error) {
      EXPECT_EQ(error.code(), cadmus::ErrorCode::invalid_argument);
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message_of([] { EncoderEmulator(0, 100); }).find("pulses per revolution"),
            std::string::npos);
  EXPECT_NE(message_of([] { EncoderEmulator(10, 0); }).find("ticks per period"), std::string::npos);
  EXPECT_NE(message_of([] { EncoderEmulator(10, 100, 0); }).find("edge spacing"),
            std::string::npos);
  EXPECT_NE(message_of([] { EncoderEmulator(10, 100, 101); }).find("edge spacing"),
            std::string::npos);
  EXPECT_NE(message_of([] { EncoderEmulator(10, 100, 1, std::nan("")); }).find("initial position"),
            std::string::npos);
}

// ---------------------------------------------------------------------------
// Property test: random motion with bursts, reversals and cut-short periods;
// every edge goes through a decoder that knows nothing of the emulator.

struct Motion {
  std::mt19937_64 rng;
  std::int64_t count = 0;     // the true quantised position
  std::int64_t velocity = 0;  // counts per period
  std::int64_t cap = 1;

  void advance() {
    std::uniform_int_distribution<int> kind(0, 99);
    const int k = kind(rng);
    if (k < 50) {  // accelerate a little, up to beyond the edge rate
      std::uniform_int_distribution<std::int64_t> dv(-cap / 8 - 1, cap / 8 + 1);
      velocity = std::clamp(velocity + dv(rng), -(cap + cap / 5 + 1), cap + cap / 5 + 1);
    } else if (k < 60) {
      velocity = -velocity;  // reversal
    } else if (k < 70) {     // a jump faster than any period allows
      std::uniform_int_distribution<std::int64_t> jump(-5 * cap, 5 * cap);
      count += jump(rng);
    } else if (k < 80) {
      velocity = 0;
    }
    count += velocity;
  }
};

struct PropertyCase {
  std::int64_t pulses;
  std::int64_t ticks_per_period;
  std::int64_t spacing;
};

// Checks one period's edges and feeds them to the decoder; returns how many.
std::int64_t check_period_edges(EncoderEmulator& e, QuadratureDecoder& decoder,
                                std::int64_t& last_edge_tick, bool& have_last) {
  const std::int64_t start = e.period_start_tick();
  const std::int64_t end = start + std::min(e.ticks_per_period(), e.period_ticks_available());
  std::int64_t n = 0;
  while (auto edge = e.next_edge()) {
    ++n;
    // Evenly spread: edge i exactly i delays after the period's start.
    EXPECT_EQ(edge->tick, start + n * e.delay_ticks());
    EXPECT_LE(edge->tick, end) << "an edge beyond the period's end";
    if (have_last) {
      EXPECT_GE(edge->tick - last_edge_tick, e.min_edge_spacing_ticks());
    }
    last_edge_tick = edge->tick;
    have_last = true;
    EXPECT_EQ(decoder.on_edge(*edge), e.direction());
  }
  return n;
}

void run_property_case(std::uint64_t seed, const PropertyCase& pc, int periods) {
  SCOPED_TRACE(testing::Message() << "seed " << seed << " pulses " << pc.pulses << " T "
                                  << pc.ticks_per_period << " spacing " << pc.spacing);
  const std::int64_t n_rev = 4 * pc.pulses;
  Motion motion{std::mt19937_64(seed)};
  std::uniform_int_distribution<std::int64_t> initial(-5000, 5000);
  std::uniform_real_distribution<double> fraction(0.05, 0.95);
  motion.count = initial(motion.rng);
  const std::int64_t start_tick = initial(motion.rng) * 1000;

  EncoderEmulator e(pc.pulses, pc.ticks_per_period, pc.spacing,
                    position_in_bin(motion.count, n_rev, fraction(motion.rng)), start_tick);
  const std::int64_t cap = std::min(pc.ticks_per_period / pc.spacing, kMaxCommandEdges);
  ASSERT_EQ(e.max_edges_per_period(), cap);
  motion.cap = cap;
  QuadratureDecoder decoder(levels_for_count(motion.count), motion.count);

  std::uniform_int_distribution<int> late(0, 99);
  std::uniform_int_distribution<std::int64_t> short_len(0, pc.ticks_per_period - 1);
  std::uniform_int_distribution<std::int64_t> long_len(pc.ticks_per_period,
                                                       2 * pc.ticks_per_period);
  std::int64_t expected_start = start_tick;
  std::int64_t last_edge_tick = 0;
  bool have_last = false;
  int carried_periods = 0;
  int exact_periods = 0;

  auto one_period = [&](double position, std::int64_t available) {
    const std::int64_t owed = motion.count - decoder.count();
    e.begin_period(position, available);
    EXPECT_EQ(e.period_start_tick(), expected_start);
    expected_start += available;
    // The plan, derived from the rule: all that is owed, up to the cap.
    const std::int64_t planned = std::min(owed < 0 ? -owed : owed, cap);
    ASSERT_EQ(e.planned_edges(), planned);
    if (planned > 0) {
      ASSERT_EQ(e.delay_ticks(), pc.ticks_per_period / planned);
      EXPECT_EQ(e.deliverable_edges(), std::min(planned, available / e.delay_ticks()));
    }
    const EncoderCommand word = unpack_encoder_command(e.command_word());
    EXPECT_EQ(word.signed_edges(), e.direction() * planned);
    EXPECT_EQ(word.delay_ticks, std::min(e.delay_ticks(), kMaxCommandDelayTicks));

    const std::int64_t sent = check_period_edges(e, decoder, last_edge_tick, have_last);
    EXPECT_EQ(sent, e.deliverable_edges());
    // No count is ever lost: what the decoder saw plus what is owed is the truth.
    EXPECT_EQ(decoder.count() + e.carried_edges(), motion.count);
    if (e.carried_edges() == 0) {
      EXPECT_EQ(decoder.count(), motion.count);
      ++exact_periods;
    } else {
      ++carried_periods;
    }
  };

  for (int k = 0; k < periods; ++k) {
    motion.advance();
    const int l = late(motion.rng);
    const std::int64_t available =
        l < 70 ? pc.ticks_per_period : (l < 90 ? short_len(motion.rng) : long_len(motion.rng));
    one_period(position_in_bin(motion.count, n_rev, fraction(motion.rng)), available);
  }
  // Quiet periods deliver whatever is still owed, within a bound set by the cap.
  const std::int64_t owed = std::abs(e.carried_edges());
  const std::int64_t quiet = owed / cap + 2;
  for (std::int64_t k = 0; k < quiet; ++k) {
    one_period(position_in_bin(motion.count, n_rev, fraction(motion.rng)), pc.ticks_per_period);
  }
  EXPECT_EQ(e.carried_edges(), 0);
  EXPECT_EQ(decoder.count(), motion.count);
  EXPECT_EQ(decoder.illegal_transitions(), 0);
  EXPECT_EQ(e.rejected_positions(), 0);
  // Both regimes were exercised, or the test proves less than it claims.
  EXPECT_GT(carried_periods, periods / 20);
  EXPECT_GT(exact_periods, periods / 20);
}

TEST(EncoderEmulatorProperty, DecodedCountFollowsTheQuantisedPositionAndNeverLosesACount) {
  std::mt19937_64 pick(20100601);
  std::uniform_int_distribution<int> pulses_index(0, 4);
  const std::int64_t pulses[] = {1, 3, 250, 1024, 10'000};
  std::uniform_int_distribution<std::int64_t> period(1, 20'000);
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    PropertyCase pc{pulses[pulses_index(pick)], period(pick), 1};
    std::uniform_int_distribution<std::int64_t> spacing(
        1, std::min<std::int64_t>(pc.ticks_per_period, 25));
    pc.spacing = spacing(pick);
    run_property_case(seed, pc, 3000);
  }
}

TEST(EncoderEmulatorProperty, ThesisCncAxisAtFiveMegahertz) {
  // 10,000 pulses/rev and 1 ms at a 5 MHz core clock, as in listing B.19.
  run_property_case(99, PropertyCase{10'000, 5000, 1}, 5000);
}

}  // namespace
