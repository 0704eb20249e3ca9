// The links are polled by the executive thread between steps, so poll(), stepped() and the
// register map's protocol and plant sides must not touch the heap. This binary replaces
// global operator new to count every allocation over many full lockstep cycles.
#include <gtest/gtest.h>
#include <sys/socket.h>

#include <array>

#include "cadmus/link/serial_link.hpp"
#include "cadmus/link/udp_link.hpp"
#include "support/allocation_counter.hpp"
#include "test_link_support.hpp"

namespace {

using namespace cadmus::link;
using namespace cadmus::link::test;
using cadmus::test::allocations;

RegisterMap cycle_map() {
  return RegisterMap({{0, "u", Direction::command, Encoding::unsigned_offset, 512, 0.0625},
                      {1, "f", Direction::command, Encoding::float32},
                      {3, "y", Direction::sensor, Encoding::counter},
                      {4, "s", Direction::sensor, Encoding::float32}});
}

// One controller cycle: write every command, read the sensors, wait for the answer.
constexpr std::array<std::uint8_t, 13> serial_cycle = {'A',  0x02, 0x30, 'B', 0x3F, 0x80, 'C',
                                                       0x00, 0x00, 'd',  'e', 'f',  'x'};
constexpr std::size_t serial_reply_bytes = 8;  // four reads

TEST(LinkNoAllocation, SerialLockstepCyclesDoNotAllocate) {
  PtyPair pty;
  RegisterMap map = cycle_map();
  SerialSettings s;
  s.device = pty.slave_path();
  SerialLink link(s, map, true);
  ASSERT_GT(allocations.load(), 0) << "the counting operator new is not in use";
  const int cycles = 200;
  std::array<std::uint8_t, 64> reply{};
  std::uint64_t steps = 0, answered = 0;
  const long before = allocations.load();
  for (int k = 0; k < cycles; ++k) {
    std::size_t sent = 0;
    for (int i = 0; i < 100 && sent < serial_cycle.size(); ++i)
      sent += pty.write_some(serial_cycle.data() + sent, serial_cycle.size() - sent);
    std::size_t got = 0;
    for (int i = 0; i < 500 && got < serial_reply_bytes; ++i) {
      if (link.poll(std::chrono::milliseconds(2)) == PollResult::step_requested) {
        ++steps;
        map.set_sensor(3, static_cast<double>(steps));
        map.set_sensor(4, 0.5 * static_cast<double>(steps));
        (void)map.command_value(0);
        link.stepped(steps);
      }
      const ssize_t n = ::read(pty.master(), reply.data() + got, reply.size() - got);
      if (n > 0) got += static_cast<std::size_t>(n);
    }
    answered += got == serial_reply_bytes;
  }
  const long made = allocations.load() - before;
  EXPECT_EQ(made, 0);
  EXPECT_EQ(steps, static_cast<std::uint64_t>(cycles));
  EXPECT_EQ(answered, static_cast<std::uint64_t>(cycles));
  (void)link.counters();
}

TEST(LinkNoAllocation, UdpLockstepCyclesDoNotAllocate) {
  RegisterMap map = cycle_map();
  UdpLink link({"127.0.0.1", 0}, map, true);
  ASSERT_GT(allocations.load(), 0) << "the counting operator new is not in use";
  UdpClient client;
  const Bytes request = udp_request(0, {{0, 0x0230}, {1, 0x3F80}, {2, 0}}, {3, 4, 5, 23});
  const int cycles = 200;
  std::array<std::uint8_t, 256> datagram{};
  std::copy(request.begin(), request.end(), datagram.begin());
  // The client's socket is driven with raw calls here: the helpers build vectors.
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(link.bound_port());
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::uint64_t steps = 0, answered = 0;
  const long before = allocations.load();
  for (int k = 0; k < cycles; ++k) {
    datagram[7] = static_cast<std::uint8_t>(k);  // a new sequence number every cycle
    (void)::sendto(fd, datagram.data(), request.size(), 0, reinterpret_cast<sockaddr*>(&to),
                   sizeof to);
    std::array<std::uint8_t, 256> reply{};
    ssize_t n = -1;
    for (int i = 0; i < 500 && n < 0; ++i) {
      if (link.poll(std::chrono::milliseconds(2)) == PollResult::step_requested) {
        ++steps;
        map.set_sensor(3, static_cast<double>(steps));
        link.stepped(steps);
      }
      n = ::recv(fd, reply.data(), reply.size(), MSG_DONTWAIT);
    }
    answered += n == 15 + 3 * 4;
  }
  const long made = allocations.load() - before;
  ::close(fd);
  EXPECT_EQ(made, 0);
  EXPECT_EQ(steps, static_cast<std::uint64_t>(cycles));
  EXPECT_EQ(answered, static_cast<std::uint64_t>(cycles));
}

}  // namespace
