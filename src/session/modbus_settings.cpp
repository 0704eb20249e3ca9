#include "modbus_settings.hpp"

#include <chrono>

namespace cadmus {
namespace {

std::chrono::nanoseconds byte_timeout(const scenario::LinkSpec& l, double time_scale) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(l.inter_byte_timeout_s * time_scale));
}

link::WordOrder word_order(const scenario::LinkSpec& l) {
  return l.low_word_first ? link::WordOrder::low_first : link::WordOrder::high_first;
}

}  // namespace

link::ModbusTcpSettings modbus_tcp_settings(const scenario::LinkSpec& l, double time_scale) {
  link::ModbusTcpSettings s;
  s.bind_address = l.bind_address;
  s.port = l.port;
  s.max_masters = l.max_masters;
  s.word_order = word_order(l);
  s.byte_timeout = byte_timeout(l, time_scale);
  return s;
}

link::ModbusRtuSettings modbus_rtu_settings(const scenario::LinkSpec& l, double time_scale) {
  link::ModbusRtuSettings s;
  s.device = l.device;
  s.baud = l.baud;
  s.parity = l.parity;
  s.data_bits = l.data_bits;
  s.stop_bits = l.stop_bits;
  s.unit = l.unit;
  s.word_order = word_order(l);
  s.byte_timeout = byte_timeout(l, time_scale);
  return s;
}

}  // namespace cadmus
