// Lines and XY arcs by distance along them (path_segment.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "cadmus/model/trajectory/path_segment.hpp"

namespace cadmus::model::trajectory {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// The counter-clockwise angle from a to b in (0, 2 pi]: an arc that ends where
// it starts goes once round.
double ccw_sweep(double a, double b) {
  double d = std::fmod(b - a, two_pi);
  if (d <= 0.0) d += two_pi;
  return d;
}

}  // namespace

double coordinate(const Point& p, Axis axis) noexcept {
  switch (axis) {
    case Axis::x: return p.x_m;
    case Axis::y: return p.y_m;
    case Axis::z: return p.z_m;
  }
  return 0.0;
}

PathSegment::PathSegment(const Move& move) : start_(move.start), end_(move.end) {
  arc_ = move.kind == MoveKind::arc_clockwise || move.kind == MoveKind::arc_counterclockwise;
  if (!arc_) {
    length_m_ = std::hypot(end_.x_m - start_.x_m, end_.y_m - start_.y_m, end_.z_m - start_.z_m);
    return;
  }
  centre_x_m_ = move.centre_x_m;
  centre_y_m_ = move.centre_y_m;
  radius_m_ = std::hypot(start_.x_m - centre_x_m_, start_.y_m - centre_y_m_);
  start_angle_rad_ = std::atan2(start_.y_m - centre_y_m_, start_.x_m - centre_x_m_);
  const double end_angle = std::atan2(end_.y_m - centre_y_m_, end_.x_m - centre_x_m_);
  const bool same_point = end_.x_m == start_.x_m && end_.y_m == start_.y_m;
  if (move.kind == MoveKind::arc_counterclockwise) {
    sweep_rad_ = same_point ? two_pi : ccw_sweep(start_angle_rad_, end_angle);
  } else {
    sweep_rad_ = same_point ? -two_pi : -ccw_sweep(end_angle, start_angle_rad_);
  }
  length_m_ = radius_m_ * std::abs(sweep_rad_);
}

Point PathSegment::point_at(double s_m) const noexcept {
  if (length_m_ == 0.0) return start_;
  const double s = std::clamp(s_m, 0.0, length_m_);
  if (s == length_m_) return end_;  // the programmed end exactly, not a rounded one
  const double f = s / length_m_;
  if (!arc_) {
    return {start_.x_m + f * (end_.x_m - start_.x_m), start_.y_m + f * (end_.y_m - start_.y_m),
            start_.z_m + f * (end_.z_m - start_.z_m)};
  }
  const double a = start_angle_rad_ + f * sweep_rad_;
  return {centre_x_m_ + radius_m_ * std::cos(a), centre_y_m_ + radius_m_ * std::sin(a), start_.z_m};
}

Point PathSegment::direction_at(double s_m) const noexcept {
  if (length_m_ == 0.0) return {};
  if (!arc_) {
    return {(end_.x_m - start_.x_m) / length_m_, (end_.y_m - start_.y_m) / length_m_,
            (end_.z_m - start_.z_m) / length_m_};
  }
  const double a = start_angle_rad_ + std::clamp(s_m / length_m_, 0.0, 1.0) * sweep_rad_;
  const double turn = sweep_rad_ > 0.0 ? 1.0 : -1.0;  // counter-clockwise: +90 degrees from the radius
  return {-turn * std::sin(a), turn * std::cos(a), 0.0};
}

std::pair<double, double> PathSegment::extent_m(Axis axis) const noexcept {
  double lo = std::min(coordinate(start_, axis), coordinate(end_, axis));
  double hi = std::max(coordinate(start_, axis), coordinate(end_, axis));
  if (!arc_ || axis == Axis::z) return {lo, hi};
  // The arc reaches centre +- r on this axis where its angle passes 0 or pi
  // (x) or pi/2 or 3 pi/2 (y).
  const double first = axis == Axis::x ? 0.0 : std::numbers::pi / 2.0;
  const double centre = axis == Axis::x ? centre_x_m_ : centre_y_m_;
  for (int k = 0; k < 2; ++k) {
    const double extreme = first + k * std::numbers::pi;
    const double from = sweep_rad_ > 0.0 ? start_angle_rad_ : start_angle_rad_ + sweep_rad_;
    const bool passed = ccw_sweep(from, extreme) <= std::abs(sweep_rad_);
    if (passed) {
      const double value = centre + (k == 0 ? radius_m_ : -radius_m_);
      lo = std::min(lo, value);
      hi = std::max(hi, value);
    }
  }
  return {lo, hi};
}

}  // namespace cadmus::model::trajectory
