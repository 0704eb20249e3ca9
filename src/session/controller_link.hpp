// The controller's end of a run: the link a scenario asks for (a serial
// device, a pty pair Cadmus creates, a UDP socket), with what the controller
// must be told to reach it.
#pragma once

#include <memory>
#include <string>

#include "cadmus/link/link.hpp"
#include "cadmus/link/register_map.hpp"
#include "scenario/scenario_spec.hpp"

namespace cadmus {

// A pty pair for `device: pty`: Cadmus keeps the master, the controller gets
// the slave's path.
struct PtyPair {
  int master = -1;
  std::string slave_path;
  PtyPair() = default;
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;
  ~PtyPair();
};

struct ControllerLink {
  std::unique_ptr<link::Link> link;
  std::unique_ptr<PtyPair> pty;
  std::string device;  // what the controller is given: a device path, or the UDP address
  int port = 0;        // UDP: the bound port

  // Closes the link first, then the pty (the controller then sees the hang-up).
  void close() noexcept;
};

// Throws cadmus::Error (link_open, bind) naming the device or address.
ControllerLink open_controller_link(const scenario::ScenarioSpec& s, link::RegisterMap& map);

}  // namespace cadmus
