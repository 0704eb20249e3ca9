// SIGINT and SIGTERM ask the command to stop (a run ends as interrupted, a campaign
// after its running runs, a replay at once); SIGPIPE is ignored, so that a closed pipe
// or socket is an error return, not the end of the process.
#pragma once

#include <atomic>

namespace cadmus::app {

// The flag the handlers set, for the command to poll (false until a signal came).
std::atomic<bool>& stop_flag();
// Installs the handlers and returns the flag. Until then SIGINT ends the process at once
// (while a plant compiles, say).
std::atomic<bool>& stop_on_signals();

}  // namespace cadmus::app
