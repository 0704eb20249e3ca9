// Disturbance sources are sampled inside the real-time step, so sample() must
// not touch the heap. This binary replaces global operator new to count every
// allocation while each kind of source is sampled.
#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#include "cadmus/model/disturbance/function_source.hpp"
#include "cadmus/model/disturbance/pulse_train.hpp"
#include "cadmus/model/disturbance/random_source.hpp"
#include "cadmus/model/disturbance/recorded_source.hpp"

namespace {
using cadmus::test::allocations;
}

namespace {

using namespace cadmus::model;
constexpr double h = 1e-3;

// Allocations made while sampling 10^4 steps, through the interface as an
// executive would; the checksum keeps the calls from being optimised away.
long allocations_while_sampling(DisturbanceSource& source) {
  const long before = allocations.load();
  double checksum = 0.0;
  for (std::int64_t k = -10; k < 10'000; ++k) checksum += source.sample(k);
  const long made = allocations.load() - before;
  EXPECT_TRUE(std::isfinite(checksum));
  return made;
}

TEST(DisturbanceNoAllocation, CounterSeesAnAllocation) {
  const long before = allocations.load();
  auto* p = new std::vector<double>(8);
  delete p;
  EXPECT_GE(allocations.load() - before, 2) << "the counting operator new is not in use";
}

TEST(DisturbanceNoAllocation, EverySourceSamplesWithoutAllocating) {
  FunctionSource wave([](double t) { return std::sin(t); }, h);
  PulseTrain pulses({.amplitude = 10, .period_s = 0.25, .duty = 0.4, .start_s = 0.1}, h);
  RecordedSource repeat(std::vector<double>{1, 2, 3}, {}, h, "r");
  RecordedSource hold(std::vector<double>{1, 2, 3}, {.end = RecordEnd::hold_last}, h, "r");
  RandomSource uniform({.minimum = -1, .maximum = 1}, h);
  RandomSource normal(
      {.distribution = RandomDistribution::normal, .mean = 0, .standard_deviation = 1}, h);
  RandomSource truncated({.distribution = RandomDistribution::truncated_normal,
                          .mean = 0,
                          .minimum = 1,
                          .maximum = 3,
                          .standard_deviation = 1},
                         h);
  for (DisturbanceSource* s : std::vector<DisturbanceSource*>{&wave, &pulses, &repeat, &hold,
                                                              &uniform, &normal, &truncated}) {
    EXPECT_EQ(allocations_while_sampling(*s), 0);
  }
}

}  // namespace
