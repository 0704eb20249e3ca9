// The master's side of the Modbus benchmark, the same in the lockstep run and in the raw
// ping-pong: a libmodbus master on TCP loopback or on a pty's slave, and one PLC-style
// cycle: read the sensor block (FC 04), run the law, write the command block (FC 16).
#pragma once

#include <modbus/modbus.h>

#include <memory>
#include <string>

#include "link_bench.hpp"

namespace cadmus::bench {

enum class ModbusTransport { tcp, rtu };

struct MasterDeleter {
  void operator()(modbus_t* m) const {
    modbus_close(m);
    modbus_free(m);
  }
};
using ModbusMaster = std::unique_ptr<modbus_t, MasterDeleter>;

// Connects to 127.0.0.1:port (tcp) or opens `device` at 115200 8N1 as unit 1 (rtu); null
// with the problem noted in m.
inline ModbusMaster connect_master(ModbusTransport t, int port, const std::string& device,
                                   Measurement& m) {
  ModbusMaster master(t == ModbusTransport::tcp ? modbus_new_tcp("127.0.0.1", port)
                                                : modbus_new_rtu(device.c_str(), 115200, 'N', 8, 1));
  if (master) {
    modbus_set_slave(master.get(), 1);
    modbus_set_response_timeout(master.get(), 2, 0);
    if (modbus_connect(master.get()) == 0) return master;
  }
  m.problem += std::string(m.problem.empty() ? "" : "; ") + "master: cannot connect: " + modbus_strerror(errno);
  return nullptr;
}

// The registers one cycle moves: `reads` input registers from read_first, `writes` holding
// registers from write_first (the spindle scenarios: 1..2 read, 0 written).
struct ModbusCycle {
  int read_first = 1, reads = 2;
  int write_first = 0, writes = 1;
};

}  // namespace cadmus::bench
