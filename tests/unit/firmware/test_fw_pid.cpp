// The discrete PID of cadmus_fw/pid.h against hand-computed sequences. Every number is
// a binary fraction, so the arithmetic is exact and the values are compared exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cadmus_fw/pid.h"

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

cadmus_pid make(double kp, double ki, double kd, double t, double tf = 0.0, double lo = -kInf,
                double hi = kInf) {
  cadmus_pid pid{};
  const cadmus_pid_params p{kp, ki, kd, t, tf, lo, hi};
  EXPECT_EQ(cadmus_pid_init(&pid, &p), CADMUS_OK);
  return pid;
}

TEST(Pid, ProportionalOnly) {
  cadmus_pid pid = make(2.0, 0.0, 0.0, 0.125);
  EXPECT_EQ(cadmus_pid_update(&pid, 1.0, 0.25), 1.5);
  EXPECT_EQ(cadmus_pid_update(&pid, -1.0, 0.25), -2.5);
}

TEST(Pid, IntegralIncludesTheCurrentError) {
  // kp 1, ki 2, T 0.5: I grows by ki T e = 1 per sample, starting with the first.
  cadmus_pid pid = make(1.0, 2.0, 0.0, 0.5);
  EXPECT_EQ(cadmus_pid_update(&pid, 1.0, 0.0), 2.0);
  EXPECT_EQ(cadmus_pid_update(&pid, 1.0, 0.0), 3.0);
  EXPECT_EQ(cadmus_pid_update(&pid, 1.0, 0.0), 4.0);
  EXPECT_EQ(pid.integral, 3.0);
  EXPECT_EQ(cadmus_pid_update(&pid, 0.0, 0.5), 2.0);  // e -0.5: I = 3 - 0.5, P = -0.5
}

TEST(Pid, DerivativeActsOnTheMeasurement) {
  // kd 0.5, T 0.125: y = 0, 0.125, 0.375 gives dy/dt = (first: 0), 1, 2.
  cadmus_pid pid = make(0.0, 0.0, 0.5, 0.125);
  EXPECT_EQ(cadmus_pid_update(&pid, 0.0, 0.0), 0.0);
  EXPECT_EQ(cadmus_pid_update(&pid, 0.0, 0.125), -0.5);
  EXPECT_EQ(cadmus_pid_update(&pid, 0.0, 0.375), -1.0);
}

TEST(Pid, SetpointStepGivesNoDerivativeKick) {
  cadmus_pid pid = make(0.0, 0.0, 4.0, 0.125);
  EXPECT_EQ(cadmus_pid_update(&pid, 0.0, 1.0), 0.0);
  EXPECT_EQ(cadmus_pid_update(&pid, 10.0, 1.0), 0.0);
}

TEST(Pid, FirstOrderDerivativeFilter) {
  // T 0.125, Tf 0.375: D moves T / (Tf + T) = 1/4 of the way to dy/dt each sample.
  // y = 0, 0.125, 0.125, 0.125: dy/dt = 0, 1, 0, 0; D = 0, 1/4, 3/16, 9/64.
  cadmus_pid pid = make(0.0, 0.0, 1.0, 0.125, 0.375);
  EXPECT_EQ(cadmus_pid_update(&pid, 0.0, 0.0), 0.0);
  EXPECT_EQ(cadmus_pid_update(&pid, 0.0, 0.125), -0.25);
  EXPECT_EQ(cadmus_pid_update(&pid, 0.0, 0.125), -0.1875);
  EXPECT_EQ(cadmus_pid_update(&pid, 0.0, 0.125), -0.140625);
}

TEST(Pid, OutputIsClampedAndTheIntegralDoesNotWindUp) {
  // kp 1, ki 4, T 0.25 (ki T = 1), limits -2 .. 2.
  cadmus_pid pid = make(1.0, 4.0, 0.0, 0.25, 0.0, -2.0, 2.0);
  EXPECT_EQ(cadmus_pid_update(&pid, 1.0, 0.0), 2.0);  // 1 + I 1, exactly at the limit
  EXPECT_EQ(pid.integral, 1.0);
  EXPECT_EQ(cadmus_pid_update(&pid, 1.0, 0.0), 2.0);  // 1 + 2 > 2: I held at 1
  EXPECT_EQ(cadmus_pid_update(&pid, 1.0, 0.0), 2.0);
  EXPECT_EQ(pid.integral, 1.0);
  // The error reverses: the output follows at once (a wound-up I of 3 would give +1).
  EXPECT_EQ(cadmus_pid_update(&pid, -1.0, 0.0), -1.0);  // -1 + I 0
  EXPECT_EQ(cadmus_pid_update(&pid, -1.0, 0.0), -2.0);  // -1 + I -1
  EXPECT_EQ(cadmus_pid_update(&pid, -1.0, 0.0), -2.0);  // -1 - 2 < -2: I held at -1
  EXPECT_EQ(pid.integral, -1.0);
}

TEST(Pid, IntegratingBackFromBeyondALimitIsAllowed) {
  // kp 8 with ki T = 1: a big positive P keeps the output beyond 2 while e is positive,
  // and a negative increment (here through the sign of ki) must still be taken.
  cadmus_pid pid = make(8.0, -4.0, 0.0, 0.25, 0.0, -2.0, 2.0);
  EXPECT_EQ(cadmus_pid_update(&pid, 1.0, 0.0), 2.0);  // 8 - 1 = 7 > 2, increment -1 < 0
  EXPECT_EQ(pid.integral, -1.0);
}

TEST(Pid, ResetForgetsEverything) {
  cadmus_pid pid = make(1.0, 1.0, 1.0, 0.5);
  cadmus_pid_update(&pid, 1.0, 0.0);
  cadmus_pid_update(&pid, 1.0, 0.5);
  cadmus_pid_reset(&pid);
  EXPECT_EQ(pid.integral, 0.0);
  EXPECT_EQ(pid.derivative, 0.0);
  EXPECT_EQ(pid.started, 0);
  EXPECT_EQ(cadmus_pid_update(&pid, 1.0, 0.5), 0.75) << "P 0.5 + I 0.25, no derivative";
}

TEST(Pid, BadParametersAreRefused) {
  cadmus_pid pid{};
  const double nan = std::nan("");
  const cadmus_pid_params bad[] = {{1, 0, 0, 0.0, 0, -1, 1},   {1, 0, 0, -0.1, 0, -1, 1},
                                   {nan, 0, 0, 0.1, 0, -1, 1}, {1, kInf, 0, 0.1, 0, -1, 1},
                                   {1, 0, nan, 0.1, 0, -1, 1}, {1, 0, 0, 0.1, -0.01, -1, 1},
                                   {1, 0, 0, 0.1, 0, 1, 1},    {1, 0, 0, 0.1, 0, 2, 1},
                                   {1, 0, 0, 0.1, 0, nan, 1},  {1, 0, 0, kInf, 0, -1, 1}};
  for (const cadmus_pid_params& p : bad) EXPECT_EQ(cadmus_pid_init(&pid, &p), CADMUS_E_ARG);
  const cadmus_pid_params unlimited{1, 0, 0, 0.1, 0, -kInf, kInf};
  EXPECT_EQ(cadmus_pid_init(&pid, &unlimited), CADMUS_OK);
}

}  // namespace
