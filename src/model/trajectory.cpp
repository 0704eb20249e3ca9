// A program's moves laid end to end in time (trajectory.hpp).
#include "cadmus/model/trajectory/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cadmus/error.hpp"

namespace cadmus::model::trajectory {
namespace {

const char* axis_name(Axis axis) { return axis == Axis::x ? "X" : axis == Axis::y ? "Y" : "Z"; }

void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw Error(ErrorCode::invalid_argument,
                std::string("trajectory: ") + what + " must be positive and finite, got " +
                    std::to_string(value));
  }
}

}  // namespace

Trajectory::Trajectory(GcodeProgram program, const FeedSettings& feed) : program_(std::move(program)) {
  require_positive(feed.acceleration_m_s2, "acceleration");
  require_positive(feed.rapid_m_s, "rapid rate");
  double t = 0.0;
  for (const Move& m : program_.moves) {
    segments_.emplace_back(m);
    const double speed = m.kind == MoveKind::rapid ? feed.rapid_m_s : m.feed_m_s;
    profiles_.emplace_back(segments_.back().length_m(), speed, feed.acceleration_m_s2);
    start_s_.push_back(t);
    t += profiles_.back().duration_s();
  }
  duration_s_ = t;
}

TrajectoryPoint Trajectory::at(double t_s) const noexcept {
  if (segments_.empty() || !(t_s > 0.0)) return {};
  // The last move that has started by t (the first move's start is 0).
  const auto it = std::upper_bound(start_s_.begin(), start_s_.end(), t_s);
  const auto i = static_cast<std::size_t>(it - start_s_.begin()) - 1;
  const double local = t_s - start_s_[i];
  const double s = profiles_[i].distance_at(local);
  const double v = profiles_[i].speed_at(local);
  const Point d = segments_[i].direction_at(s);
  return {segments_[i].point_at(s), {v * d.x_m, v * d.y_m, v * d.z_m}};
}

void Trajectory::check_travel(Axis axis, double min_m, double max_m) const {
  auto outside = [&](double lo, double hi) -> double {  // how far, 0 when inside
    return std::max({0.0, min_m - lo, hi - max_m});
  };
  auto limits = [&] {
    std::ostringstream s;
    s << "travel [" << min_m * 1e3 << ", " << max_m * 1e3 << "] mm";
    return s.str();
  };
  if (outside(0.0, 0.0) > 0.0) {
    throw Error(ErrorCode::invalid_argument, program_.file + ": the program starts at " +
                                                 axis_name(axis) + " = 0, outside the axis's " +
                                                 limits());
  }
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const auto [lo, hi] = segments_[i].extent_m(axis);
    if (const double by = outside(lo, hi); by > 0.0) {
      std::ostringstream s;
      s << program_.file << ":" << program_.moves[i].line << ": this move takes " << axis_name(axis)
        << " to " << (lo < min_m ? lo : hi) * 1e3 << " mm, " << by * 1e3
        << " mm beyond the axis's " << limits();
      throw Error(ErrorCode::invalid_argument, s.str());
    }
  }
}

}  // namespace cadmus::model::trajectory
