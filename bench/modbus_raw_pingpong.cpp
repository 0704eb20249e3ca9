#include "modbus_raw_pingpong.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <termios.h>

#include <cerrno>
#include <chrono>
#include <thread>

#include "cadmus/error.hpp"
#include "cadmus/link/unique_fd.hpp"
#include "link_pty.hpp"

namespace cadmus::bench {
namespace {

using link::UniqueFd;

struct MappingDeleter {
  void operator()(modbus_mapping_t* m) const { modbus_mapping_free(m); }
};

// Answers requests on `socket` until the master goes away (or 2 s pass without one). A pty
// reads as hung up until the master opens its slave: that is waited out, up to 2 s.
void serve(modbus_t* slave, int socket) {
  std::unique_ptr<modbus_mapping_t, MappingDeleter> mapping(modbus_mapping_new(0, 0, 26, 26));
  modbus_set_socket(slave, socket);
  modbus_set_indication_timeout(slave, 2, 0);
  std::uint8_t request[MODBUS_MAX_ADU_LENGTH];
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  bool served = false;
  for (;;) {
    const int n = modbus_receive(slave, request);
    if (n < 0 && !served && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    if (n < 0) return;
    served = true;
    if (n > 0 && modbus_reply(slave, request, n, mapping.get()) < 0) return;
  }
}

// The master's cycles, as in the lockstep run: y_0, then write and read per cycle.
void run_master(ModbusTransport t, int port, const std::string& device, const ModbusCycle& c,
                RunPlan plan, Measurement& m) {
  ModbusMaster master = connect_master(t, port, device, m);
  if (!master) return;
  std::uint16_t regs[26] = {};
  auto read = [&] {
    return modbus_read_input_registers(master.get(), c.read_first, c.reads, &regs[c.read_first]) == c.reads;
  };
  auto cycle = [&] {
    ++regs[c.write_first];
    const bool ok = modbus_write_registers(master.get(), c.write_first, c.writes, &regs[c.write_first]) == c.writes &&
                    read();
    if (!ok) m.problem = std::string("master: ") + modbus_strerror(errno);
    return ok;
  };
  if (read()) run_timed(plan, cycle, m);
}

Measurement tcp(const ModbusCycle& c, RunPlan plan) {
  UniqueFd listener(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof a;
  if (!listener.valid() || ::bind(listener.get(), reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::listen(listener.get(), 1) != 0 ||
      ::getsockname(listener.get(), reinterpret_cast<sockaddr*>(&a), &length) != 0)
    throw Error(ErrorCode::invalid_argument, "raw Modbus TCP slave: cannot listen on 127.0.0.1");
  Measurement m;
  std::thread master([&] {
    pin_to_cpu(plan.controller_cpu);
    run_master(ModbusTransport::tcp, ntohs(a.sin_port), "", c, plan, m);
  });
  UniqueFd client(::accept(listener.get(), nullptr, nullptr));
  const int on = 1;  // as the Modbus TCP link does for its masters
  (void)::setsockopt(client.get(), IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
  std::unique_ptr<modbus_t, void (*)(modbus_t*)> slave(modbus_new_tcp("127.0.0.1", 0), modbus_free);
  serve(slave.get(), client.get());
  master.join();
  return m;
}

Measurement rtu(const ModbusCycle& c, RunPlan plan) {
  PtyPair pty = open_pty_pair();
  termios t{};
  ::tcgetattr(pty.master.get(), &t);
  ::cfmakeraw(&t);
  ::tcsetattr(pty.master.get(), TCSANOW, &t);
  std::unique_ptr<modbus_t, void (*)(modbus_t*)> slave(modbus_new_rtu("raw", 115200, 'N', 8, 1), modbus_free);
  modbus_set_slave(slave.get(), 1);
  Measurement m;
  std::thread master([&] {
    pin_to_cpu(plan.controller_cpu);
    run_master(ModbusTransport::rtu, 0, pty.slave_path, c, plan, m);
  });
  serve(slave.get(), pty.master.get());  // ends 2 s after the master's last request
  master.join();
  return m;
}

}  // namespace

Measurement modbus_raw_pingpong(ModbusTransport transport, const ModbusCycle& cycle, RunPlan plan) {
  return transport == ModbusTransport::tcp ? tcp(cycle, plan) : rtu(cycle, plan);
}

}  // namespace cadmus::bench
