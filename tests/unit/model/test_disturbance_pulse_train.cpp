// The pulse train: zero before its start, edges on the step indices the
// decimal times name, the duty fraction of every period, and its refusals.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/disturbance/pulse_train.hpp"
#include "test_disturbance_support.hpp"

namespace {

using cadmus::model::PulseTrain;
using cadmus::model::PulseTrainSpec;
constexpr double h = 1e-3;

TEST(PulseTrain, SpindleCuttingPulsesStartAtEightSeconds) {
  // thesis chapter 5: pulses of up to 10 N m switched on at t = 8 s. Here a
  // 0.25 s period at 40 % duty: on for steps [8000, 8100), off for [8100, 8250).
  PulseTrain p({.amplitude = 10.0, .period_s = 0.25, .duty = 0.4, .start_s = 8.0}, h);
  EXPECT_EQ(p.sample(0), 0.0);
  EXPECT_EQ(p.sample(7999), 0.0);
  EXPECT_EQ(p.sample(8000), 10.0);
  EXPECT_EQ(p.sample(8099), 10.0);
  EXPECT_EQ(p.sample(8100), 0.0);
  EXPECT_EQ(p.sample(8249), 0.0);
  EXPECT_EQ(p.sample(8250), 10.0);
  EXPECT_EQ(p.sample(8349), 10.0);
  EXPECT_EQ(p.sample(8350), 0.0);
  EXPECT_EQ(p.sample(-3), 0.0);
  EXPECT_EQ(p.sample(8000), p.sample(8000));  // re-sampling changes nothing
}

TEST(PulseTrain, EveryPeriodHasExactlyItsDutyInSteps) {
  // 0.1 s and 0.3 are not binary fractions; a naive floor(t / T) would miscount
  // some periods. 0.1 s at 1 ms is 100 steps, 30 of them on, for 10^4 periods.
  PulseTrain p({.amplitude = -2.5, .period_s = 0.1, .duty = 0.3, .start_s = 0.2}, h);
  for (std::int64_t k = 0; k < 200; ++k) ASSERT_EQ(p.sample(k), 0.0) << k;
  for (std::int64_t period = 0; period < 10'000; ++period) {
    const std::int64_t first = 200 + 100 * period;
    int on = 0;
    for (std::int64_t k = first; k < first + 100; ++k) on += p.sample(k) != 0.0;
    ASSERT_EQ(on, 30) << "period " << period;
    ASSERT_EQ(p.sample(first), -2.5) << "leading edge of period " << period;
    ASSERT_EQ(p.sample(first + 29), -2.5);
    ASSERT_EQ(p.sample(first + 30), 0.0) << "trailing edge of period " << period;
  }
}

TEST(PulseTrain, StartBetweenStepsTurnsOnAtTheNextStep) {
  // t = k h must reach the start: 10.5 ms -> first on step 11 (t = 11 ms).
  PulseTrain p({.amplitude = 1.0, .period_s = 0.004, .duty = 0.5, .start_s = 0.0105}, h);
  EXPECT_EQ(p.sample(10), 0.0);
  EXPECT_EQ(p.sample(11), 1.0);
  EXPECT_EQ(p.sample(12), 1.0);  // on while t < 10.5 + 2 = 12.5 ms
  EXPECT_EQ(p.sample(13), 0.0);
  EXPECT_EQ(p.sample(14), 0.0);
  EXPECT_EQ(p.sample(15), 1.0);  // next leading edge at 14.5 ms
}

TEST(PulseTrain, ZeroAndFullDuty) {
  PulseTrain never({.amplitude = 3.0, .period_s = 0.01, .duty = 0.0, .start_s = 0.0}, h);
  PulseTrain always({.amplitude = 3.0, .period_s = 0.01, .duty = 1.0, .start_s = 0.005}, h);
  for (std::int64_t k = 0; k < 1000; ++k) {
    ASSERT_EQ(never.sample(k), 0.0);
    ASSERT_EQ(always.sample(k), k >= 5 ? 3.0 : 0.0) << k;
  }
}

std::string refusal(const PulseTrainSpec& spec, double step_s = h) {
  return cadmus_test::invalid_argument_message([&] { PulseTrain p(spec, step_s); });
}

TEST(PulseTrain, RefusesImpossibleParameters) {
  EXPECT_EQ(refusal({.amplitude = 1, .period_s = 0.1, .duty = 1.2}),
            "pulse train: duty must be in [0, 1], got 1.2");
  EXPECT_EQ(refusal({.amplitude = 1, .period_s = 0.1, .duty = -0.1}),
            "pulse train: duty must be in [0, 1], got -0.1");
  EXPECT_EQ(refusal({.amplitude = 1, .period_s = 0.0, .duty = 0.5}),
            "pulse train: period must be positive, got 0 s");
  EXPECT_EQ(refusal({.amplitude = 1, .period_s = -1.0, .duty = 0.5}),
            "pulse train: period must be positive, got -1 s");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refusal({.amplitude = 1, .period_s = 0.1, .duty = nan}).find("duty"),
            std::string::npos);
  EXPECT_NE(refusal({.amplitude = nan, .period_s = 0.1, .duty = 0.5}).find("amplitude"),
            std::string::npos);
  EXPECT_NE(refusal({.amplitude = 1, .period_s = 0.1, .duty = 0.5}, 0.0).find("step"),
            std::string::npos);
}

}  // namespace
