// A G-code program's path as a polyline (path_points.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "cadmus/error.hpp"
#include "cadmus/model/trajectory/path_points.hpp"
#include "cadmus/model/trajectory/path_segment.hpp"

namespace cadmus::model::trajectory {
namespace {

bool is_arc(const Move& m) {
  return m.kind == MoveKind::arc_clockwise || m.kind == MoveKind::arc_counterclockwise;
}

// Chords of one arc: a chord spanning angle a leaves the circle by r (1 - cos(a / 2)),
// so the largest angle within the error is 2 acos(1 - e / r); never more than a quarter turn.
std::size_t chords(const Move& m, const PathSegment& segment, double chord_error_m) {
  const double radius = std::hypot(m.start.x_m - m.centre_x_m, m.start.y_m - m.centre_y_m);
  if (radius <= 0.0) return 1;
  const double sweep = segment.length_m() / radius;
  const double widest = std::min(std::numbers::pi / 2.0,
                                 2.0 * std::acos(std::max(-1.0, 1.0 - chord_error_m / radius)));
  return static_cast<std::size_t>(std::max(1.0, std::ceil(sweep / widest)));
}

}  // namespace

std::vector<Point> path_points(const GcodeProgram& program, double chord_error_m) {
  if (!(chord_error_m > 0.0) || !std::isfinite(chord_error_m)) {
    throw Error(ErrorCode::invalid_argument,
                "path points: the chord error must be positive and finite");
  }
  std::vector<Point> out{Point{}};
  for (const auto& m : program.moves) {
    const PathSegment segment(m);
    const std::size_t n = is_arc(m) ? chords(m, segment, chord_error_m) : 1;
    for (std::size_t i = 1; i < n; ++i) {
      out.push_back(
          segment.point_at(segment.length_m() * static_cast<double>(i) / static_cast<double>(n)));
    }
    out.push_back(m.end);  // the programmed end exactly
  }
  return out;
}

}  // namespace cadmus::model::trajectory
