// What a scenario needs of this machine, checked when the session is opened
// (so by `run --check` too) rather than found missing when the run starts:
// the addresses it binds are this machine's, the serial device is there, the
// controller program can be found.
#pragma once

#include "plantdef/diagnostics.hpp"
#include "scenario/scenario_spec.hpp"

namespace cadmus {

void check_startable(const scenario::ScenarioSpec& spec, plantdef::Diagnostics& diagnostics);

}  // namespace cadmus
