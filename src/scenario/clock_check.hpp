// The clock against the plant it runs: a realtime or scaled run waits a wall
// period of sampling period / factor between steps, counted in whole
// nanoseconds, which must be at least 1 and must not overflow.
#pragma once

#include "plantdef/diagnostics.hpp"
#include "scenario_spec.hpp"

namespace cadmus::scenario {

// The wall period in seconds the executive waits per step; 0 for a clock without one.
double wall_period_s(const ClockSpec& clock, double sample_time_s);

// An error at the clock's `factor` (or the clock) when that period rounds to 0 ns or is
// beyond format::max_seconds.
void check_wall_period(const ClockSpec& clock, double sample_time_s, plantdef::Diagnostics& d);

}  // namespace cadmus::scenario
