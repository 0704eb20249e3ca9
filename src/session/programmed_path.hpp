// The path a scenario's G-code program commands, for the monitor's CNC view
// (docs/monitor.md): read from the program its `source: gcode` position
// references name, so that the page draws what the plant is told, never a guess.
#pragma once

#include "cadmus/monitor/monitor_server.hpp"
#include "scenario/scenario_spec.hpp"

namespace cadmus {

// An arc's chords leave the circle by at most this: a few counts of the CNC scenarios'
// encoders (0.25 um of table), far below the position errors the view shows (tens of um).
inline constexpr double programmed_path_chord_error_m = 1e-6;

// Empty (no points) when no disturbance is a G-code position reference. The program
// is the one the first such reference names; an axis whose reference names another
// program, or has none, keeps its coordinate as that program gives it but names no
// variable. Each coordinate is scaled as its reference is (`scale`). Throws the G-code
// reader's errors (FILE:LINE), which resolving the scenario has already raised.
monitor::ProgrammedPath programmed_path(const scenario::ScenarioSpec& spec);

}  // namespace cadmus
