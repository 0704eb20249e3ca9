// The Protoc16 bridge core against the PC's cadmus::link::Protoc16Server: the same
// byte streams (commands, line noise, writes cut off by a pause) sent bit by bit on
// its UART pin give the same reply bytes, the same counters and the same registers,
// and a burst too fast for its queues is counted and survived.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "Vprotoc16_bridge.h"
#include "cadmus/link/protoc16_server.hpp"
#include "cadmus/link/register_map.hpp"
#include "clocked.hpp"

namespace {

using cadmus::link::Direction;
using cadmus::link::Encoding;
using cadmus::link::Protoc16Server;
using cadmus::link::RegisterMap;
using cadmus::link::RegisterSpec;

constexpr int kClocksPerBit = 8;     // as verilated (hw/CMakeLists.txt)
constexpr int kTimeoutTicks = 2000;  // likewise

// Registers 0-3 commands, 5-6 sensors, the rest unmapped: reads of those answer 0,
// writes to a sensor or an unmapped id are refused.
RegisterMap make_map() {
  std::vector<RegisterSpec> specs;
  for (int id : {0, 1, 2, 3}) {
    specs.push_back({.id = id, .name = "c" + std::to_string(id), .direction = Direction::command});
  }
  for (int id : {5, 6}) {
    specs.push_back({.id = id, .name = "s" + std::to_string(id), .direction = Direction::sensor});
  }
  RegisterMap map(specs);
  map.set_sensor(5, 4660);
  map.set_sensor(6, 65535);
  return map;
}

class BridgeBench {
 public:
  BridgeBench() : map_(make_map()) {}

  // One byte on the line (start, 8 data bits LSB first, stop), then `idle` ticks high.
  void send(std::uint8_t byte, int idle) {
    line(false, kClocksPerBit);
    for (int i = 0; i < 8; ++i) line(((byte >> i) & 1) != 0, kClocksPerBit);
    line(true, kClocksPerBit + idle);
  }
  void idle(int ticks) { line(true, ticks); }

  [[nodiscard]] const std::vector<std::uint8_t>& replies() const { return replies_; }
  Vprotoc16_bridge& m() { return *dut_.m; }
  RegisterMap& map() { return map_; }

 private:
  void line(bool level, int ticks) {
    for (int i = 0; i < ticks; ++i) {
      dut_.m->uart_rx_pin = level;
      dut_.m->rd_data = map_.read_raw(dut_.m->rd_id);
      dut_.tick();
      if (dut_.m->wr_strobe) map_.write_raw(dut_.m->wr_id, dut_.m->wr_data);
      receive(dut_.m->uart_tx_pin != 0);
    }
  }
  // A UART receiver on the core's tx pin, sampling mid-bit.
  void receive(bool tx) {
    if (rx_bit_ < 0) {
      if (!tx) {
        rx_bit_ = 0;
        rx_timer_ = kClocksPerBit / 2;
      }
      return;
    }
    if (--rx_timer_ > 0) return;
    rx_timer_ = kClocksPerBit;
    if (rx_bit_ == 0) {
      EXPECT_FALSE(tx) << "start bit";
      rx_byte_ = 0;
    } else if (rx_bit_ <= 8) {
      rx_byte_ |= static_cast<std::uint8_t>((tx ? 1 : 0) << (rx_bit_ - 1));
    } else {
      EXPECT_TRUE(tx) << "stop bit";
      replies_.push_back(rx_byte_);
      rx_bit_ = -1;
      return;
    }
    ++rx_bit_;
  }

  Clocked<Vprotoc16_bridge> dut_;
  RegisterMap map_;
  std::vector<std::uint8_t> replies_;
  int rx_bit_ = -1, rx_timer_ = 0;
  std::uint8_t rx_byte_ = 0;
};

TEST(HwProtoc16Bridge, RandomStreamsAnswerAsThePcLinkDoes) {
  BridgeBench bench;
  RegisterMap reference_map = make_map();
  Protoc16Server reference(reference_map, false);
  std::vector<std::uint8_t> expected;
  std::mt19937_64 rng(1616);
  std::uniform_int_distribution<int> pick(0, 99), any_byte(0, 255), id(0, 25);
  for (int k = 0; k < 3000; ++k) {
    std::vector<std::uint8_t> bytes;
    const int r = pick(rng);
    if (r < 40) {
      bytes = {static_cast<std::uint8_t>('a' + id(rng))};
    } else if (r < 80) {
      bytes = {static_cast<std::uint8_t>('A' + id(rng)), static_cast<std::uint8_t>(any_byte(rng)),
               static_cast<std::uint8_t>(any_byte(rng))};
    } else {
      bytes = {static_cast<std::uint8_t>(any_byte(rng))};  // noise: may be a command, or not
    }
    for (std::uint8_t b : bytes) {
      // A read's reply takes two byte times; a byte time of quiet after each byte
      // keeps the queues from filling, as a controller waiting for its answer does.
      bench.send(b, 10 * kClocksPerBit + pick(rng));
      std::uint8_t out[2];
      const auto res = reference.feed({&b, 1}, out);
      expected.insert(expected.end(), out, out + res.produced);
      if (pick(rng) < 3) {  // a pause: a write in progress is cut off
        bench.idle(kTimeoutTicks + 20 * kClocksPerBit);
        reference.drop_partial_write();
      }
    }
  }
  bench.idle(40 * kClocksPerBit);
  EXPECT_EQ(bench.replies(), expected);
  EXPECT_EQ(bench.m().garbage_bytes, reference.counters().garbage_bytes);
  EXPECT_EQ(bench.m().truncated_writes, reference.counters().truncated_writes);
  EXPECT_EQ(bench.m().reads, reference.counters().reads);
  EXPECT_EQ(bench.m().writes, reference.counters().writes);
  EXPECT_EQ(bench.m().rx_overflows, 0);
  EXPECT_GT(reference.counters().garbage_bytes, 100u);
  EXPECT_GT(reference.counters().truncated_writes, 10u);
  for (int id = 0; id < cadmus::link::register_count; ++id) {
    EXPECT_EQ(bench.map().peek_raw(id), reference_map.peek_raw(id)) << "register " << id;
  }
}

TEST(HwProtoc16Bridge, ABurstBeyondItsQueuesIsCountedAndSurvived) {
  BridgeBench bench;
  for (int k = 0; k < 200; ++k) bench.send('f', 0);  // reads of register 5, back to back
  bench.idle(2 * 64 * 10 * kClocksPerBit);
  const auto answered = bench.replies().size() / 2;
  EXPECT_GT(bench.m().rx_overflows, 0);
  EXPECT_EQ(answered + bench.m().rx_overflows, 200u) << "every byte answered or counted";
  for (std::size_t i = 0; i + 1 < bench.replies().size(); i += 2) {
    ASSERT_EQ(bench.replies()[i] << 8 | bench.replies()[i + 1], 4660);
  }
  // Afterwards it works as before: write register 0, read it back.
  const auto before = bench.replies().size();
  for (std::uint8_t b : {std::uint8_t{'A'}, std::uint8_t{0x02}, std::uint8_t{0x30}, std::uint8_t{'a'}}) {
    bench.send(b, 0);
  }
  bench.idle(40 * kClocksPerBit);
  ASSERT_EQ(bench.replies().size(), before + 2);
  EXPECT_EQ(bench.replies()[before], 0x02);
  EXPECT_EQ(bench.replies()[before + 1], 0x30);
}

}  // namespace
