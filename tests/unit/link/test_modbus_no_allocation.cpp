// The Modbus TCP link is polled by the executive thread between steps: poll() and stepped()
// must not touch the heap over full lockstep cycles (a write that steps, a read after it).
// This binary replaces global operator new to count every allocation.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>

#include "cadmus/link/modbus_link.hpp"
#include "cadmus/link/unique_fd.hpp"
#include "support/allocation_counter.hpp"

namespace {

using namespace cadmus::link;
using cadmus::test::allocations;

// An MBAP frame: transaction id, protocol 0, length, unit 1, then the PDU.
template <std::size_t N>
std::array<std::uint8_t, 7 + N> frame(std::uint16_t tid, const std::array<std::uint8_t, N>& pdu) {
  std::array<std::uint8_t, 7 + N> f{static_cast<std::uint8_t>(tid >> 8), static_cast<std::uint8_t>(tid), 0, 0,
                                    0, static_cast<std::uint8_t>(N + 1), 1};
  for (std::size_t i = 0; i < N; ++i) f[7 + i] = pdu[i];
  return f;
}

// Polls (stepping when asked) until `bytes` of reply have arrived; false after the bound.
bool answered(ModbusLink& link, RegisterMap& map, int client, std::size_t bytes, std::uint64_t& steps) {
  std::array<std::uint8_t, 64> reply{};
  std::size_t got = 0;
  for (int i = 0; i < 500 && got < bytes; ++i) {
    if (link.poll(std::chrono::milliseconds(2)) == PollResult::step_requested) {
      map.set_sensor(1, static_cast<double>(++steps));
      link.stepped(steps);
    }
    const ssize_t n = ::recv(client, reply.data() + got, reply.size() - got, MSG_DONTWAIT);
    if (n > 0) got += static_cast<std::size_t>(n);
  }
  return got == bytes;
}

TEST(ModbusNoAllocation, TcpLockstepCyclesDoNotAllocate) {
  RegisterMap map({{0, "u", Direction::command, Encoding::unsigned_offset, 512, 0.0625},
                   {1, "y", Direction::sensor, Encoding::unsigned_offset}});
  ModbusTcpSettings s;
  s.port = 0;
  auto link = open_modbus_tcp(s, map, true);
  UniqueFd client(::socket(AF_INET, SOCK_STREAM, 0));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(link->port()));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::connect(client.get(), reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_GT(allocations.load(), 0) << "the counting operator new is not in use";
  std::uint64_t steps = 0;
  int cycles_answered = 0;
  const long before = allocations.load();
  for (std::uint16_t k = 0; k < 200; ++k) {
    const auto write = frame(static_cast<std::uint16_t>(2 * k), std::array<std::uint8_t, 8>{0x10, 0, 0, 0, 1, 2, 0x02, 0x30});
    const auto read = frame(static_cast<std::uint16_t>(2 * k + 1), std::array<std::uint8_t, 5>{0x04, 0, 1, 0, 1});
    ASSERT_EQ(::send(client.get(), write.data(), write.size(), 0), static_cast<ssize_t>(write.size()));
    const bool w = answered(*link, map, client.get(), 12, steps);
    ASSERT_EQ(::send(client.get(), read.data(), read.size(), 0), static_cast<ssize_t>(read.size()));
    cycles_answered += w && answered(*link, map, client.get(), 11, steps);
  }
  EXPECT_EQ(allocations.load() - before, 0);
  EXPECT_EQ(cycles_answered, 200);
  EXPECT_EQ(steps, 200u);
}

}  // namespace
