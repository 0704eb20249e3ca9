#include "controller_link.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

#include "cadmus/error.hpp"
#include "cadmus/link/modbus_link.hpp"
#include "cadmus/link/serial_link.hpp"
#include "cadmus/link/udp_link.hpp"
#include "modbus_settings.hpp"

namespace cadmus {
namespace {

std::unique_ptr<PtyPair> open_pty() {
  auto p = std::make_unique<PtyPair>();
  p->master = posix_openpt(O_RDWR | O_NOCTTY);
  if (p->master < 0 || grantpt(p->master) != 0 || unlockpt(p->master) != 0) {
    throw Error(ErrorCode::link_open,
                std::string("cannot create a pty pair for the controller link: ") + std::strerror(errno));
  }
  fcntl(p->master, F_SETFD, FD_CLOEXEC);  // the controller must not hold the master open
  p->slave_path = ptsname(p->master);
  return p;
}

// A scaled clock runs the inter-byte timeout in simulated time.
double time_scale(const scenario::ScenarioSpec& s) {
  return s.clock.mode == scenario::ClockMode::scaled ? 1.0 / s.clock.factor : 1.0;
}

link::SerialSettings serial_settings(const scenario::ScenarioSpec& s) {
  link::SerialSettings serial;
  serial.device = s.link.device;
  serial.baud = s.link.baud;
  serial.parity = s.link.parity;
  serial.data_bits = s.link.data_bits;
  serial.stop_bits = s.link.stop_bits;
  serial.inter_byte_timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(s.link.inter_byte_timeout_s * time_scale(s)));
  return serial;
}

// A serial line: `device: pty` is a pty pair Cadmus makes (the controller is
// given the slave), anything else the device itself.
template <class OnFd, class OnDevice>
void open_line(const scenario::ScenarioSpec& s, ControllerLink& out, OnFd on_fd, OnDevice on_device) {
  if (s.link.device == "pty") {
    out.pty = open_pty();
    out.device = out.pty->slave_path;
    out.link = on_fd(out.pty->master);
  } else {
    out.device = s.link.device;
    out.link = on_device();
  }
}

}  // namespace

PtyPair::~PtyPair() {
  if (master >= 0) ::close(master);
}

void ControllerLink::close() noexcept {
  link.reset();
  pty.reset();
}

ControllerLink open_controller_link(const scenario::ScenarioSpec& s, link::RegisterMap& map) {
  ControllerLink out;
  const bool lockstep = s.clock.mode == scenario::ClockMode::lockstep;
  switch (s.link.transport) {
    case scenario::Transport::none: break;
    case scenario::Transport::serial: {
      const auto serial = serial_settings(s);
      open_line(
          s, out, [&](int fd) { return link::open_serial_protoc16_fd(fd, serial, map, lockstep); },
          [&] { return link::open_serial_protoc16(serial, map, lockstep); });
      break;
    }
    case scenario::Transport::udp: {
      link::UdpSettings udp;
      udp.bind_address = s.link.bind_address;
      udp.port = s.link.port;
      out.link = link::open_udp(udp, map, lockstep);
      out.port = out.link->port();
      out.device = s.link.bind_address;
      break;
    }
    case scenario::Transport::modbus_tcp: {
      out.link = link::open_modbus_tcp(modbus_tcp_settings(s.link, time_scale(s)), map, lockstep);
      out.port = out.link->port();
      out.device = s.link.bind_address;
      break;
    }
    case scenario::Transport::modbus_rtu: {
      const auto rtu = modbus_rtu_settings(s.link, time_scale(s));
      open_line(
          s, out, [&](int fd) { return link::open_modbus_rtu_fd(fd, rtu, map, lockstep); },
          [&] { return link::open_modbus_rtu(rtu, map, lockstep); });
      break;
    }
  }
  return out;
}

}  // namespace cadmus
