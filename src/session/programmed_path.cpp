// A scenario's programmed tool path (programmed_path.hpp).
#include "programmed_path.hpp"

#include <filesystem>

#include "cadmus/model/trajectory/path_points.hpp"

namespace cadmus {
namespace {

bool is_position_reference(const scenario::DisturbanceBinding& b) {
  return b.kind == scenario::SourceKind::gcode && b.quantity == "position";
}

int axis_index(const std::string& axis) { return axis == "y" ? 1 : axis == "z" ? 2 : 0; }

}  // namespace

monitor::ProgrammedPath programmed_path(const scenario::ScenarioSpec& spec) {
  monitor::ProgrammedPath path;
  std::array<double, 3> scale{1.0, 1.0, 1.0};
  for (const auto& b : spec.disturbances) {
    if (!is_position_reference(b)) continue;
    if (path.file.empty()) path.file = b.file;
    if (b.file != path.file) continue;
    const int a = axis_index(b.axis);
    path.variables[a] = b.variable.text();
    scale[a] = b.scale;
  }
  if (path.file.empty()) return path;
  const auto program =
      model::trajectory::read_gcode_file(std::filesystem::path(spec.folder) / path.file);
  path.chord_error_m = programmed_path_chord_error_m;
  for (const auto& p : model::trajectory::path_points(program, path.chord_error_m)) {
    path.points.push_back({scale[0] * p.x_m, scale[1] * p.y_m, scale[2] * p.z_m});
  }
  return path;
}

}  // namespace cadmus
