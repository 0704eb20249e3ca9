// Modbus TCP (Cadmus as server) and Modbus RTU (Cadmus as slave) over libmodbus: a PLC or any
// Modbus master reads the sensors and writes the commands of the register map
// (docs/protocols.md "Modbus"; docs/wiring.md "A PLC over Modbus").
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "cadmus/link/link.hpp"
#include "cadmus/link/register_map.hpp"

namespace cadmus::link {

// Which Modbus register carries which half of a float32 (ids id and id + 1 of the map).
// high_first: register id holds bits 31..16, as in the register map ("ABCD", big-endian
// words); low_first: register id holds bits 15..0 ("CDAB", common on PLCs).
enum class WordOrder { high_first, low_first };

struct ModbusTcpSettings {
  std::string bind_address = "127.0.0.1";  // numeric IPv4; "0.0.0.0" listens on every interface
  int port = 1502;                         // 0: an ephemeral port, see Link::port()
  int max_masters = 4;                     // connections served at once; more are refused
  WordOrder word_order = WordOrder::high_first;
  // Longest gap inside one request before it is dropped as malformed.
  std::chrono::nanoseconds byte_timeout = std::chrono::milliseconds(50);
};

struct ModbusRtuSettings {
  std::string device;  // "/dev/ttyUSB0"; names the line in messages for a borrowed descriptor
  int baud = 115200;
  char parity = 'N';   // 'N', 'E' or 'O'
  int data_bits = 8;   // 7 or 8
  int stop_bits = 1;   // 1 or 2
  int unit = 1;        // the slave address, 1..247; 0 (broadcast) writes are applied unanswered
  WordOrder word_order = WordOrder::high_first;
  // Longest gap inside one frame; also the silence that ends a frame being discarded.
  std::chrono::nanoseconds byte_timeout = std::chrono::milliseconds(50);
};

// What a Modbus link has seen, beyond the common counters (every exception reply is counted
// once, under its code).
struct ModbusCounters {
  std::uint64_t requests = 0;            // complete requests addressed to this server
  std::uint64_t replies = 0;             // normal and exception replies sent
  std::uint64_t illegal_function = 0;    // exception 01: a function code not served
  std::uint64_t illegal_address = 0;     // exception 02: unmapped, wrong table or beyond 0..25
  std::uint64_t illegal_value = 0;       // exception 03: a quantity or length out of range
  std::uint64_t device_failure = 0;      // exception 04: a write after the run ended
  std::uint64_t unmapped_reads = 0;      // registers or bits asked for at an invalid address
  std::uint64_t refused_writes = 0;      // registers or bits written at a non-command address
  std::uint64_t oversized_requests = 0;  // longer than a Modbus frame may be (answered 03)
  std::uint64_t bad_crc = 0;             // RTU: frames dropped, as the standard says, unanswered
  std::uint64_t malformed_frames = 0;    // truncated, inconsistent header: dropped
  // RTU: frames for another slave address, and the frame after each (on a bus, that slave's
  // reply), ignored
  std::uint64_t other_unit = 0;
  std::uint64_t broadcasts = 0;          // RTU: unit 0 requests, applied without a reply
  std::uint64_t connections = 0;         // TCP: masters accepted
  std::uint64_t disconnections = 0;      // TCP: masters that closed (or were closed)
  std::uint64_t refused_connections = 0; // TCP: masters beyond max_masters, closed at once
};

class ModbusLink : public Link {
 public:
  [[nodiscard]] virtual ModbusCounters modbus_counters() const noexcept = 0;
};

// The Modbus tables each map onto the register map's ids (address n is register n):
//   holding registers (03, 06, 16, 23): the command registers, read and write;
//   input registers (04): the sensor registers;
//   coils (01, 05, 15): the one-register command registers, 0 or 1 (a write stores 0 or 1);
//   discrete inputs (02): the one-register sensors, on when the raw value is not 0.
// In lockstep the write that completes the command set (every command register written
// since the last step, by any master) triggers one step; its reply is sent after the step,
// so the master's next read sees the new sensors.
//
// Each factory throws cadmus::Error naming the endpoint or device and the setting: an address
// that is not numeric IPv4 or not of this machine, a port outside 0..65535 or in use, a
// max_masters below 1; a device that cannot be opened or is not a terminal, a unit outside
// 1..247, a line setting libmodbus refuses; a byte timeout that is not positive; lockstep
// with a register map that has no command register.
std::unique_ptr<ModbusLink> open_modbus_tcp(const ModbusTcpSettings& settings,
                                            RegisterMap& registers, bool lockstep);
std::unique_ptr<ModbusLink> open_modbus_rtu(const ModbusRtuSettings& settings,
                                            RegisterMap& registers, bool lockstep);
// On a terminal descriptor the caller opened and keeps owning (the master side of a pty whose
// slave a master program opens); it is made raw and non-blocking.
std::unique_ptr<ModbusLink> open_modbus_rtu_fd(int fd, const ModbusRtuSettings& settings,
                                               RegisterMap& registers, bool lockstep);

}  // namespace cadmus::link
