// A G-code program as a function of time: its moves one after the other, each
// on its trapezoidal feed profile, G0 at a stated rapid rate.
#pragma once

#include <cstddef>
#include <vector>

#include "cadmus/model/trajectory/feed_profile.hpp"
#include "cadmus/model/trajectory/gcode_program.hpp"
#include "cadmus/model/trajectory/path_segment.hpp"

namespace cadmus::model::trajectory {

struct FeedSettings {
  double acceleration_m_s2 = 0.5;  // along the path, every move
  double rapid_m_s = 0.1;          // G0 speed along its straight line (6 m/min)
};

struct TrajectoryPoint {
  Point position_m;
  Point velocity_m_s;
};

class Trajectory {
 public:
  // Throws cadmus::Error for settings that are not positive and finite.
  Trajectory(GcodeProgram program, const FeedSettings& feed);

  // From t = 0 at the origin to the end of the last move.
  [[nodiscard]] double duration_s() const noexcept { return duration_s_; }
  // Where the tool is and how fast it moves at time t; before 0 the origin,
  // after the end the last point at rest.
  [[nodiscard]] TrajectoryPoint at(double t_s) const noexcept;

  // Throws cadmus::Error "FILE:LINE: ..." naming the first move that takes
  // the axis outside [min, max] (and how far), or "FILE: ..." when the start
  // point already is.
  void check_travel(Axis axis, double min_m, double max_m) const;

  [[nodiscard]] const GcodeProgram& program() const noexcept { return program_; }

 private:
  GcodeProgram program_;
  std::vector<PathSegment> segments_;
  std::vector<TrapezoidProfile> profiles_;
  std::vector<double> start_s_;  // when each move begins
  double duration_s_ = 0.0;
};

}  // namespace cadmus::model::trajectory
