// What a real-time run asks of the operating system: SCHED_FIFO at the given
// priority, all memory locked (no page faults in the loop), and optionally one
// CPU. Each refusal becomes a warning, not an error: the run goes on, and says
// plainly that its timing is not guaranteed.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario_spec.hpp"

namespace cadmus::run {

// For the calling thread. Returns the warnings (empty when everything was granted).
std::vector<std::string> prepare_realtime(const scenario::ClockSpec& clock);

}  // namespace cadmus::run
