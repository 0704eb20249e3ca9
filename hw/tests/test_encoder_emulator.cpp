// The encoder emulator core against cadmus::emulate::EncoderEmulator: the same
// edges at the same times in every period, over long random runs with early,
// late and cut-short periods and changes beyond the edge rate (which must be
// carried, never dropped), and A/B/index consistent with the count every tick.
#include <gtest/gtest.h>

#include <cstdint>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "Vencoder_emulator.h"
#include "cadmus/emulate/encoder_emulator.hpp"
#include "cadmus/emulate/quadrature_decoder.hpp"
#include "clocked.hpp"

namespace {

using cadmus::emulate::EncoderEmulator;
using cadmus::emulate::QuadratureDecoder;
using cadmus::emulate::QuadratureLevels;

// The parameters the testbench was verilated with (hw/CMakeLists.txt).
constexpr std::int64_t kTicks = 1000;
constexpr std::int64_t kSpacing = 3;
constexpr std::int64_t kCountsPerRev = 4096;
constexpr std::int64_t kLatency = 16;  // strobe to the divider's result (rtl/encoder_emulator.v)
constexpr std::int64_t kMaxEdges = kTicks / kSpacing;

using Edges = std::vector<std::pair<std::int64_t, std::int64_t>>;  // (ticks after strobe, count)

// The middle of count bin c, so that the emulator's floor gives c back.
double angle_of_count(std::int64_t c) {
  return (static_cast<double>(c) + 0.5) * 2.0 * std::numbers::pi / kCountsPerRev;
}

std::int64_t floor_mod(std::int64_t a, std::int64_t m) { return ((a % m) + m) % m; }

class EncoderBench {
 public:
  // One period: strobe with `target`, then `interval` ticks until the next strobe.
  // Returns the C++ emulator's edges for it and whether the core flagged an overrun;
  // the hardware's come out in last_period_edges() after the next run(), as the edge
  // in the next strobe's own tick still belongs to this period.
  struct Period {
    Edges cpp;
    bool overrun = false;
    bool expected_overrun = false;
  };

  Period run(std::int64_t target, std::int64_t interval) {
    Period p;
    dut_.m->strobe = 1;
    dut_.m->target = static_cast<std::uint32_t>(target);
    step(pending_);  // an edge due in the strobe's tick belongs to the period it ends
    dut_.m->strobe = 0;
    last_.swap(pending_);
    pending_.clear();
    const std::int64_t t0 = dut_.ticks - 1;
    strobe_tick_ = t0;

    emu_.begin_period(angle_of_count(target), interval - kLatency);
    p.expected_overrun = emu_.planned_edges() < std::abs(target - emu_.period_start_count());
    p.overrun = dut_.m->overrun != 0;
    while (auto e = emu_.next_edge()) {
      p.cpp.emplace_back(e->tick - emu_.period_start_tick() + kLatency, e->count);
    }
    for (std::int64_t i = 1; i < interval; ++i) step(pending_);
    return p;
  }

  // One tick; a change of the count is an edge of the period being collected.
  void step(Edges& into) {
    const std::int64_t before = static_cast<std::int32_t>(dut_.m->count);
    dut_.tick();
    const std::int64_t now = static_cast<std::int32_t>(dut_.m->count);
    if (now != before) into.emplace_back(dut_.ticks - 1 - strobe_tick_, now);
    check_lines(now);
  }

  [[nodiscard]] const Edges& last_period_edges() const { return last_; }
  [[nodiscard]] std::int64_t count() const { return static_cast<std::int32_t>(dut_.m->count); }
  [[nodiscard]] std::int64_t overruns() const { return dut_.m->overruns; }
  [[nodiscard]] std::int64_t illegal() const { return decoder_.illegal_transitions(); }
  [[nodiscard]] std::int64_t decoded() const { return decoder_.count(); }

 private:
  void check_lines(std::int64_t count) {
    const QuadratureLevels levels{dut_.m->enc_a != 0, dut_.m->enc_b != 0};
    ASSERT_EQ(levels, cadmus::emulate::levels_for_count(count)) << "tick " << dut_.ticks;
    ASSERT_EQ(dut_.m->enc_index != 0, floor_mod(count, kCountsPerRev) == 0) << "tick " << dut_.ticks;
    decoder_.update(levels);
  }

  Clocked<Vencoder_emulator> dut_;
  EncoderEmulator emu_{kCountsPerRev / 4, kTicks, kSpacing};
  QuadratureDecoder decoder_;
  Edges pending_, last_;
  std::int64_t strobe_tick_ = 0;
};

// Each period's edges, the hardware's (closed at the next strobe) against the model's.
void run_and_compare(EncoderBench& bench, const std::vector<std::pair<std::int64_t, std::int64_t>>& plan) {
  Edges expected;
  bool first = true;
  std::int64_t overruns = 0;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const auto [target, interval] = plan[k];
    const auto p = bench.run(target, interval);
    if (!first) {
      ASSERT_EQ(bench.last_period_edges(), expected) << "period " << k - 1;
    }
    first = false;
    ASSERT_EQ(p.overrun, p.expected_overrun) << "period " << k;
    overruns += p.expected_overrun ? 1 : 0;
    expected = p.cpp;
  }
  EXPECT_EQ(bench.overruns(), overruns);
}

TEST(HwEncoderEmulator, RandomRunMatchesTheModelEdgeForEdge) {
  std::mt19937_64 rng(16);
  std::vector<std::pair<std::int64_t, std::int64_t>> plan;
  std::int64_t target = 0;
  std::uniform_int_distribution<int> kind(0, 99);
  for (int k = 0; k < 4000; ++k) {
    const int r = kind(rng);
    if (r < 70) target += std::uniform_int_distribution<std::int64_t>(-kMaxEdges, kMaxEdges)(rng);
    else if (r < 80) target += std::uniform_int_distribution<std::int64_t>(-5000, 5000)(rng);
    else if (r < 85) target += (r % 2 ? 1 : -1);
    // else: no change, carried edges drain
    std::int64_t interval = kTicks + kLatency;
    const int s = kind(rng);
    if (s < 10) interval = std::uniform_int_distribution<std::int64_t>(1, kTicks + kLatency)(rng);
    else if (s < 20) interval += std::uniform_int_distribution<std::int64_t>(1, 500)(rng);
    plan.emplace_back(target, interval);
  }
  for (int k = 0; k < 60; ++k) plan.emplace_back(target, kTicks + kLatency);  // drain
  EncoderBench bench;
  run_and_compare(bench, plan);
  EXPECT_EQ(bench.count(), target) << "every count delivered";
  EXPECT_EQ(bench.decoded(), target) << "a quadrature counter on A/B agrees";
  EXPECT_EQ(bench.illegal(), 0);
}

TEST(HwEncoderEmulator, EdgeCasesOfRateReversalAndWrap) {
  std::vector<std::pair<std::int64_t, std::int64_t>> plan;
  const std::int64_t nominal = kTicks + kLatency;
  // Exactly the edge rate, one more than it, a reversal against carried edges, one
  // count back and forth across the index, and far negative through the wrap of a
  // revolution.
  for (std::int64_t t : std::vector<std::int64_t>{kMaxEdges, 2 * kMaxEdges + 1, kMaxEdges, -1, 0,
                                                  -1, 1, -4096 * 3 - 7}) {
    plan.emplace_back(t, nominal);
  }
  plan.emplace_back(-100, 3);  // cut short before the divider is done: nothing planned is lost
  plan.emplace_back(-100, 1);
  plan.emplace_back(50, kLatency);
  for (int k = 0; k < 60; ++k) plan.emplace_back(50, nominal);
  EncoderBench bench;
  run_and_compare(bench, plan);
  EXPECT_EQ(bench.count(), 50);
  EXPECT_EQ(bench.decoded(), 50);
  EXPECT_EQ(bench.illegal(), 0);
}

}  // namespace
