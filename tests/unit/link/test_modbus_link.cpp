// The Modbus links against libmodbus's own client (a master this project did not write):
// the four tables over the register map with both word orders, the lockstep step held
// between a write and its reply, two masters, refused connections, the end of the run, an
// RTU slave on a pty answering its unit only, and the settings' errors. The link is polled
// on a server thread, as the executive would; every loop is bounded.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <modbus/modbus.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <memory>
#include <string>
#include <thread>

#include "cadmus/error.hpp"
#include "cadmus/link/modbus_link.hpp"
#include "cadmus/link/register_map.hpp"

namespace cadmus::link {
namespace {

using namespace std::chrono_literals;

RegisterSpec spec(int id, const char* name, Direction d, Encoding e = Encoding::unsigned_offset) {
  RegisterSpec s;
  s.id = id;
  s.name = name;
  s.direction = d;
  s.encoding = e;
  return s;
}

// 0 command, 1 sensor, 2-3 float32 sensor, 4-5 float32 command, 6 command, 7 sensor.
RegisterMap table_map() {
  return RegisterMap({spec(0, "torque", Direction::command), spec(1, "speed", Direction::sensor),
                      spec(2, "angle", Direction::sensor, Encoding::float32),
                      spec(4, "setpoint", Direction::command, Encoding::float32),
                      spec(6, "enable", Direction::command), spec(7, "ready", Direction::sensor)});
}

// The executive's part: polls the link; each step sets sensor 1 to the number of steps.
class Server {
 public:
  Server(std::unique_ptr<ModbusLink> link, RegisterMap& map) : link_(std::move(link)), map_(map) {
    thread_ = std::thread([this] {
      while (!stop_.load()) {
        if (link_->poll(2ms) != PollResult::step_requested) continue;
        map_.set_sensor(1, static_cast<double>(++steps_));
        link_->stepped(steps_);
      }
    });
  }
  ~Server() { stop(); }
  void stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  ModbusLink& link() { return *link_; }  // after stop()
  std::uint64_t steps() const { return steps_; }

 private:
  std::unique_ptr<ModbusLink> link_;
  RegisterMap& map_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> steps_{0};
  std::thread thread_;
};

struct ClientDeleter {
  void operator()(modbus_t* c) const {
    modbus_close(c);
    modbus_free(c);
  }
};
using Client = std::unique_ptr<modbus_t, ClientDeleter>;

Client tcp_client(int port) {
  Client c(modbus_new_tcp("127.0.0.1", port));
  modbus_set_response_timeout(c.get(), 2, 0);
  EXPECT_EQ(modbus_connect(c.get()), 0) << modbus_strerror(errno);
  return c;
}

std::unique_ptr<ModbusLink> tcp_link(RegisterMap& map, bool lockstep, WordOrder order = WordOrder::high_first,
                                     int max_masters = 4) {
  ModbusTcpSettings s;
  s.port = 0;
  s.word_order = order;
  s.max_masters = max_masters;
  return open_modbus_tcp(s, map, lockstep);
}

TEST(ModbusLink, TablesMapCommandsToHoldingRegistersAndCoilsSensorsToInputRegistersAndDiscreteInputs) {
  RegisterMap map = table_map();
  map.set_sensor(1, 1234);
  map.set_sensor(2, 3.5);  // 0x40600000
  map.set_sensor(7, 1);
  Server server(tcp_link(map, false), map);
  Client c = tcp_client(server.link().port());
  std::uint16_t r[2] = {};
  ASSERT_EQ(modbus_write_register(c.get(), 0, 600), 1);
  ASSERT_EQ(modbus_read_registers(c.get(), 0, 1, r), 1);
  EXPECT_EQ(r[0], 600);
  ASSERT_EQ(modbus_read_input_registers(c.get(), 1, 1, r), 1);
  EXPECT_EQ(r[0], 1234);
  ASSERT_EQ(modbus_read_input_registers(c.get(), 2, 2, r), 2);
  EXPECT_EQ(r[0], 0x4060);  // high word first
  EXPECT_EQ(r[1], 0x0000);
  const std::uint16_t setpoint[2] = {0x3FC0, 0x0000};  // 1.5f
  ASSERT_EQ(modbus_write_registers(c.get(), 4, 2, setpoint), 2);
  ASSERT_EQ(modbus_write_bit(c.get(), 6, 1), 1);
  std::uint8_t bit = 0;
  ASSERT_EQ(modbus_read_bits(c.get(), 6, 1, &bit), 1);
  EXPECT_EQ(bit, 1);
  ASSERT_EQ(modbus_read_input_bits(c.get(), 7, 1, &bit), 1);
  EXPECT_EQ(bit, 1);
  // Wrong tables and unmapped addresses: exception 02, nothing changes.
  EXPECT_EQ(modbus_read_registers(c.get(), 1, 1, r), -1);
  EXPECT_EQ(errno, EMBXILADD);
  EXPECT_EQ(modbus_write_register(c.get(), 1, 5), -1);
  EXPECT_EQ(errno, EMBXILADD);
  EXPECT_EQ(modbus_read_input_registers(c.get(), 20, 1, r), -1);
  EXPECT_EQ(errno, EMBXILADD);
  EXPECT_EQ(modbus_read_bits(c.get(), 4, 1, &bit), -1) << "a float32 is not a coil";
  EXPECT_EQ(errno, EMBXILADD);
  server.stop();
  EXPECT_DOUBLE_EQ(map.command_value(0), 600);
  EXPECT_DOUBLE_EQ(map.command_value(4), 1.5);
  EXPECT_DOUBLE_EQ(map.command_value(6), 1);
  EXPECT_DOUBLE_EQ(map.value(1), 1234);
  const ModbusCounters k = server.link().modbus_counters();
  EXPECT_EQ(k.illegal_address, 4u);
  EXPECT_EQ(k.unmapped_reads, 3u);
  EXPECT_EQ(k.refused_writes, 1u);
  EXPECT_EQ(k.requests, 12u);
  EXPECT_EQ(k.replies, 12u);
}

TEST(ModbusLink, LowWordFirstSwapsTheHalvesOfEveryFloat32) {
  RegisterMap map = table_map();
  map.set_sensor(2, 3.5);
  Server server(tcp_link(map, false, WordOrder::low_first), map);
  Client c = tcp_client(server.link().port());
  std::uint16_t r[2] = {};
  ASSERT_EQ(modbus_read_input_registers(c.get(), 2, 2, r), 2);
  EXPECT_EQ(r[0], 0x0000);
  EXPECT_EQ(r[1], 0x4060);
  const std::uint16_t setpoint[2] = {0x0000, 0xC020};  // -2.5f, low word first
  ASSERT_EQ(modbus_write_registers(c.get(), 4, 2, setpoint), 2);
  server.stop();
  EXPECT_DOUBLE_EQ(map.command_value(4), -2.5);
}

// Each complete write of the commands steps once, and its reply comes after the step: the
// read that follows sees the new sensors. Two masters take turns on the same plant.
TEST(ModbusLink, InLockstepEachCompleteWriteStepsOnceAndItsReplyFollowsTheStep) {
  RegisterMap map({spec(0, "torque", Direction::command), spec(1, "speed", Direction::sensor)});
  Server server(tcp_link(map, true), map);
  Client a = tcp_client(server.link().port());
  Client b = tcp_client(server.link().port());
  for (int cycle = 0; cycle < 50; ++cycle) {
    modbus_t* master = cycle % 2 == 0 ? a.get() : b.get();
    std::uint16_t speed = 0;
    ASSERT_EQ(modbus_read_input_registers(master, 1, 1, &speed), 1);
    ASSERT_EQ(speed, cycle) << "one step per cycle, the read after the step";
    ASSERT_EQ(modbus_write_register(master, 0, static_cast<std::uint16_t>(cycle)), 1);
  }
  server.stop();
  EXPECT_EQ(server.steps(), 50u);
  EXPECT_EQ(server.link().counters().steps_requested, 50u);
  EXPECT_EQ(server.link().modbus_counters().connections, 2u);
}

TEST(ModbusLink, AfterTheRunWritesGetException04AndReadsAreStillAnswered) {
  RegisterMap map({spec(0, "torque", Direction::command), spec(1, "speed", Direction::sensor)});
  auto link = tcp_link(map, true);
  link->finish(status_finished);
  Server server(std::move(link), map);
  Client c = tcp_client(server.link().port());
  std::uint16_t r = 0;
  EXPECT_EQ(modbus_write_register(c.get(), 0, 1), -1);
  EXPECT_EQ(errno, EMBXSFAIL);
  EXPECT_EQ(modbus_read_input_registers(c.get(), 1, 1, &r), 1);
  server.stop();
  EXPECT_EQ(server.steps(), 0u);
  EXPECT_EQ(server.link().modbus_counters().device_failure, 1u);
}

TEST(ModbusLink, MastersBeyondTheLimitAreRefusedAndAFreedSlotServesTheNext) {
  RegisterMap map = table_map();
  Server server(tcp_link(map, false, WordOrder::high_first, 1), map);
  std::uint16_t r = 0;
  Client first = tcp_client(server.link().port());
  ASSERT_EQ(modbus_read_input_registers(first.get(), 1, 1, &r), 1);
  {
    Client second = tcp_client(server.link().port());  // the kernel accepts; Cadmus closes it
    EXPECT_EQ(modbus_read_input_registers(second.get(), 1, 1, &r), -1);
  }
  first.reset();  // disconnect: the slot is free for a reconnect
  bool served = false;
  for (int attempt = 0; attempt < 50 && !served; ++attempt) {
    Client again = tcp_client(server.link().port());
    served = modbus_read_input_registers(again.get(), 1, 1, &r) == 1;
  }
  EXPECT_TRUE(served);
  server.stop();
  const ModbusCounters k = server.link().modbus_counters();
  EXPECT_GE(k.refused_connections, 1u);
  EXPECT_GE(k.disconnections, 1u);
}

// The link on a pty's master side, libmodbus's RTU master on its slave side.
TEST(ModbusLink, AnRtuSlaveOnAPtyAnswersItsUnitAndIgnoresAnother) {
  const int pty = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(pty, 0);
  ASSERT_EQ(::grantpt(pty), 0);
  ASSERT_EQ(::unlockpt(pty), 0);
  const std::string slave = ::ptsname(pty);
  RegisterMap map = table_map();
  map.set_sensor(1, 77);
  ModbusRtuSettings s;
  s.device = "pty";
  s.unit = 5;
  auto server = std::make_unique<Server>(open_modbus_rtu_fd(pty, s, map, false), map);
  Client c(modbus_new_rtu(slave.c_str(), 115200, 'N', 8, 1));
  ASSERT_EQ(modbus_connect(c.get()), 0);
  modbus_set_response_timeout(c.get(), 0, 300000);
  std::uint16_t r = 0;
  modbus_set_slave(c.get(), 6);
  EXPECT_EQ(modbus_read_input_registers(c.get(), 1, 1, &r), -1) << "unit 6 is not this slave";
  modbus_set_slave(c.get(), 5);
  bool served = false;  // the frame after another unit's is taken for that unit's reply
  for (int attempt = 0; attempt < 3 && !served; ++attempt)
    served = modbus_read_input_registers(c.get(), 1, 1, &r) == 1;
  ASSERT_TRUE(served);
  EXPECT_EQ(r, 77);
  EXPECT_EQ(modbus_write_register(c.get(), 0, 9), 1);
  c.reset();
  server->stop();
  // Unit 6's request, and the next frame, taken on a bus for unit 6's reply.
  EXPECT_EQ(server->link().modbus_counters().other_unit, 2u);
  EXPECT_NE(server->link().describe().find("unit 5"), std::string::npos);
  server.reset();
  ::close(pty);
  EXPECT_DOUBLE_EQ(map.command_value(0), 9);
}

template <class F>
std::string error_of(F&& open) {
  try {
    open();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ModbusLink, BadSettingsAreRefusedNamingTheEndpointAndTheSetting) {
  RegisterMap map = table_map();
  ModbusTcpSettings tcp;
  tcp.bind_address = "localhost";
  EXPECT_NE(error_of([&] { open_modbus_tcp(tcp, map, false); }).find("not a numeric IPv4"), std::string::npos);
  tcp.bind_address = "127.0.0.1";
  tcp.port = 0;
  auto holder = open_modbus_tcp(tcp, map, false);
  tcp.port = holder->port();
  EXPECT_NE(error_of([&] { open_modbus_tcp(tcp, map, false); }).find("already in use"), std::string::npos);
  tcp.port = 70000;
  EXPECT_NE(error_of([&] { open_modbus_tcp(tcp, map, false); }).find("outside 0..65535"), std::string::npos);
  ModbusRtuSettings rtu;
  rtu.device = "/dev/no-such-adapter";
  EXPECT_NE(error_of([&] { open_modbus_rtu(rtu, map, false); }).find("'/dev/no-such-adapter': cannot open"),
            std::string::npos);
  rtu.unit = 248;
  EXPECT_NE(error_of([&] { open_modbus_rtu(rtu, map, false); }).find("unit 248 is outside 1..247"),
            std::string::npos);
  RegisterMap sensors_only({spec(1, "speed", Direction::sensor)});
  tcp.port = 0;
  EXPECT_NE(error_of([&] { open_modbus_tcp(tcp, sensors_only, true); }).find("lockstep needs"), std::string::npos);
}

}  // namespace
}  // namespace cadmus::link
