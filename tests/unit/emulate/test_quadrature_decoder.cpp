// The quadrature decoder against the encoder's level table: legal steps count,
// both channels at once is an error that leaves the count alone.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "cadmus/emulate/quadrature_decoder.hpp"
#include "cadmus/emulate/quadrature_levels.hpp"

namespace {

using namespace cadmus::emulate;

TEST(QuadratureLevels, PhaseIsTheCountModuloFour) {
  for (std::int64_t c = -9; c <= 9; ++c) {
    EXPECT_EQ(phase_of(levels_for_count(c)), ((c % 4) + 4) % 4) << c;
  }
}

TEST(QuadratureDecoder, ALeadingBCountsUpAndTheReverseCountsDown) {
  QuadratureDecoder d;
  EXPECT_EQ(d.update({true, false}), 1);
  EXPECT_EQ(d.update({true, true}), 1);
  EXPECT_EQ(d.update({false, true}), 1);
  EXPECT_EQ(d.update({false, false}), 1);
  EXPECT_EQ(d.count(), 4);
  EXPECT_EQ(d.update({false, true}), -1);
  EXPECT_EQ(d.update({true, true}), -1);
  EXPECT_EQ(d.count(), 2);
  EXPECT_EQ(d.illegal_transitions(), 0);
}

TEST(QuadratureDecoder, NoChangeIsNoStep) {
  QuadratureDecoder d({true, true}, 10);
  EXPECT_EQ(d.update({true, true}), 0);
  EXPECT_EQ(d.count(), 10);
  EXPECT_EQ(d.illegal_transitions(), 0);
}

TEST(QuadratureDecoder, BothChannelsAtOnceIsCountedAndIgnored) {
  QuadratureDecoder d;
  EXPECT_EQ(d.update({true, true}), 0);  // 00 -> 11
  EXPECT_EQ(d.count(), 0);
  EXPECT_EQ(d.illegal_transitions(), 1);
  // The decoder follows the new levels: 11 -> 01 is a legal step up.
  EXPECT_EQ(d.update({false, true}), 1);
  EXPECT_EQ(d.update({true, false}), 0);  // 01 -> 10, illegal again
  EXPECT_EQ(d.illegal_transitions(), 2);
  EXPECT_EQ(d.count(), 1);
}

TEST(QuadratureDecoder, RandomWalkThroughTheLevelTableIsFollowedExactly) {
  std::mt19937_64 rng(7);
  std::int64_t c = -123;
  QuadratureDecoder d(levels_for_count(c), c);
  for (int i = 0; i < 100'000; ++i) {
    c += (rng() & 1U) ? 1 : -1;
    d.update(levels_for_count(c));
  }
  EXPECT_EQ(d.count(), c);
  EXPECT_EQ(d.illegal_transitions(), 0);
}

}  // namespace
