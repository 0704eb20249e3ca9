// `link:` how the controller is connected: the transport and its line or socket settings.
#include "section_readers.hpp"

namespace cadmus::scenario {
namespace {

void transport(SectionReader& r, const YAML::Node& n, LinkSpec& l) {
  if (const auto t = n["transport"]) {
    r.choose<Transport>(t, "transport",
                        {{"serial", Transport::serial}, {"udp", Transport::udp}, {"none", Transport::none}},
                        l.transport);
  } else {
    r.error(n, "link needs 'transport': serial, udp or none");
  }
}

void line_settings(SectionReader& r, const YAML::Node& n, LinkSpec& l) {
  if (const auto d = n["device"]) l.device = r.scalar(d, "serial device").value_or("");
  if (const auto b = n["baud"]) l.baud = static_cast<int>(r.integer(b, "baud").value_or(115200));
  if (const auto p = n["parity"]) {
    r.choose<char>(p, "parity", {{"none", 'N'}, {"even", 'E'}, {"odd", 'O'}, {"N", 'N'}, {"E", 'E'}, {"O", 'O'}},
                   l.parity);
  }
  if (const auto b = n["data_bits"]) l.data_bits = static_cast<int>(r.integer(b, "data bits").value_or(8));
  if (const auto s = n["stop_bits"]) l.stop_bits = static_cast<int>(r.integer(s, "stop bits").value_or(1));
}

void socket_settings(SectionReader& r, const YAML::Node& n, LinkSpec& l) {
  if (const auto b = n["bind"]) l.bind_address = r.scalar(b, "bind address").value_or("127.0.0.1");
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
  line_settings(r, n, l);
  socket_settings(r, n, l);
  if (const auto t = n["inter_byte_timeout"]) {
    if (const auto v = r.number(t, "inter-byte timeout")) {
      l.inter_byte_timeout_s = *v;
      r.seconds_in_range(t, "inter_byte_timeout", *v);
    }
  }
  if (l.transport == Transport::serial && l.device.empty()) {
    r.error(n, "a serial link needs 'device': a path such as /dev/ttyUSB0, or pty");
  }
}

}  // namespace cadmus::scenario
