// A pseudo-terminal pair for the serial benchmarks: the master stays with the simulator's side,
// the slave's path goes to the controller's side, as `device: pty` does (docs/links.md).
#pragma once

#include <fcntl.h>
#include <stdlib.h>

#include <string>

#include "cadmus/error.hpp"
#include "cadmus/link/unique_fd.hpp"

namespace cadmus::bench {

struct PtyPair {
  link::UniqueFd master;
  std::string slave_path;
};

inline PtyPair open_pty_pair() {
  PtyPair p;
  p.master = link::UniqueFd(posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (!p.master.valid() || grantpt(p.master.get()) != 0 || unlockpt(p.master.get()) != 0) {
    throw Error(ErrorCode::invalid_argument, "cannot create a pty pair for the serial benchmark");
  }
  p.slave_path = ptsname(p.master.get());
  return p;
}

}  // namespace cadmus::bench
