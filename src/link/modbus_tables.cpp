// Modbus requests against the register map: the standard's checks (Modbus Application
// Protocol v1.1b3, section 6, each function's state diagram) and the accepted reads and writes.
#include "modbus_tables.hpp"

#include "cadmus/link/register_encoding.hpp"

namespace cadmus::link::modbus {
namespace {

int u16(std::span<const std::uint8_t> pdu, std::size_t at) noexcept {
  return pdu[at] << 8 | pdu[at + 1];
}

// Per function: the largest quantity the standard allows (section 6).
constexpr int max_read_bits = 2000, max_read_registers = 125, max_write_bits = 1968,
              max_write_registers = 123, max_rw_write_registers = 121;

bool quantity_ok(int q, int max) noexcept { return q >= 1 && q <= max; }

}  // namespace

Tables::Tables(RegisterMap& registers, WordOrder order) : registers_(registers) {
  for (int id = 0; id < register_count; ++id) register_at_[static_cast<std::size_t>(id)] = id;
  for (const RegisterSpec& s : registers.specs()) {
    const auto id = static_cast<std::size_t>(s.id);
    single_[id] = width(s.encoding) == 1;
    if (width(s.encoding) == 2 && order == WordOrder::low_first) {
      register_at_[id] = s.id + 1;  // the PLC's first word is the low half
      register_at_[id + 1] = s.id;
    }
  }
}

bool Tables::writes(std::uint8_t function) noexcept {
  return function == write_coil || function == write_register || function == write_coils ||
         function == write_registers || function == read_write_registers;
}

int Tables::register_of(int address) const noexcept {
  return register_at_[static_cast<std::size_t>(address)];
}

bool Tables::valid(Table table, int address) const noexcept {
  if (address < 0 || address >= register_count) return false;
  const bool command = registers_.is_command(address);
  const bool sensor = registers_.is_mapped(address) && !command;
  const bool single = single_[static_cast<std::size_t>(address)];
  switch (table) {
    case Table::coils: return command && single;
    case Table::discrete_inputs: return sensor && single;
    case Table::holding: return command;
    case Table::input: return sensor;
  }
  return false;
}

// Every address of the range must be in the table; each bad one is counted.
Exception Tables::check_range(const Range& r, bool write, ModbusCounters& counters) const noexcept {
  int bad = 0;
  for (int i = 0; i < r.quantity; ++i)
    if (!valid(r.table, r.address + i)) ++bad;
  if (bad == 0) return Exception::none;
  (write ? counters.refused_writes : counters.unmapped_reads) += static_cast<std::uint64_t>(bad);
  return Exception::illegal_address;
}

Exception Tables::check(std::span<const std::uint8_t> pdu, bool run_over,
                        ModbusCounters& counters) const noexcept {
  if (pdu.empty()) return Exception::illegal_function;
  const std::uint8_t f = pdu[0];
  const std::size_t n = pdu.size();
  switch (f) {
    case read_coils:
    case read_discrete_inputs:
    case read_holding:
    case read_input: {
      const bool bits = f == read_coils || f == read_discrete_inputs;
      if (n != 5 || !quantity_ok(u16(pdu, 3), bits ? max_read_bits : max_read_registers))
        return Exception::illegal_value;
      const Table t = f == read_coils ? Table::coils
                      : f == read_discrete_inputs ? Table::discrete_inputs
                      : f == read_holding         ? Table::holding
                                                  : Table::input;
      return check_range({t, u16(pdu, 1), u16(pdu, 3)}, false, counters);
    }
    case write_coil:
    case write_register: {
      if (n != 5) return Exception::illegal_value;
      if (f == write_coil && u16(pdu, 3) != 0xFF00 && u16(pdu, 3) != 0)
        return Exception::illegal_value;
      if (run_over) return Exception::device_failure;
      return check_range({f == write_coil ? Table::coils : Table::holding, u16(pdu, 1), 1}, true,
                         counters);
    }
    case write_coils:
    case write_registers: {
      const bool bits = f == write_coils;
      if (n < 6) return Exception::illegal_value;
      const int q = u16(pdu, 3);
      const std::size_t bytes = bits ? static_cast<std::size_t>((q + 7) / 8) : 2u * static_cast<std::size_t>(q);
      if (!quantity_ok(q, bits ? max_write_bits : max_write_registers) || pdu[5] != bytes ||
          n != 6 + bytes)
        return Exception::illegal_value;
      if (run_over) return Exception::device_failure;
      return check_range({bits ? Table::coils : Table::holding, u16(pdu, 1), q}, true, counters);
    }
    case read_write_registers: {
      if (n < 10) return Exception::illegal_value;
      const int rq = u16(pdu, 3), wq = u16(pdu, 7);
      if (!quantity_ok(rq, max_read_registers) || !quantity_ok(wq, max_rw_write_registers) ||
          pdu[9] != 2 * wq || n != 10 + 2u * static_cast<std::size_t>(wq))
        return Exception::illegal_value;
      if (run_over) return Exception::device_failure;
      const Exception w = check_range({Table::holding, u16(pdu, 5), wq}, true, counters);
      const Exception r = check_range({Table::holding, u16(pdu, 1), rq}, false, counters);
      return w != Exception::none ? w : r;
    }
    default:
      return Exception::illegal_function;
  }
}

bool Tables::apply_writes(std::span<const std::uint8_t> pdu) noexcept {
  bool any = false;
  auto store = [&](int address, std::uint16_t raw) {
    any = registers_.write_raw(register_of(address), raw) || any;
  };
  switch (pdu[0]) {
    case write_coil: store(u16(pdu, 1), u16(pdu, 3) == 0xFF00 ? 1 : 0); break;
    case write_register: store(u16(pdu, 1), static_cast<std::uint16_t>(u16(pdu, 3))); break;
    case write_coils:
      for (int i = 0; i < u16(pdu, 3); ++i)
        store(u16(pdu, 1) + i, (pdu[6 + static_cast<std::size_t>(i / 8)] >> (i % 8)) & 1);
      break;
    case write_registers:
      for (int i = 0; i < u16(pdu, 3); ++i)
        store(u16(pdu, 1) + i, static_cast<std::uint16_t>(u16(pdu, 6 + 2 * static_cast<std::size_t>(i))));
      break;
    case read_write_registers:
      for (int i = 0; i < u16(pdu, 7); ++i)
        store(u16(pdu, 5) + i, static_cast<std::uint16_t>(u16(pdu, 10 + 2 * static_cast<std::size_t>(i))));
      break;
    default: break;
  }
  return any;
}

void Tables::read_range(const Range& r, TableImage& image) noexcept {
  for (int a = r.address; a < r.address + r.quantity; ++a) {
    const std::uint16_t raw = registers_.read_raw(register_of(a));
    const auto i = static_cast<std::size_t>(a);
    switch (r.table) {
      case Table::coils: image.coils[i] = raw != 0; break;
      case Table::discrete_inputs: image.discrete_inputs[i] = raw != 0; break;
      case Table::holding: image.holding[i] = raw; break;
      case Table::input: image.input[i] = raw; break;
    }
  }
}

void Tables::take_reads(std::span<const std::uint8_t> pdu, TableImage& image) noexcept {
  switch (pdu[0]) {
    case read_coils: read_range({Table::coils, u16(pdu, 1), u16(pdu, 3)}, image); break;
    case read_discrete_inputs:
      read_range({Table::discrete_inputs, u16(pdu, 1), u16(pdu, 3)}, image);
      break;
    case read_holding:
    case read_write_registers: read_range({Table::holding, u16(pdu, 1), u16(pdu, 3)}, image); break;
    case read_input: read_range({Table::input, u16(pdu, 1), u16(pdu, 3)}, image); break;
    default: break;
  }
}

int Tables::read_quantity(std::span<const std::uint8_t> pdu) noexcept {
  return pdu[0] <= read_input || pdu[0] == read_write_registers ? u16(pdu, 3) : 0;
}

int Tables::write_quantity(std::span<const std::uint8_t> pdu) noexcept {
  switch (pdu[0]) {
    case write_coil:
    case write_register: return 1;
    case write_coils:
    case write_registers: return u16(pdu, 3);
    case read_write_registers: return u16(pdu, 7);
    default: return 0;
  }
}

}  // namespace cadmus::link::modbus
