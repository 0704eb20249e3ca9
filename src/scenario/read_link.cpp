// `link:` how the controller is connected: the transport and its line or socket settings.
#include <arpa/inet.h>

#include <algorithm>

#include "cadmus/link/serial_link.hpp"
#include "section_readers.hpp"

namespace cadmus::scenario {
namespace {

void transport(SectionReader& r, const YAML::Node& n, LinkSpec& l) {
  if (const auto t = n["transport"]) {
    r.choose<Transport>(t, "transport",
                        {{"serial", Transport::serial},
                         {"udp", Transport::udp},
                         {"modbus_tcp", Transport::modbus_tcp},
                         {"modbus_rtu", Transport::modbus_rtu},
                         {"none", Transport::none}},
                        l.transport);
  } else {
    r.error(n, "link needs 'transport': serial, udp, modbus_tcp, modbus_rtu or none");
  }
}

// The Modbus keys: a TCP server listens on 1502 unless told; each key belongs to its transport.
void modbus_settings(SectionReader& r, const YAML::Node& n, LinkSpec& l) {
  const bool tcp = l.transport == Transport::modbus_tcp, rtu = l.transport == Transport::modbus_rtu;
  if (tcp && !n["port"]) l.port = 1502;
  if (const auto u = n["unit"]) {
    l.unit = static_cast<int>(r.integer(u, "unit").value_or(1));
    if (!rtu) r.error(u, "'unit' applies to transport modbus_rtu only (a TCP server answers any unit)");
    else if (l.unit < 1 || l.unit > 247) r.error(u, "unit must be a slave address 1 to 247");
  }
  if (const auto w = n["word_order"]) {
    r.choose<bool>(w, "word order", {{"high_first", false}, {"low_first", true}}, l.low_word_first);
    if (!tcp && !rtu) r.error(w, "'word_order' applies to the modbus transports only");
  }
  if (const auto m = n["max_masters"]) {
    l.max_masters = static_cast<int>(r.integer(m, "max_masters").value_or(4));
    if (!tcp) r.error(m, "'max_masters' applies to transport modbus_tcp only");
    else if (l.max_masters < 1 || l.max_masters > 32) r.error(m, "max_masters must be 1 to 32");
  }
}

// What the serial line can be opened at: the rates SerialLink knows.
void check_baud(SectionReader& r, const YAML::Node& b, int baud) {
  const auto rates = link::SerialLink::supported_baud_rates();
  if (std::find(rates.begin(), rates.end(), baud) != rates.end()) return;
  std::string list;
  for (int rate : rates) list += (list.empty() ? "" : ", ") + std::to_string(rate);
  r.error(b, "baud rate " + std::to_string(baud) + " is not supported; supported: " + list);
}

void line_settings(SectionReader& r, const YAML::Node& n, LinkSpec& l) {
  if (const auto d = n["device"]) {
    l.device_at = SectionReader::at(d);
    l.device = r.scalar(d, "serial device").value_or("");
  }
  if (const auto b = n["baud"]) {
    l.baud = static_cast<int>(r.integer(b, "baud").value_or(115200));
    if (l.transport == Transport::serial || l.transport == Transport::modbus_rtu) check_baud(r, b, l.baud);
  }
  if (const auto p = n["parity"]) {
    r.choose<char>(p, "parity", {{"none", 'N'}, {"even", 'E'}, {"odd", 'O'}, {"N", 'N'}, {"E", 'E'}, {"O", 'O'}},
                   l.parity);
  }
  if (const auto b = n["data_bits"]) l.data_bits = static_cast<int>(r.integer(b, "data bits").value_or(8));
  if (const auto s = n["stop_bits"]) l.stop_bits = static_cast<int>(r.integer(s, "stop bits").value_or(1));
}

void socket_settings(SectionReader& r, const YAML::Node& n, LinkSpec& l) {
  if (const auto b = n["bind"]) {
    l.bind_at = SectionReader::at(b);
    l.bind_address = r.scalar(b, "bind address").value_or("127.0.0.1");
    in_addr ignored{};
    const bool socket = l.transport == Transport::udp || l.transport == Transport::modbus_tcp;
    if (socket && ::inet_pton(AF_INET, l.bind_address.c_str(), &ignored) != 1) {
      r.error(b, "bind address '" + l.bind_address +
                     "' is not a numeric IPv4 address (host names are not looked up): e.g. 127.0.0.1 or 0.0.0.0");
    }
  }
  if (const auto p = n["port"]) {
    l.port = static_cast<int>(r.integer(p, "port").value_or(5600));
    if (l.port < 0 || l.port > 65535) r.error(p, "port must be 0 (any free port) to 65535");
  }
}

}  // namespace

void read_link(SectionReader& r, const YAML::Node& n, LinkSpec& l) {
  l.where = SectionReader::at(n);
  if (!r.expect_map(n, "link")) return;
  r.check_keys(n, "link", "link");
  transport(r, n, l);
  modbus_settings(r, n, l);
  line_settings(r, n, l);
  socket_settings(r, n, l);
  if (const auto t = n["inter_byte_timeout"]) {
    if (const auto v = r.number(t, "inter-byte timeout")) {
      l.inter_byte_timeout_s = *v;
      r.seconds_in_range(t, "inter_byte_timeout", *v);
    }
  }
  if ((l.transport == Transport::serial || l.transport == Transport::modbus_rtu) && l.device.empty()) {
    r.error(n, "a serial link needs 'device': a path such as /dev/ttyUSB0, or pty");
  }
}

}  // namespace cadmus::scenario
