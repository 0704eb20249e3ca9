// The four Modbus tables over the register map: which address a request may use, what an
// exception it earns, and the reads and writes of an accepted one (docs/protocols.md
// "Modbus"). Transport-free: a request is its PDU, function code first.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "cadmus/link/modbus_link.hpp"
#include "cadmus/link/register_map.hpp"

namespace cadmus::link::modbus {

// The Modbus exception codes the server answers with (0: none, the request is served).
enum class Exception : std::uint8_t {
  none = 0,
  illegal_function = 1,
  illegal_address = 2,
  illegal_value = 3,
  device_failure = 4,
};

// The function codes served.
inline constexpr std::uint8_t read_coils = 0x01, read_discrete_inputs = 0x02,
                              read_holding = 0x03, read_input = 0x04, write_coil = 0x05,
                              write_register = 0x06, write_coils = 0x0F, write_registers = 0x10,
                              read_write_registers = 0x17;

// The values the tables show a read, laid out as libmodbus's mapping wants them.
struct TableImage {
  std::array<std::uint8_t, register_count> coils{};
  std::array<std::uint8_t, register_count> discrete_inputs{};
  std::array<std::uint16_t, register_count> holding{};
  std::array<std::uint16_t, register_count> input{};
};

class Tables {
 public:
  Tables(RegisterMap& registers, WordOrder order);

  // The exception a request earns, in the standard's order: an unserved function (01), then
  // a quantity or length out of range (03), then an address not in the table (02); writes
  // once the run is over get 04. Counts unmapped reads and refused writes.
  Exception check(std::span<const std::uint8_t> pdu, bool run_over,
                  ModbusCounters& counters) const noexcept;
  // Stores the writes of a checked request in the register map; true when any was stored.
  bool apply_writes(std::span<const std::uint8_t> pdu) noexcept;
  // Takes the reads of a checked request from the register map into `image`.
  void take_reads(std::span<const std::uint8_t> pdu, TableImage& image) noexcept;

  [[nodiscard]] static bool writes(std::uint8_t function) noexcept;
  // Registers or bits a checked request reads, and writes.
  [[nodiscard]] static int read_quantity(std::span<const std::uint8_t> pdu) noexcept;
  [[nodiscard]] static int write_quantity(std::span<const std::uint8_t> pdu) noexcept;

 private:
  enum class Table { coils, discrete_inputs, holding, input };
  struct Range {
    Table table;
    int address;
    int quantity;
  };

  [[nodiscard]] bool valid(Table table, int address) const noexcept;
  [[nodiscard]] int register_of(int address) const noexcept;
  Exception check_range(const Range& r, bool write, ModbusCounters& counters) const noexcept;
  void read_range(const Range& r, TableImage& image) noexcept;

  RegisterMap& registers_;
  // By register id: the id of the register the Modbus address carries (word order applied),
  // and whether it is one register wide (coils and discrete inputs need that).
  std::array<int, register_count> register_at_{};
  std::array<bool, register_count> single_{};
};

}  // namespace cadmus::link::modbus
