// `source: gcode` (docs/scenario-format.md): one axis's position or velocity
// reference from a G-code program, as a disturbance a plant reads each step.
#pragma once

#include <filesystem>
#include <limits>

#include "cadmus/model/disturbance/recorded_source.hpp"
#include "cadmus/model/trajectory/trajectory.hpp"

namespace cadmus::model::trajectory {

enum class Quantity { position, velocity };

struct GcodeSourceSpec {
  Axis axis = Axis::x;
  Quantity quantity = Quantity::position;
  FeedSettings feed;
  double travel_min_m = -std::numeric_limits<double>::infinity();
  double travel_max_m = std::numeric_limits<double>::infinity();
};

// The trajectory sampled once per step: step k gives the value at the END of
// the step, t = (k + 1) h, the instant the sensors show after that step, so
// that a controller reading encoder and reference together sees one instant;
// after the program the last point is held (at rest). Throws the errors of
// read_gcode_file, Trajectory and check_travel (file and line of the G-code).
[[nodiscard]] RecordedSource load_gcode_source(const std::filesystem::path& path,
                                               const GcodeSourceSpec& spec, double step_s);

}  // namespace cadmus::model::trajectory
