// The input signaller: a step is due once every receiver in use has received
// since the last step; others are ignored, repeats allowed, both counted.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "cadmus/emulate/input_signaller.hpp"
#include "cadmus/error.hpp"

namespace {

using namespace cadmus::emulate;

TEST(InputSignaller, CompleteOnlyWhenEveryReceiverInUseHasReceived) {
  InputSignaller s{3, 4, 5};  // the three CNC torque registers, say
  EXPECT_FALSE(s.complete());
  EXPECT_FALSE(s.received(4));
  EXPECT_FALSE(s.received(3));
  EXPECT_EQ(s.missing(), 1U);
  EXPECT_TRUE(s.received(5));
  EXPECT_TRUE(s.complete());
}

TEST(InputSignaller, ResetStartsTheNextStep) {
  InputSignaller s{0, 1};
  s.received(0);
  s.received(1);
  s.reset();
  EXPECT_FALSE(s.complete());
  EXPECT_FALSE(s.has_received(0));
  EXPECT_EQ(s.missing(), 2U);
  s.received(1);
  EXPECT_TRUE(s.received(0));
}

TEST(InputSignaller, AReceiverNotInUseIsCountedAndIgnored) {
  InputSignaller s{2};
  EXPECT_FALSE(s.received(1));
  EXPECT_FALSE(s.received(9));
  EXPECT_FALSE(s.received(65535));
  EXPECT_EQ(s.ignored_receipts(), 3);
  EXPECT_FALSE(s.in_use(1));
  EXPECT_FALSE(s.has_received(9));
  EXPECT_TRUE(s.received(2));
}

TEST(InputSignaller, ARepeatIsCountedAndDoesNotStandInForAMissingReceiver) {
  InputSignaller s{0, 1};
  s.received(0);
  EXPECT_FALSE(s.received(0));
  EXPECT_FALSE(s.received(0));
  EXPECT_EQ(s.repeated_receipts(), 2);
  EXPECT_FALSE(s.complete());
  EXPECT_TRUE(s.received(1));
  // After the set is complete and before the step, another write is a repeat.
  EXPECT_TRUE(s.received(1));
  EXPECT_EQ(s.repeated_receipts(), 3);
}

TEST(InputSignaller, BadConfigurationNamesTheProblem) {
  try {
    InputSignaller s{1, 7, 1};
    FAIL() << "a duplicate id was accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(e.code(), cadmus::ErrorCode::invalid_argument);
    EXPECT_NE(std::string(e.what()).find("id 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(InputSignaller(std::span<const std::uint16_t>{}), cadmus::Error);
}

// Random receipts over many steps: a step is due exactly when the last missing
// receiver arrives, counted by a set kept separately.
TEST(InputSignaller, RandomReceiptsTriggerExactlyWhenTheSetIsComplete) {
  std::mt19937_64 rng(41);
  const std::vector<std::uint16_t> ids{0, 2, 3, 7, 25};
  InputSignaller s(ids);
  std::int64_t ignored = 0;
  std::int64_t repeated = 0;
  int steps = 0;
  std::vector<bool> got(26, false);
  for (int i = 0; i < 100'000; ++i) {
    const auto id = static_cast<std::uint16_t>(rng() % 26);
    const bool used = id == 0 || id == 2 || id == 3 || id == 7 || id == 25;
    if (!used) {
      ++ignored;
    } else if (got[id]) {
      ++repeated;
    }
    if (used) got[id] = true;
    const bool all = got[0] && got[2] && got[3] && got[7] && got[25];
    ASSERT_EQ(s.received(id), all);
    if (all) {
      ++steps;
      s.reset();
      got.assign(26, false);
    }
  }
  EXPECT_EQ(s.ignored_receipts(), ignored);
  EXPECT_EQ(s.repeated_receipts(), repeated);
  EXPECT_GT(steps, 1000);
}

}  // namespace
