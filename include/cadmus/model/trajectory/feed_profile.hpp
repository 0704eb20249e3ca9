// The speed along one move: a trapezoid that starts and ends at rest
// (docs/models/trajectory.md). The axis accelerates at a constant rate up to
// the programmed speed, cruises, and decelerates at the same rate so that it
// stops exactly at the move's end; a move too short to reach the speed is a
// triangle with peak sqrt(L a). Stopping at every corner keeps the path exact
// (no corner rounding) at the cost of time.
#pragma once

namespace cadmus::model::trajectory {

class TrapezoidProfile {
 public:
  // Throws cadmus::Error unless length >= 0 and speed, acceleration > 0 (all finite).
  TrapezoidProfile(double length_m, double speed_m_s, double acceleration_m_s2);

  [[nodiscard]] double duration_s() const noexcept { return 2.0 * ramp_s_ + cruise_s_; }
  [[nodiscard]] double peak_speed_m_s() const noexcept { return peak_m_s_; }
  // Distance travelled and speed at time t from the move's start; t is
  // clamped to [0, duration].
  [[nodiscard]] double distance_at(double t_s) const noexcept;
  [[nodiscard]] double speed_at(double t_s) const noexcept;

 private:
  double length_m_;
  double acceleration_m_s2_;
  double peak_m_s_ = 0.0;
  double ramp_s_ = 0.0;    // time to reach the peak speed
  double cruise_s_ = 0.0;  // time at the peak speed
};

}  // namespace cadmus::model::trajectory
