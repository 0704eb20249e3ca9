// The geometry of one move: a straight line in space or a circular arc in the
// XY plane (G2/G3), parametrised by the distance s travelled along it.
#pragma once

#include <utility>

#include "cadmus/model/trajectory/gcode_program.hpp"

namespace cadmus::model::trajectory {

enum class Axis { x = 0, y = 1, z = 2 };

[[nodiscard]] double coordinate(const Point& p, Axis axis) noexcept;

class PathSegment {
 public:
  // A line from start to end; or an arc of the move's kind about its centre.
  explicit PathSegment(const Move& move);

  [[nodiscard]] double length_m() const noexcept { return length_m_; }
  // The point at distance s from the start, s clamped to [0, length].
  [[nodiscard]] Point point_at(double s_m) const noexcept;
  // The unit direction of travel at s (zero for a segment of no length).
  [[nodiscard]] Point direction_at(double s_m) const noexcept;
  // The smallest and largest coordinate on one axis over the whole segment,
  // an arc's quadrant points included.
  [[nodiscard]] std::pair<double, double> extent_m(Axis axis) const noexcept;

 private:
  bool arc_ = false;
  Point start_, end_;
  double centre_x_m_ = 0.0, centre_y_m_ = 0.0;
  double radius_m_ = 0.0;
  double start_angle_rad_ = 0.0;
  double sweep_rad_ = 0.0;  // signed: positive counter-clockwise
  double length_m_ = 0.0;
};

}  // namespace cadmus::model::trajectory
