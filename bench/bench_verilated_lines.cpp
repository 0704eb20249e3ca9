// One step of the spindle scenario's two registers (a PWM torque command, a PWM
// sensor carrying encoder counts; scenarios/spindle) on the C++ emulators and on the
// Verilated FPGA cores (hw/README.md "In a scenario"), the shaft at 1200 rpm. The
// C++ line is the yardstick: the ratio is what a scenario pays for `emulator: verilated`.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <numbers>
#include <vector>

#include "cadmus/link/register_map.hpp"

namespace {

using cadmus::link::Direction;
using cadmus::link::Encoding;
using cadmus::link::RegisterSpec;

std::vector<RegisterSpec> spindle_registers(std::int64_t period, bool cores) {
  RegisterSpec torque{.id = 0, .name = "torque_command", .direction = Direction::command,
                      .encoding = Encoding::pwm, .offset = 512, .scale = 0.068359375,
                      .pwm_period_ticks = period};
  RegisterSpec speed{.id = 1, .name = "speed_counts", .direction = Direction::sensor,
                     .encoding = Encoding::pwm, .offset = 512, .pwm_period_ticks = period,
                     .encoder_pulses_per_rev = 1024};
  torque.verilated_pwm_receiver = speed.verilated_pwm_receiver = speed.verilated_encoder = cores;
  return {torque, speed};
}

// state.range(0): clock ticks a PWM period; state.range(1): 1 on the cores.
void BM_SpindleRegisterStep(benchmark::State& state) {
  cadmus::link::RegisterMap map(spindle_registers(state.range(0), state.range(1) != 0));
  const double per_step = 1200.0 / 60.0 * 2.0 * std::numbers::pi * 1e-3;  // rad a 1 ms step
  double angle = 0.0;
  std::uint16_t duty = 600;
  for (auto _ : state) {
    (void)map.write_raw(0, duty);
    duty = duty == 600 ? 610 : 600;
    angle += per_step;
    map.set_sensor(1, angle);
    benchmark::DoNotOptimize(map.peek_raw(1));
  }
}
BENCHMARK(BM_SpindleRegisterStep)
    ->ArgNames({"period_ticks", "verilated"})
    ->Args({50000, 0})
    ->Args({50000, 1})
    ->Args({12000, 0})
    ->Args({12000, 1})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
