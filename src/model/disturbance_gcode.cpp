// `source: gcode`: a G-code trajectory sampled per step (gcode_source.hpp).
#include <cmath>
#include <vector>

#include "cadmus/model/trajectory/gcode_source.hpp"

namespace cadmus::model::trajectory {

RecordedSource load_gcode_source(const std::filesystem::path& path, const GcodeSourceSpec& spec,
                                 double step_s) {
  const Trajectory trajectory(read_gcode_file(path), spec.feed);
  trajectory.check_travel(spec.axis, spec.travel_min_m, spec.travel_max_m);
  // Samples k = 0 .. n at t = (k + 1) h, through the last move's end; the
  // record then holds its last value (the end point, at rest).
  const auto n = static_cast<std::size_t>(std::ceil(trajectory.duration_s() / step_s)) + 1;
  std::vector<double> values(n);
  for (std::size_t k = 0; k < n; ++k) {
    const TrajectoryPoint p = trajectory.at(static_cast<double>(k + 1) * step_s);
    values[k] = coordinate(spec.quantity == Quantity::position ? p.position_m : p.velocity_m_s,
                           spec.axis);
  }
  return RecordedSource(std::move(values), RecordWindow{0, std::nullopt, RecordEnd::hold_last},
                        step_s, "G-code file '" + path.string() + "'");
}

}  // namespace cadmus::model::trajectory
