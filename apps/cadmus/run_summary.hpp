// What `cadmus run` and `cadmus grade` print about a run that has ended: how
// it ended, its timing, the events applied, the link and register counters,
// the recordings and the score.
#pragma once

#include <string>

#include "cadmus/error.hpp"
#include "cadmus/run/run_report.hpp"

namespace cadmus::app {

std::string run_summary(const run::RunReport& report);

// Exit status of `cadmus run` for a run that ended this way (docs/cli.md).
int exit_status(run::RunStatus status) noexcept;
// Exit status for an error that stopped a command before or during a run.
int exit_status(ErrorCode code) noexcept;

}  // namespace cadmus::app
