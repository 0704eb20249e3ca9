// The encoder core's 32-bit command word: layout, saturation with carry, and
// round trips over random fields.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "cadmus/emulate/encoder_command.hpp"

namespace {

using namespace cadmus::emulate;

TEST(EncoderCommand, LayoutIsDirectionCountDelayFromTheTopBit) {
  // 3 edges down, 1000 ticks apart: 1 | 000 0000 0000 0011 | 0000 0011 1110 1000.
  EXPECT_EQ(pack_encoder_command(-3, 1000).word, 0x8003'03E8U);
  EXPECT_EQ(pack_encoder_command(3, 1000).word, 0x0003'03E8U);
  EXPECT_EQ(pack_encoder_command(kMaxCommandEdges, kMaxCommandDelayTicks).word, 0x7FFF'FFFFU);
  EXPECT_EQ(pack_encoder_command(-kMaxCommandEdges, 0).word, 0xFFFF'0000U);
}

TEST(EncoderCommand, ZeroCountPacksWithoutDirection) {
  EXPECT_EQ(pack_encoder_command(0, 0).word, 0U);
  EXPECT_EQ(pack_encoder_command(0, 77).word, 77U);
}

TEST(EncoderCommand, CountSaturatesAndTheRestIsCarriedWithItsSign) {
  const auto up = pack_encoder_command(40'000, 10);
  EXPECT_EQ(unpack_encoder_command(up.word).edge_count, kMaxCommandEdges);
  EXPECT_EQ(up.carried_edges, 40'000 - kMaxCommandEdges);
  const auto down = pack_encoder_command(-40'000, 10);
  EXPECT_EQ(unpack_encoder_command(down.word).signed_edges(), -kMaxCommandEdges);
  EXPECT_EQ(down.carried_edges, -(40'000 - kMaxCommandEdges));
  const auto extreme = pack_encoder_command(INT64_MIN, 10);
  EXPECT_EQ(extreme.carried_edges, INT64_MIN + kMaxCommandEdges);
}

TEST(EncoderCommand, DelaySaturatesIntoSixteenBits) {
  const auto high = pack_encoder_command(1, 70'000);
  EXPECT_TRUE(high.delay_clamped);
  EXPECT_EQ(unpack_encoder_command(high.word).delay_ticks, kMaxCommandDelayTicks);
  const auto low = pack_encoder_command(1, -5);
  EXPECT_TRUE(low.delay_clamped);
  EXPECT_EQ(unpack_encoder_command(low.word).delay_ticks, 0);
  // A delay never spills into the count field.
  EXPECT_EQ(unpack_encoder_command(high.word).edge_count, 1);
  EXPECT_FALSE(pack_encoder_command(1, 65'535).delay_clamped);
}

TEST(EncoderCommand, RandomFieldsRoundTrip) {
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<std::int64_t> count(-kMaxCommandEdges, kMaxCommandEdges);
  std::uniform_int_distribution<std::int64_t> delay(0, kMaxCommandDelayTicks);
  for (int i = 0; i < 100'000; ++i) {
    const std::int64_t c = count(rng);
    const std::int64_t d = delay(rng);
    const auto packed = pack_encoder_command(c, d);
    EXPECT_EQ(packed.carried_edges, 0);
    EXPECT_FALSE(packed.delay_clamped);
    const EncoderCommand u = unpack_encoder_command(packed.word);
    ASSERT_EQ(u.signed_edges(), c);
    ASSERT_EQ(u.delay_ticks, d);
  }
}

TEST(EncoderCommand, RandomWordsRoundTrip) {
  std::mt19937_64 rng(43);
  for (int i = 0; i < 100'000; ++i) {
    auto word = static_cast<std::uint32_t>(rng());
    const EncoderCommand u = unpack_encoder_command(word);
    // A down command with no edges has no canonical word; zero it for the check.
    if (u.edge_count == 0) word &= ~kCommandDirectionBit;
    ASSERT_EQ(pack_encoder_command(u.signed_edges(), u.delay_ticks).word, word);
  }
}

}  // namespace
