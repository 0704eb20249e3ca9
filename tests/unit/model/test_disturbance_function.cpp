// A disturbance given as a function of time: sampled at t = k h exactly as the
// product, never as an accumulated sum, and holding its callable's state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "cadmus/error.hpp"
#include "cadmus/model/disturbance/function_source.hpp"

namespace {

using cadmus::model::DisturbanceSource;
using cadmus::model::FunctionSource;

TEST(FunctionSource, SamplesTheFunctionAtStepTimesStepSize) {
  constexpr double h = 1e-3;
  const double amplitude_n = 250.0, frequency_hz = 2.5;
  FunctionSource wave(
      [=](double t) { return amplitude_n * std::sin(2 * std::numbers::pi * frequency_hz * t); }, h);
  EXPECT_EQ(wave.sample(0), 0.0);
  EXPECT_NEAR(wave.sample(100), amplitude_n, 1e-9);   // t = 0.1 s: a quarter period
  EXPECT_NEAR(wave.sample(300), -amplitude_n, 1e-9);  // t = 0.3 s: three quarters
  EXPECT_EQ(wave.sample(777), wave.sample(777));
}

TEST(FunctionSource, TimeIsTheProductNotASum) {
  // After 10^7 steps of 0.1 ms, a summed clock is off by about 1e-9 s; the
  // product k h is the correctly rounded 1000 s.
  constexpr double h = 1e-4;
  FunctionSource clock([](double t) { return t; }, h);
  constexpr std::int64_t k = 10'000'000;
  EXPECT_EQ(clock.sample(k), 1000.0);
  EXPECT_EQ(clock.time_s(k), 1000.0);
  double summed = 0.0;
  for (std::int64_t i = 0; i < k; ++i) summed += h;
  EXPECT_NE(summed, 1000.0) << "the drift this rule exists to avoid";
}

TEST(FunctionSource, WorksThroughTheInterface) {
  const double offset = 4.0;
  FunctionSource ramp([offset](double t) { return offset + 2.0 * t; }, 0.5);
  DisturbanceSource& source = ramp;
  EXPECT_EQ(source.sample(3), 7.0);
  EXPECT_EQ(source.step_s(), 0.5);
}

TEST(FunctionSource, RefusesABadStep) {
  auto zero = [](double) { return 0.0; };
  EXPECT_THROW(FunctionSource(zero, 0.0), cadmus::Error);
  EXPECT_THROW(FunctionSource(zero, -1e-3), cadmus::Error);
  EXPECT_THROW(FunctionSource(zero, std::nan("")), cadmus::Error);
}

}  // namespace
