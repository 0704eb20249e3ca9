// The fixed-point spindle solver core: bit-exact against its C++ model over long
// random torque sequences through every part of the envelope and both directions,
// and within the stated bound of the double-precision plant over the thesis's 20 s
// run under 30 N m (Table 5.1), whose RMS and maximum errors it prints.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>

#include "Vspindle_solver.h"
#include "clocked.hpp"
#include "spindle_coefficients.hpp"
#include "spindle_double_plant.hpp"
#include "spindle_fixed_model.hpp"

namespace {

using namespace cadmus::hw;
namespace k = cadmus::hw::spindle;

std::int64_t sign_extend(std::uint64_t v, int bits) {
  const std::uint64_t m = std::uint64_t{1} << (bits - 1);
  v &= (bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1);
  return static_cast<std::int64_t>((v ^ m) - m);
}

struct SolverBench {
  Clocked<Vspindle_solver> dut;
  std::int64_t latency = 0, busy = 0;  // ticks of the last step: to done, to ready

  void step(std::int64_t cmd, std::int64_t load) {
    while (!dut.m->ready) dut.tick();
    dut.m->torque_cmd = static_cast<std::uint32_t>(cmd) & 0x7FFFFFF;
    dut.m->torque_load = static_cast<std::uint32_t>(load) & 0x7FFFFFF;
    dut.m->step = 1;
    const std::int64_t t0 = dut.tick();
    dut.m->step = 0;
    while (!dut.m->done) dut.tick();
    latency = dut.ticks - t0;
    while (!dut.m->ready) dut.tick();
    busy = dut.ticks - t0;
  }
  [[nodiscard]] std::int64_t omega() const { return sign_extend(dut.m->omega, 44); }
  [[nodiscard]] std::int64_t theta() const { return static_cast<std::int64_t>(dut.m->theta); }
  [[nodiscard]] std::int64_t torque() const { return sign_extend(dut.m->torque_motor, 27); }
};

constexpr std::int64_t kStep = std::int64_t{1} << 16;  // one command step of torque

TEST(HwSpindleSolver, BitExactAgainstTheFixedPointModel) {
  SolverBench bench;
  SpindleFixedModel model;
  std::mt19937_64 rng(51);
  std::uniform_int_distribution<std::int64_t> fine(-1023 * kStep, 1023 * kStep);
  std::uniform_int_distribution<int> pick(0, 99);
  std::int64_t max_latency = 0, max_busy = 0, above_rated = 0, above_peak_cmd = 0;
  std::int64_t cmd = 0;
  for (int k = 0; k < 60000; ++k) {
    // Phases: full torque up to the envelope's constant-power part and near its end,
    // full reverse through zero to negative speeds, then random.
    if (k < 15000) cmd = 511 * kStep;
    else if (k < 30000) cmd = -512 * kStep;
    else if (pick(rng) < 5) cmd = fine(rng);
    const std::int64_t load = k % 97 < 40 ? 146 * kStep + 19 : 0;
    bench.step(cmd, load);
    model.step(cmd, load);
    ASSERT_EQ(bench.torque(), model.torque_motor_raw()) << "step " << k;
    ASSERT_EQ(bench.omega(), model.omega_raw()) << "step " << k;
    ASSERT_EQ(bench.theta(), model.theta_raw()) << "step " << k;
    max_latency = std::max(max_latency, bench.latency);
    max_busy = std::max(max_busy, bench.busy);
    if (std::abs(model.omega_raw()) > k::kWRated) ++above_rated;
    if (std::abs(model.torque_motor_raw()) < std::abs(cmd)) ++above_peak_cmd;
  }
  EXPECT_GT(above_rated, 10000) << "the constant-power part was exercised";
  EXPECT_GT(above_peak_cmd, 10000) << "the saturation was exercised";
  EXPECT_EQ(bench.dut.m->missed_steps, 0);
  std::printf("solver step: %lld ticks to the new state, %lld until ready for the next\n",
              static_cast<long long>(max_latency), static_cast<long long>(max_busy));
  EXPECT_LE(max_latency, 9);
}

TEST(HwSpindleSolver, AStepWhileBusyIsCountedNotTaken) {
  SolverBench bench;
  bench.step(511 * kStep, 0);
  bench.dut.m->step = 1;  // now, and for the next ticks while it is busy
  for (int i = 0; i < 4; ++i) bench.dut.tick();
  bench.dut.m->step = 0;
  while (!bench.dut.m->ready) bench.dut.tick();
  EXPECT_EQ(bench.dut.m->steps, 2u);
  EXPECT_EQ(bench.dut.m->missed_steps, 3);
}

// Thesis 5.3 and Table 5.1: 30 N m held for 20 s, against the double-precision plant.
TEST(HwSpindleSolver, ThirtyNewtonMetresForTwentySecondsWithinTheBound) {
  SolverBench bench;
  SpindleDoublePlant plant;
  const auto cmd = static_cast<std::int64_t>(std::llround(30.0 / k::kTorqueStepNm * kStep));
  const double cmd_nm = static_cast<double>(cmd) / kStep * k::kTorqueStepNm;  // as the core has it
  const double rad_per_count = 2.0 * std::numbers::pi / k::kCountsPerRev;
  double sw = 0, sth = 0, mw = 0, mth = 0;
  for (int n = 0; n < k::kBoundSteps; ++n) {
    bench.step(cmd, 0);
    plant.step(cmd_nm, 0.0);
    const double ew = std::abs(static_cast<double>(bench.omega()) * 0x1p-32 - plant.omega());
    const double eth =
        std::abs(static_cast<double>(bench.theta()) * 0x1p-32 - plant.theta() / rad_per_count);
    sw += ew * ew;
    sth += eth * eth;
    mw = std::max(mw, ew);
    mth = std::max(mth, eth);
  }
  const double rms_w = std::sqrt(sw / k::kBoundSteps), rms_th = std::sqrt(sth / k::kBoundSteps);
  std::printf("20 s at 30 N m, fixed point against the double plant (thesis Table 5.1 in ()):\n"
              "  speed: RMS %.3g rad/s, max %.3g rad/s (410.1e-6, 240.2e-3); bound %.3g\n"
              "  angle: RMS %.3g rad, max %.3g rad (3.7e-6, 869.2e-3); bound %.3g rad\n"
              "  final speed %.3f rad/s (%.1f rpm)\n",
              rms_w, mw, k::kSpeedErrorBound, rms_th * rad_per_count, mth * rad_per_count,
              k::kAngleErrorBoundCounts * rad_per_count, plant.omega(), plant.omega() * 30 / std::numbers::pi);
  EXPECT_LE(mw, k::kSpeedErrorBound);
  EXPECT_LE(mth, k::kAngleErrorBoundCounts);
  EXPECT_GT(plant.omega(), k::kRatedSpeed) << "the run reaches the constant-power part";
}

}  // namespace
