// How a run stands: running until it ends, then why it ended. One typed value
// from the executive through the report, the monitor's status and the exit
// code of `cadmus run` (docs/cli.md).
#pragma once

#include <cstdint>
#include <string_view>

namespace cadmus::run {

enum class RunStatus : std::uint8_t {
  running,      // not ended (also: before the first step)
  finished,     // its duration, or a finish condition
  stopped,      // a stop condition, the monitor's or the API's stop
  stalled,      // lockstep: no complete set of commands within the timeout
  failed,       // a non-finite state, or a controller that exited early
  interrupted,  // SIGINT or SIGTERM
};

// "running", "finished", ...
std::string_view to_string(RunStatus status) noexcept;

}  // namespace cadmus::run
