// The path a G-code program commands as a polyline, for drawing it (the monitor's
// CNC view): the origin, then every move's end, with each arc cut into chords.
#pragma once

#include <vector>

#include "cadmus/model/trajectory/gcode_program.hpp"

namespace cadmus::model::trajectory {

// From the origin (where every program starts) through each move's programmed end
// point exactly; an arc gets as many equal chords as keep every chord within
// `chord_error_m` of the circle (its sagitta), at least one per quarter turn.
// Throws cadmus::Error (invalid_argument) unless chord_error_m is positive and finite.
[[nodiscard]] std::vector<Point> path_points(const GcodeProgram& program, double chord_error_m);

}  // namespace cadmus::model::trajectory
