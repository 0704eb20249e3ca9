// Register encodings of docs/protocols.md: unsigned with offset and scale (the thesis's
// torques), signed, counter differences across the 2^16 wrap, float32 over two registers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cadmus_fw/encoding.h"

namespace {

// The thesis's torque registers: (raw - 512) x 0.0625 N m (listing B.11).
constexpr int32_t kOffset = 512;
constexpr double kScale = 0.0625;

TEST(EncodingUnsigned, ThesisTorqueDecodes) {
  EXPECT_EQ(cadmus_decode_unsigned(512, kOffset, kScale), 0.0);
  EXPECT_EQ(cadmus_decode_unsigned(528, kOffset, kScale), 1.0);
  EXPECT_EQ(cadmus_decode_unsigned(0, kOffset, kScale), -32.0);
  EXPECT_EQ(cadmus_decode_unsigned(1023, kOffset, kScale), 31.9375);
  EXPECT_EQ(cadmus_decode_unsigned(65535, kOffset, kScale), 4063.9375);
}

TEST(EncodingUnsigned, EncodesToTheNearestRawValue) {
  int sat = -1;
  EXPECT_EQ(cadmus_encode_unsigned(30.0, kOffset, kScale, &sat), 992);
  EXPECT_EQ(sat, 0);
  EXPECT_EQ(cadmus_encode_unsigned(-32.0, kOffset, kScale, &sat), 0);
  EXPECT_EQ(sat, 0);
  EXPECT_EQ(cadmus_encode_unsigned(0.031, kOffset, kScale, nullptr), 512);  // 512.496
  EXPECT_EQ(cadmus_encode_unsigned(0.03125, kOffset, kScale, nullptr), 513) << "half away from 0";
  EXPECT_EQ(cadmus_encode_unsigned(-0.03125, kOffset, kScale, nullptr), 512)
      << "rounding is of the raw value: 511.5 rounds up";
  EXPECT_EQ(cadmus_encode_unsigned(4063.9375, kOffset, kScale, &sat), 65535);
  EXPECT_EQ(sat, 0);
}

TEST(EncodingUnsigned, SaturatesAndSaysSo) {
  int sat = 0;
  EXPECT_EQ(cadmus_encode_unsigned(5000.0, kOffset, kScale, &sat), 65535);
  EXPECT_EQ(sat, 1);
  EXPECT_EQ(cadmus_encode_unsigned(-33.0, kOffset, kScale, &sat), 0);
  EXPECT_EQ(sat, 1);
  // raw -0.5 rounds to -1: out of range; raw -0.48 rounds to 0: in range.
  EXPECT_EQ(cadmus_encode_unsigned(-32.03125, kOffset, kScale, &sat), 0);
  EXPECT_EQ(sat, 1);
  EXPECT_EQ(cadmus_encode_unsigned(-32.03, kOffset, kScale, &sat), 0);
  EXPECT_EQ(sat, 0);
  EXPECT_EQ(cadmus_encode_unsigned(std::nan(""), kOffset, kScale, &sat), 512) << "NaN gives 0";
  EXPECT_EQ(sat, 1);
  EXPECT_EQ(cadmus_encode_unsigned(1.0, kOffset, 0.0, &sat), 512);
  EXPECT_EQ(sat, 1);
  EXPECT_EQ(cadmus_encode_unsigned(std::numeric_limits<double>::infinity(), 0, 1.0, &sat), 65535);
  EXPECT_EQ(sat, 1);
}

TEST(EncodingUnsigned, EveryRawValueSurvivesDecodeThenEncode) {
  // With an inexact scale the decoded value is within 1e-12 raw units of the integer,
  // far inside the 0.5 that rounding allows.
  for (double scale : {kScale, 0.001, -0.37}) {
    for (uint32_t raw = 0; raw <= 65535; ++raw) {
      const double v = cadmus_decode_unsigned(static_cast<uint16_t>(raw), kOffset, scale);
      int sat = 1;
      ASSERT_EQ(cadmus_encode_unsigned(v, kOffset, scale, &sat), raw) << scale;
      ASSERT_EQ(sat, 0);
    }
  }
}

TEST(EncodingSigned, TwosComplement) {
  EXPECT_EQ(cadmus_decode_signed(0xFFFF, 0.5), -0.5);
  EXPECT_EQ(cadmus_decode_signed(0x8000, 1.0), -32768.0);
  EXPECT_EQ(cadmus_decode_signed(0x7FFF, 1.0), 32767.0);
  EXPECT_EQ(cadmus_decode_signed(0x0001, 1e-4), 1e-4);
  EXPECT_EQ(cadmus_encode_signed(-1.0, 1.0, nullptr), 0xFFFF);
  EXPECT_EQ(cadmus_encode_signed(-32768.0, 1.0, nullptr), 0x8000);
  EXPECT_EQ(cadmus_encode_signed(-2.5, 1.0, nullptr), 0xFFFD) << "half away from zero: -3";
  EXPECT_EQ(cadmus_encode_signed(2.5, 1.0, nullptr), 3);
}

TEST(EncodingSigned, SaturatesAtBothEnds) {
  int sat = 0;
  EXPECT_EQ(cadmus_encode_signed(32767.4, 1.0, &sat), 0x7FFF);
  EXPECT_EQ(sat, 0);
  EXPECT_EQ(cadmus_encode_signed(32767.5, 1.0, &sat), 0x7FFF);
  EXPECT_EQ(sat, 1);
  EXPECT_EQ(cadmus_encode_signed(-32768.4, 1.0, &sat), 0x8000);
  EXPECT_EQ(sat, 0);
  EXPECT_EQ(cadmus_encode_signed(-32768.5, 1.0, &sat), 0x8000);
  EXPECT_EQ(sat, 1);
  EXPECT_EQ(cadmus_encode_signed(1e300, 1e-4, &sat), 0x7FFF);
  EXPECT_EQ(sat, 1);
  EXPECT_EQ(cadmus_encode_signed(std::nan(""), 1.0, &sat), 0);
  EXPECT_EQ(sat, 1);
}

TEST(EncodingSigned, EveryRawValueSurvivesDecodeThenEncode) {
  for (double scale : {1.0, 1e-4, -2.5e-3}) {
    for (uint32_t raw = 0; raw <= 65535; ++raw) {
      const double v = cadmus_decode_signed(static_cast<uint16_t>(raw), scale);
      ASSERT_EQ(cadmus_encode_signed(v, scale, nullptr), raw) << scale;
    }
  }
}

TEST(EncodingCounter, DifferencesWrapModulo65536) {
  EXPECT_EQ(cadmus_counter_difference(100, 50), 50);
  EXPECT_EQ(cadmus_counter_difference(50, 100), -50);
  EXPECT_EQ(cadmus_counter_difference(5, 65530), 11) << "forward across the wrap";
  EXPECT_EQ(cadmus_counter_difference(65530, 5), -11) << "backward across the wrap";
  EXPECT_EQ(cadmus_counter_difference(0, 0), 0);
  EXPECT_EQ(cadmus_counter_difference(32767, 0), 32767);
  EXPECT_EQ(cadmus_counter_difference(32768, 0), -32768) << "half a turn is ambiguous: negative";
  EXPECT_EQ(cadmus_counter_difference(0, 32768), -32768);
}

TEST(EncodingCounter, SummedDifferencesFollowTheTrueCount) {
  // A counter running forward 7 counts per period then back 3, across the wrap twice.
  int64_t truth = 65500, sum = 0;
  uint16_t last = static_cast<uint16_t>(truth);
  for (int k = 0; k < 40; ++k) {
    truth += k < 20 ? 7 : -3;
    const auto raw = static_cast<uint16_t>(truth & 0xFFFF);
    sum += cadmus_counter_difference(raw, last);
    last = raw;
  }
  EXPECT_EQ(sum, 20 * 7 - 20 * 3);
}

TEST(EncodingFloat32, HighHalfFirst) {
  uint16_t hi = 0, lo = 0;
  cadmus_encode_float32(3.14159274f, &hi, &lo);
  EXPECT_EQ(hi, 0x4049);
  EXPECT_EQ(lo, 0x0FDB);
  EXPECT_EQ(cadmus_decode_float32(0x4049, 0x0FDB), 3.14159274f);
  cadmus_encode_float32(1.0f, &hi, &lo);
  EXPECT_EQ(hi, 0x3F80);
  EXPECT_EQ(lo, 0x0000);
  EXPECT_EQ(cadmus_decode_float32(0xC000, 0x0000), -2.0f);
  EXPECT_EQ(cadmus_decode_float32(0x7F80, 0x0000), std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(cadmus_decode_float32(0x7FC0, 0x0000)));
}

TEST(EncodingFloat32, BitsSurviveBothWays) {
  for (uint32_t bits : {0x00000001u, 0x3EAAAAABu, 0x80000000u, 0xC2F6E979u, 0x7F7FFFFFu}) {
    uint16_t hi = 0, lo = 0;
    cadmus_encode_float32(cadmus_decode_float32(static_cast<uint16_t>(bits >> 16),
                                                static_cast<uint16_t>(bits & 0xFFFF)),
                          &hi, &lo);
    EXPECT_EQ((uint32_t{hi} << 16) | lo, bits);
  }
}

}  // namespace
