// The reference control law one cycle at a time (cadmus_ctl_cycle) and the lockstep loops
// around it over in-memory links: which registers are read and written, in which order,
// and that the commands of cycle k come from the sensors after step k.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

#include "cadmus_fw/controller.h"
#include "cadmus_fw/ctl_run.h"
#include "fw_support.hpp"

namespace {

cadmus_ctl_config one_axis(double period_s = 0.125) {
  cadmus_ctl_config cfg{};
  cadmus_ctl_config_defaults(&cfg);
  cfg.period_s = period_s;
  cfg.n_axes = 1;
  cfg.axes[0].sensor.reg = 0;
  cfg.axes[0].command.reg = 10;
  return cfg;
}

class CtlCycle : public ::testing::Test {
 protected:
  void init(const cadmus_ctl_config& cfg) {
    ASSERT_EQ(cadmus_ctl_init(&ctl, &cfg, message, sizeof message), CADMUS_OK) << message;
  }
  static cadmus_ctl ctl;  // large: static storage
  char message[200] = {};
  uint16_t sensors[26] = {};
  uint16_t commands[26] = {};
};
cadmus_ctl CtlCycle::ctl;

TEST_F(CtlCycle, ReadAndWriteSetsFollowTheAxes) {
  cadmus_ctl_config cfg = one_axis();
  cfg.n_axes = 3;
  cfg.axes[0].reference = CADMUS_REFERENCE_REGISTER;
  cfg.axes[0].reference_register.reg = 2;
  cfg.axes[1].sensor.reg = 4;
  cfg.axes[1].sensor.encoding = CADMUS_ENCODING_FLOAT32;  // 4 and 5
  cfg.axes[1].command.reg = 12;
  cfg.axes[1].command.encoding = CADMUS_ENCODING_FLOAT32;  // 12 and 13
  cfg.axes[2].sensor.reg = 0;                              // shares axis 0's sensor: read once
  cfg.axes[2].reference = CADMUS_REFERENCE_REGISTER;
  cfg.axes[2].reference_register.reg = 2;
  cfg.axes[2].command.reg = 11;
  init(cfg);
  EXPECT_EQ(std::vector<uint8_t>(ctl.reads, ctl.reads + ctl.n_reads),
            (std::vector<uint8_t>{0, 2, 4, 5}));
  EXPECT_EQ(std::vector<uint8_t>(ctl.writes, ctl.writes + ctl.n_writes),
            (std::vector<uint8_t>{10, 12, 13, 11}));
}

TEST_F(CtlCycle, ProportionalLawOnRawRegisters) {
  // Sensor signed 0.001 per count; command unsigned, thesis torque encoding; kp 2.
  cadmus_ctl_config cfg = one_axis();
  cfg.axes[0].sensor.scale = 0.001;
  cfg.axes[0].reference_value = 1.0;
  cfg.axes[0].command.encoding = CADMUS_ENCODING_UNSIGNED;
  cfg.axes[0].command.offset = 512;
  cfg.axes[0].command.scale = 0.0625;
  cfg.axes[0].kp = 2.0;
  init(cfg);
  for (uint16_t& c : commands) c = 0xBEEF;
  sensors[0] = 500;  // 0.5: e = 0.5, u = 1.0 N m = raw 528
  cadmus_ctl_cycle(&ctl, sensors, commands);
  EXPECT_EQ(commands[10], 528);
  EXPECT_EQ(ctl.last[0].measurement, 0.5);
  EXPECT_EQ(ctl.last[0].reference, 1.0);
  EXPECT_EQ(ctl.last[0].command, 1.0);
  sensors[0] = static_cast<uint16_t>(-1500);  // -1.5: e = 2.5, u = 5 N m = raw 592
  cadmus_ctl_cycle(&ctl, sensors, commands);
  EXPECT_EQ(commands[10], 592);
  EXPECT_EQ(ctl.cycle, 2u);
  for (int reg = 0; reg < 26; ++reg) {
    if (reg != 10) {
      EXPECT_EQ(commands[reg], 0xBEEF) << "register " << reg << " is not a command";
    }
  }
}

TEST_F(CtlCycle, LimitsAreCutToTheCommandEncoding) {
  // No limits configured: the PID saturates where the register does, so anti-windup
  // still works and the encoder never has to saturate.
  cadmus_ctl_config cfg = one_axis();
  cfg.axes[0].reference_value = 1e6;
  cfg.axes[0].command.encoding = CADMUS_ENCODING_UNSIGNED;
  cfg.axes[0].command.offset = 512;
  cfg.axes[0].command.scale = 0.0625;
  cfg.axes[0].kp = 1.0;
  cfg.axes[0].ki = 1.0;
  init(cfg);
  EXPECT_EQ(ctl.pid[0].p.out_min, -32.0);
  EXPECT_EQ(ctl.pid[0].p.out_max, 4063.9375);
  cadmus_ctl_cycle(&ctl, sensors, commands);
  EXPECT_EQ(commands[10], 65535);
  EXPECT_EQ(ctl.saturated, 0u);
  EXPECT_EQ(ctl.pid[0].integral, 0.0) << "held: the output is at its limit";
}

TEST_F(CtlCycle, RampReferenceUsesIntegerCycleTime) {
  // r_k = 1 + 2 k T with T = 0.125, stopping at 1.5.
  cadmus_ctl_config cfg = one_axis();
  cfg.axes[0].reference = CADMUS_REFERENCE_RAMP;
  cfg.axes[0].reference_value = 1.0;
  cfg.axes[0].ramp_slope_per_s = 2.0;
  cfg.axes[0].ramp_final = 1.5;
  cfg.axes[1] = cfg.axes[0];
  cfg.axes[1].command.reg = 11;
  cfg.axes[1].ramp_slope_per_s = -4.0;
  cfg.axes[1].ramp_final = -1.0;  // 1, 0.5, 0, -0.5, -1, -1
  cfg.n_axes = 2;
  init(cfg);
  const double up[] = {1.0, 1.25, 1.5, 1.5, 1.5, 1.5};
  const double down[] = {1.0, 0.5, 0.0, -0.5, -1.0, -1.0};
  for (int k = 0; k < 6; ++k) {
    cadmus_ctl_cycle(&ctl, sensors, commands);
    EXPECT_EQ(ctl.last[0].reference, up[k]) << k;
    EXPECT_EQ(ctl.last[1].reference, down[k]) << k;
  }
}

TEST_F(CtlCycle, ReferenceAndSensorRegistersDecode) {
  cadmus_ctl_config cfg = one_axis();
  cfg.axes[0].sensor.reg = 4;
  cfg.axes[0].sensor.encoding = CADMUS_ENCODING_FLOAT32;
  cfg.axes[0].reference = CADMUS_REFERENCE_REGISTER;
  cfg.axes[0].reference_register = {CADMUS_ENCODING_UNSIGNED, 2, 100, 0.5};
  cfg.axes[0].command.encoding = CADMUS_ENCODING_FLOAT32;
  cfg.axes[0].kp = 1.0;
  init(cfg);
  sensors[2] = 104;                                        // (104 - 100) x 0.5 = 2
  cadmus_encode_float32(0.75f, &sensors[4], &sensors[5]);  // y = 0.75
  cadmus_ctl_cycle(&ctl, sensors, commands);
  EXPECT_EQ(ctl.last[0].reference, 2.0);
  EXPECT_EQ(ctl.last[0].measurement, 0.75);
  EXPECT_EQ(cadmus_decode_float32(commands[10], commands[11]), 1.25f);
}

TEST_F(CtlCycle, CounterSensorAccumulatesAcrossTheWrap) {
  cadmus_ctl_config cfg = one_axis();
  cfg.axes[0].sensor.encoding = CADMUS_ENCODING_COUNTER;
  cfg.axes[0].sensor.scale = 0.5;
  init(cfg);
  // First reading: a signed 16-bit count (65530 = -6); then differences modulo 2^16.
  const uint16_t raw[] = {65530, 4, 32000, 64000, 100};
  const double counts[] = {-6, 4, 32000, 64000, 65636};
  for (int k = 0; k < 5; ++k) {
    sensors[0] = raw[k];
    cadmus_ctl_cycle(&ctl, sensors, commands);
    EXPECT_EQ(ctl.last[0].measurement, counts[k] * 0.5) << k;
  }
}

TEST_F(CtlCycle, SameAsThePidCalledByHand) {
  // A closed loop on a toy plant: the cycle must be decode, PID, encode and nothing else.
  cadmus_ctl_config cfg = one_axis(0.01);
  cfg.axes[0].sensor.scale = 1e-4;
  cfg.axes[0].reference_value = 0.5;
  cfg.axes[0].command.scale = 1e-3;
  cfg.axes[0].kp = 3.0;
  cfg.axes[0].ki = 0.7;
  cfg.axes[0].kd = 0.05;
  cfg.axes[0].derivative_filter_s = 0.02;
  cfg.axes[0].out_min = -2.0;
  cfg.axes[0].out_max = 2.0;
  init(cfg);
  cadmus_pid pid{};
  const cadmus_pid_params p{3.0, 0.7, 0.05, 0.01, 0.02, -2.0, 2.0};
  ASSERT_EQ(cadmus_pid_init(&pid, &p), CADMUS_OK);
  double x = 0.0, v = 0.0;
  std::vector<uint16_t> distinct;
  for (int k = 0; k < 300; ++k) {
    sensors[0] = cadmus_encode_signed(x, 1e-4, nullptr);
    cadmus_ctl_cycle(&ctl, sensors, commands);
    const double u = cadmus_pid_update(&pid, 0.5, cadmus_decode_signed(sensors[0], 1e-4));
    ASSERT_EQ(commands[10], cadmus_encode_signed(u, 1e-3, nullptr)) << k;
    if (std::find(distinct.begin(), distinct.end(), commands[10]) == distinct.end())
      distinct.push_back(commands[10]);
    const double torque = cadmus_decode_signed(commands[10], 1e-3);
    v += 0.01 * (torque - 0.5 * v);
    x += 0.01 * v;
  }
  EXPECT_GT(distinct.size(), 100u) << "the comparison covered a moving loop, not a constant";
}

// ---- the lockstep loops over in-memory links ----------------------------------------

// A synchronous simulator behind an in-memory serial HAL: it steps when registers 10
// and 11 have both been written, and adds each command to its sensor (register = axis).
struct SerialSim {
  fwtest::Protoc16Responder protocol;
  std::deque<uint8_t> replies;
  std::vector<uint8_t> wire;  // everything the controller sent
  bool written[26] = {};
  int steps = 0;
  int silent_after = 1000000;

  void step() {
    protocol.regs[0] = static_cast<uint16_t>(protocol.regs[0] + protocol.regs[10]);
    protocol.regs[1] = static_cast<uint16_t>(protocol.regs[1] + protocol.regs[11]);
    ++steps;
  }
  static int putc(void* ctx, uint8_t byte) {
    auto* s = static_cast<SerialSim*>(ctx);
    s->wire.push_back(byte);
    int reg = -1;
    for (uint8_t b : s->protocol.feed(byte, &reg)) s->replies.push_back(b);
    if (reg >= 0) {
      s->written[reg] = true;
      if (s->written[10] && s->written[11]) {
        s->written[10] = s->written[11] = false;
        if (s->steps == s->silent_after) {
          s->protocol.silent = true;
        } else {
          s->step();
        }
      }
    }
    return 0;
  }
  static int getc(void* ctx, uint8_t* byte, uint32_t) {
    auto* s = static_cast<SerialSim*>(ctx);
    if (s->replies.empty()) return CADMUS_E_TIMEOUT;
    *byte = s->replies.front();
    s->replies.pop_front();
    return 0;
  }
};

// Two axes, proportional with kp 1 toward 100 counts, one command per sensor.
cadmus_ctl_config two_counters() {
  cadmus_ctl_config cfg = one_axis(0.01);
  cfg.n_axes = 2;
  cfg.axes[0].reference_value = 100;
  cfg.axes[0].kp = 0.5;
  cfg.axes[1] = cfg.axes[0];
  cfg.axes[1].sensor.reg = 1;
  cfg.axes[1].command.reg = 11;
  cfg.axes[1].reference_value = 50;
  return cfg;
}

struct Observed {
  std::vector<uint32_t> cycles;
  std::vector<double> measurements;
  static void record(void* ctx, const cadmus_ctl* ctl, uint32_t k) {
    auto* o = static_cast<Observed*>(ctx);
    o->cycles.push_back(k);
    o->measurements.push_back(ctl->last[0].measurement);
  }
};

TEST_F(CtlCycle, SerialLoopWritesThenReadsEachCycle) {
  init(two_counters());
  SerialSim sim;
  sim.protocol.regs[0] = 10;
  const cadmus_p16 link{{&sim, SerialSim::putc, SerialSim::getc, nullptr}, 10};
  Observed seen;
  cadmus_ctl_run_result result{};
  cadmus_ctl_run_serial(&ctl, &link, 3, Observed::record, &seen, &result);
  EXPECT_EQ(result.stop, CADMUS_STOP_CYCLE_LIMIT);
  EXPECT_EQ(result.cycles, 3u);
  EXPECT_EQ(sim.steps, 3);
  // y_0: reads of 0 and 1; then per cycle: write 10, write 11 (the step), read 0 and 1.
  std::vector<uint8_t> expected{'a', 'b'};
  uint16_t y0 = 10, y1 = 0;
  for (int k = 0; k < 3; ++k) {
    const auto u0 = static_cast<uint16_t>(std::lround(0.5 * (100 - y0)));
    const auto u1 = static_cast<uint16_t>(std::lround(0.5 * (50 - y1)));
    for (auto [letter, u] : {std::pair{'K', u0}, std::pair{'L', u1}}) {
      expected.push_back(static_cast<uint8_t>(letter));
      expected.push_back(static_cast<uint8_t>(u >> 8));
      expected.push_back(static_cast<uint8_t>(u & 0xFF));
    }
    expected.push_back('a');
    expected.push_back('b');
    y0 = static_cast<uint16_t>(y0 + u0);
    y1 = static_cast<uint16_t>(y1 + u1);
  }
  EXPECT_EQ(sim.wire, expected);
  EXPECT_EQ(seen.cycles, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(seen.measurements, (std::vector<double>{10, 55, 78}))
      << "cycle k sees the sensors after step k: 10, 10 + 45, 55 + round(22.5)";
}

TEST_F(CtlCycle, SerialLoopEndsWhenTheSimulatorFallsSilent) {
  init(two_counters());
  SerialSim sim;
  sim.silent_after = 5;
  const cadmus_p16 link{{&sim, SerialSim::putc, SerialSim::getc, nullptr}, 10};
  cadmus_ctl_run_result result{};
  cadmus_ctl_run_serial(&ctl, &link, 0, nullptr, nullptr, &result);
  EXPECT_EQ(result.stop, CADMUS_STOP_NO_ANSWER);
  EXPECT_EQ(result.status, CADMUS_E_TIMEOUT);
  EXPECT_EQ(result.started, 1);
  EXPECT_EQ(result.cycles, 5u) << "the sixth cycle's commands went unanswered";
  EXPECT_EQ(ctl.cycle, 6u);
}

TEST_F(CtlCycle, SerialLoopWithoutAnyAnswerNeverStarts) {
  init(two_counters());
  SerialSim sim;
  sim.protocol.silent = true;
  const cadmus_p16 link{{&sim, SerialSim::putc, SerialSim::getc, nullptr}, 10};
  cadmus_ctl_run_result result{};
  cadmus_ctl_run_serial(&ctl, &link, 0, nullptr, nullptr, &result);
  EXPECT_EQ(result.started, 0);
  EXPECT_EQ(result.cycles, 0u);
  EXPECT_EQ(ctl.cycle, 0u) << "nothing computed without sensors";
}

// A synchronous simulator behind an in-memory UDP HAL (same plant as SerialSim).
struct UdpSim {
  std::array<uint16_t, 26> regs{};
  std::vector<fwtest::Request> requests;
  std::optional<std::vector<uint8_t>> pending;
  uint32_t steps = 0;
  uint32_t finish_after = 1000000;
  uint32_t skip_step_at = 1000000;  // a step that "does not happen"

  static int send(void* ctx, const uint8_t* buf, size_t n) {
    auto* s = static_cast<UdpSim*>(ctx);
    const fwtest::Request r = fwtest::parse_request(std::vector<uint8_t>(buf, buf + n));
    s->requests.push_back(r);
    bool w10 = false, w11 = false;
    for (auto [reg, value] : r.writes) {
      s->regs[reg] = value;
      w10 = w10 || reg == 10;
      w11 = w11 || reg == 11;
    }
    if (w10 && w11 && s->requests.size() - 1 != s->skip_step_at) {
      s->regs[0] = static_cast<uint16_t>(s->regs[0] + s->regs[10]);
      s->regs[1] = static_cast<uint16_t>(s->regs[1] + s->regs[11]);
      ++s->steps;
    }
    const uint8_t status = s->steps >= s->finish_after ? CADMUS_UDP_FINISHED : CADMUS_UDP_RUNNING;
    s->pending = fwtest::build_reply(r.sequence, s->steps + 100, status, 0, r.reads, s->regs);
    return static_cast<int>(n);
  }
  static int recv(void* ctx, uint8_t* buf, size_t cap, uint32_t) {
    auto* s = static_cast<UdpSim*>(ctx);
    if (!s->pending) return CADMUS_E_TIMEOUT;
    const size_t n = std::min(cap, s->pending->size());
    std::copy(s->pending->begin(), s->pending->begin() + static_cast<long>(n), buf);
    s->pending.reset();
    return static_cast<int>(n);
  }
};

TEST_F(CtlCycle, UdpLoopSendsOneExchangePerCycleAndStopsWhenFinished) {
  init(two_counters());
  UdpSim sim;
  sim.regs[0] = 10;
  sim.finish_after = 4;
  cadmus_udp_client client{};
  cadmus_udp_client_init(&client, {&sim, UdpSim::send, UdpSim::recv}, 10, 0, 1);
  Observed seen;
  cadmus_ctl_run_result result{};
  cadmus_ctl_run_udp(&ctl, &client, 0, Observed::record, &seen, &result);
  EXPECT_EQ(result.stop, CADMUS_STOP_FINISHED);
  EXPECT_EQ(result.cycles, 4u);
  EXPECT_EQ(result.first_step, 100u);
  EXPECT_EQ(result.last_step, 104u);
  EXPECT_EQ(result.step_mismatches, 0u);
  ASSERT_EQ(sim.requests.size(), 5u);
  EXPECT_TRUE(sim.requests[0].writes.empty()) << "the first exchange only reads y_0";
  EXPECT_EQ(sim.requests[0].reads, (std::vector<uint8_t>{0, 1}));
  for (size_t i = 1; i < 5; ++i) {
    ASSERT_EQ(sim.requests[i].writes.size(), 2u);
    EXPECT_EQ(sim.requests[i].writes[0].first, 10);
    EXPECT_EQ(sim.requests[i].writes[1].first, 11);
    EXPECT_EQ(sim.requests[i].reads, (std::vector<uint8_t>{0, 1}));
    EXPECT_EQ(sim.requests[i].sequence, i + 1);
  }
  EXPECT_EQ(seen.measurements, (std::vector<double>{10, 55, 78, 89}))
      << "the same sensor sequence as over the serial line";
}

TEST_F(CtlCycle, UdpLoopCountsAStepThatDidNotHappen) {
  init(two_counters());
  UdpSim sim;
  sim.skip_step_at = 2;
  cadmus_udp_client client{};
  cadmus_udp_client_init(&client, {&sim, UdpSim::send, UdpSim::recv}, 10, 0, 1);
  cadmus_ctl_run_result result{};
  cadmus_ctl_run_udp(&ctl, &client, 4, nullptr, nullptr, &result);
  EXPECT_EQ(result.stop, CADMUS_STOP_CYCLE_LIMIT);
  EXPECT_EQ(result.cycles, 4u);
  EXPECT_EQ(result.step_mismatches, 3u) << "cycles 2, 3 and 4 are one step behind";
}

}  // namespace
