#include "start_checks.hpp"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "cadmus/link/unique_fd.hpp"
#include "run/controller_process.hpp"

namespace cadmus {
namespace {

using scenario::Transport;

// Empty when a socket of `type` can be bound to `address` (port 0: any free one, so
// nothing is held and nothing collides with the run's own port); else why not.
std::string bind_problem(const std::string& address, int type) {
  addrinfo hints{};
  hints.ai_socktype = type;
  hints.ai_flags = AI_NUMERICHOST | AI_PASSIVE;
  addrinfo* found = nullptr;
  const std::string numeric = address == "localhost" ? "127.0.0.1" : address;
  if (::getaddrinfo(numeric.c_str(), "0", &hints, &found) != 0 || !found) return "is not a numeric address";
  link::UniqueFd fd(::socket(found->ai_family, type | SOCK_CLOEXEC, 0));
  const bool bound = fd.valid() && ::bind(fd.get(), found->ai_addr, found->ai_addrlen) == 0;
  const int error = errno;
  ::freeaddrinfo(found);
  if (bound) return "";
  if (error == EADDRNOTAVAIL) return "is not an address of this machine";
  return std::string("cannot be bound: ") + std::strerror(error);
}

void check_link(const scenario::LinkSpec& l, plantdef::Diagnostics& d) {
  const auto at = [&](const plantdef::Location& field) { return field.line ? field : l.where; };
  if (l.transport == Transport::udp || l.transport == Transport::modbus_tcp) {
    const int type = l.transport == Transport::udp ? SOCK_DGRAM : SOCK_STREAM;
    if (const auto problem = bind_problem(l.bind_address, type); !problem.empty()) {
      d.error(at(l.bind_at), "link bind address '" + l.bind_address + "' " + problem);
    }
  }
  if ((l.transport == Transport::serial || l.transport == Transport::modbus_rtu) && !l.device.empty() &&
      l.device != "pty") {
    std::error_code ec;
    if (!std::filesystem::exists(l.device, ec)) {
      d.error(at(l.device_at), "serial device '" + l.device +
                                   "' does not exist (is the adapter plugged in? `device: pty` makes a pty pair)");
    }
  }
}

// As run::ControllerProcess finds it (run::find_controller): a path with a slash from
// the folder it runs in, else PATH, else this build's firmware folder.
void check_controller(const scenario::ControllerSpec& c, const std::string& scenario_folder,
                      plantdef::Diagnostics& d) {
  if (c.command.empty()) return;
  const std::string& program = c.command[0];
  if (program.find('{') != std::string::npos) return;  // {device} or {port}: known only at start
  const std::string folder = c.run_folder(scenario_folder);
  if (!run::find_controller(program, folder).empty()) return;
  const std::string where =
      program.find('/') != std::string::npos
          ? "no executable file at that path (from " + std::filesystem::absolute(folder).lexically_normal().string() + ")"
          : "not found on PATH nor among this build's controllers";
  const bool written_here = c.program_at.line || c.where.line;
  d.error(c.program_at.line ? c.program_at : c.where,
          std::string(written_here ? "" : "the controller given for this run: ") + "cannot start controller '" +
              program + "': " + where);
}

}  // namespace

void check_startable(const scenario::ScenarioSpec& spec, plantdef::Diagnostics& diagnostics) {
  check_link(spec.link, diagnostics);
  if (spec.monitor.enabled) {
    if (const auto problem = bind_problem(spec.monitor.bind_address, SOCK_STREAM); !problem.empty()) {
      diagnostics.error(spec.monitor.bind_at, "monitor bind address '" + spec.monitor.bind_address + "' " + problem);
    }
  }
  if (spec.controller) check_controller(*spec.controller, spec.folder, diagnostics);
}

}  // namespace cadmus
