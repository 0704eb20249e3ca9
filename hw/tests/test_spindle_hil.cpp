// The whole chip (hw/rtl/spindle_hil.v) in the loop with the project's reference PI
// controller (firmware/, scenarios/spindle/spindle_pid_pwm.conf): the controller's
// C code computes each command from the encoder counts it decoded off the A/B pins
// and sends it as a synchronised PWM period; the chip steps its fixed-point spindle
// and emits the new angle's edges. The same controller closes the PC's loop, the
// scenario's register path (PWM lines and encoder emulator in a RegisterMap) around
// the double-precision plant, and both runs are compared step by step up the ramp
// to 1200 rpm. Then the status registers are read and a step is taken over Protoc16.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "Vspindle_hil.h"
#include "cadmus/emulate/pwm_duty.hpp"
#include "cadmus/emulate/quadrature_decoder.hpp"
#include "cadmus/link/register_map.hpp"
#include "cadmus_fw/ctl_file.h"
#include "clocked.hpp"
#include "spindle_double_plant.hpp"

namespace {

constexpr std::int64_t kPeriod = 12000;  // as verilated: 1 ms at 12 MHz
constexpr int kClocksPerBit = 16;
constexpr int kCycles = 1600;            // 1.6 s: the ramp ends at 1.257 s
constexpr double kRpmPerRadS = 30.0 / std::numbers::pi;

// The reference controller as the spindle scenario configures it.
cadmus_ctl make_controller() {
  const std::string path = std::string(CADMUS_SOURCE_DIR) + "/scenarios/spindle/spindle_pid_pwm.conf";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  static cadmus_ctl_file file;  // keeps the source name it points to
  cadmus_ctl_file_init(&file);
  char message[256] = "";
  EXPECT_EQ(cadmus_ctl_file_parse(&file, path.c_str(), s.c_str(), s.size(), message, sizeof message), 0)
      << message;
  EXPECT_EQ(cadmus_ctl_file_set(&file, "testbench", 1, "device=fpga", message, sizeof message), 0);
  EXPECT_EQ(cadmus_ctl_file_finish(&file, message, sizeof message), 0) << message;
  cadmus_ctl ctl;
  EXPECT_EQ(cadmus_ctl_init(&ctl, &file.control, message, sizeof message), 0) << message;
  return ctl;
}

// The PC run's register path: scenarios/spindle/scenario_pid.yaml's registers 0 and 1.
cadmus::link::RegisterMap make_pc_registers() {
  using namespace cadmus::link;
  std::vector<RegisterSpec> specs(2);
  specs[0] = {.id = 0, .name = "torque", .direction = Direction::command, .encoding = Encoding::pwm,
              .offset = 512, .scale = 0.068359375, .pwm_period_ticks = 50000};
  specs[1] = {.id = 1, .name = "speed_counts", .direction = Direction::sensor,
              .encoding = Encoding::pwm, .offset = 512, .scale = 1, .pwm_period_ticks = 50000,
              .encoder_pulses_per_rev = 1024};
  return RegisterMap(specs);
}

class ChipBench {
 public:
  // One controller cycle: the PWM window carrying `duty`, then a period for the edges.
  // Returns the sensor value the controller reads next: 512 + counts since the last read.
  std::uint16_t cycle(std::uint16_t duty) {
    const std::int64_t high = cadmus::emulate::high_ticks_for_10bit(duty, kPeriod);
    for (std::int64_t i = 0; i < kPeriod; ++i) tick(i < high, i != 0, true);
    for (std::int64_t i = 0; i < kPeriod; ++i) tick(false, true, true);
    const std::int64_t counts = decoder_.count() - last_read_;
    last_read_ = decoder_.count();
    const std::int64_t raw = 512 + counts;
    return static_cast<std::uint16_t>(raw < 0 ? 0 : raw > 1023 ? 1023 : raw);
  }

  // Protoc16 over the chip's UART: bytes out, then wait for `replies` bytes back.
  std::vector<std::uint8_t> talk(const std::vector<std::uint8_t>& bytes, std::size_t replies) {
    replies_.clear();
    for (std::uint8_t b : bytes) {
      uart(false);
      for (int i = 0; i < 8; ++i) uart(((b >> i) & 1) != 0);
      uart(true);
    }
    for (int i = 0; i < 40 * kClocksPerBit && replies_.size() < replies; ++i) tick(false, true, true);
    for (int i = 0; i < 4 * kClocksPerBit * 10; ++i) tick(false, true, true);  // edges of a step
    return replies_;
  }
  std::uint16_t read_register(int id) {
    const auto r = talk({static_cast<std::uint8_t>('a' + id)}, 2);
    EXPECT_EQ(r.size(), 2u);
    return r.size() == 2 ? static_cast<std::uint16_t>(r[0] << 8 | r[1]) : 0;
  }

  void wait(std::int64_t ticks) {
    for (std::int64_t i = 0; i < ticks; ++i) tick(false, true, true);
  }
  [[nodiscard]] std::int64_t illegal() const { return decoder_.illegal_transitions(); }
  [[nodiscard]] std::int64_t decoded() const { return decoder_.count(); }

 private:
  void uart(bool level) {
    for (int i = 0; i < kClocksPerBit; ++i) tick(false, true, level);
  }
  void tick(bool pwm, bool sync, bool rx) {
    dut_.m->pwm_pin = pwm;
    dut_.m->sync_pin = sync;
    dut_.m->uart_rx_pin = rx;
    dut_.tick();
    decoder_.update({dut_.m->enc_a != 0, dut_.m->enc_b != 0});
    receive(dut_.m->uart_tx_pin != 0);
  }
  void receive(bool tx) {  // mid-bit sampling of the chip's tx pin
    if (bit_ < 0) {
      if (!tx) bit_ = 0, timer_ = kClocksPerBit / 2;
      return;
    }
    if (--timer_ > 0) return;
    timer_ = kClocksPerBit;
    if (bit_ >= 1 && bit_ <= 8) byte_ |= static_cast<std::uint8_t>((tx ? 1 : 0) << (bit_ - 1));
    if (bit_ == 0) byte_ = 0;
    if (bit_ == 9) {
      replies_.push_back(byte_);
      bit_ = -1;
      return;
    }
    ++bit_;
  }

  Clocked<Vspindle_hil> dut_;
  cadmus::emulate::QuadratureDecoder decoder_;
  std::int64_t last_read_ = 0;
  std::vector<std::uint8_t> replies_;
  int bit_ = -1, timer_ = 0;
  std::uint8_t byte_ = 0;
};

TEST(HwSpindleHil, ReferenceControllerTracksTheRampAsOnThePc) {
  cadmus_ctl chip_ctl = make_controller();
  cadmus_ctl pc_ctl = make_controller();
  auto pc_registers = make_pc_registers();
  cadmus::hw::SpindleDoublePlant plant;
  ChipBench chip;
  pc_registers.set_sensor(1, plant.theta());

  std::uint16_t chip_regs[CADMUS_REGISTER_COUNT] = {}, chip_cmds[CADMUS_REGISTER_COUNT] = {};
  std::uint16_t pc_regs[CADMUS_REGISTER_COUNT] = {}, pc_cmds[CADMUS_REGISTER_COUNT] = {};
  chip_regs[1] = 512;
  int sensor_mismatches = 0;
  double max_command_gap = 0, max_speed_gap_rpm = 0, ramp_error_rpm = 0;
  for (int k = 0; k < kCycles; ++k) {
    pc_regs[1] = pc_registers.read_raw(1);
    cadmus_ctl_cycle(&pc_ctl, pc_regs, pc_cmds);
    pc_registers.write_raw(0, pc_cmds[0]);
    plant.step(pc_registers.command_value(0), 0.0);
    pc_registers.set_sensor(1, plant.theta());

    cadmus_ctl_cycle(&chip_ctl, chip_regs, chip_cmds);
    chip_regs[1] = chip.cycle(chip_cmds[0]);

    if (chip_regs[1] != pc_registers.peek_raw(1)) ++sensor_mismatches;
    ASSERT_LE(std::abs(chip_regs[1] - pc_registers.peek_raw(1)), 1) << "cycle " << k;
    max_command_gap = std::max(max_command_gap,
                               std::abs(chip_ctl.last[0].command - pc_ctl.last[0].command));
    // The controller's own view of the speed, in both loops.
    max_speed_gap_rpm = std::max(max_speed_gap_rpm,
        std::abs(chip_ctl.last[0].measurement - pc_ctl.last[0].measurement) * kRpmPerRadS);
    if (k * 0.001 > 1.4) {
      ramp_error_rpm = std::max(ramp_error_rpm, std::abs(plant.omega() * kRpmPerRadS - 1200.0));
    }
  }
  std::printf("closed loop, %d cycles: sensor values differing %d, max command gap %.4f N m, "
              "max measured-speed gap %.2f rpm, PC plant within %.2f rpm of 1200 after 1.4 s\n",
              kCycles, sensor_mismatches, max_command_gap, max_speed_gap_rpm, ramp_error_rpm);
  EXPECT_LE(sensor_mismatches, kCycles / 100) << "a count apart only where the angle sits on a bin edge";
  EXPECT_LT(ramp_error_rpm, 14.6) << "within one encoder count of 1200 rpm";
  EXPECT_EQ(chip.illegal(), 0);

  // Status over the UART: every window a step, none missed, no edges carried.
  EXPECT_EQ(chip.read_register(3), kCycles);
  EXPECT_EQ(chip.read_register(4), 0);
  EXPECT_EQ(chip.read_register(5), 0);
  const double chip_rpm = static_cast<std::int16_t>(chip.read_register(8)) / 16.0 * kRpmPerRadS;
  EXPECT_NEAR(chip_rpm, plant.omega() * kRpmPerRadS, 1.0) << "speed register, rad/s x 16";
  std::printf("chip speed register %.1f rpm, PC plant %.1f rpm\n", chip_rpm, plant.omega() * kRpmPerRadS);

  // The same register map as the PC's: a Protoc16 write of register 0 is a step, and
  // register 1 then holds 512 + the step's counts; noise is counted and survived.
  const std::int64_t before = chip.decoded();
  chip.talk({'A', 0x03, 0xFF, '!', '?'}, 0);
  const std::uint16_t counts = chip.read_register(1);
  chip.wait(kPeriod);  // the step's edges are spread over the period
  EXPECT_EQ(chip.read_register(3), kCycles + 1);
  EXPECT_EQ(chip.read_register(0), 1023);
  EXPECT_EQ(chip.read_register(6), 2) << "garbage bytes";
  EXPECT_EQ(counts - 512, chip.decoded() - before) << "the register agrees with the A/B edges";
}

}  // namespace
