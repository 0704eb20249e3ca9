// The trapezoidal speed profile of one move (feed_profile.hpp).
#include <algorithm>
#include <cmath>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/trajectory/feed_profile.hpp"

namespace cadmus::model::trajectory {

TrapezoidProfile::TrapezoidProfile(double length_m, double speed_m_s, double acceleration_m_s2)
    : length_m_(length_m), acceleration_m_s2_(acceleration_m_s2) {
  if (!(length_m >= 0.0) || !std::isfinite(length_m) || !(speed_m_s > 0.0) ||
      !std::isfinite(speed_m_s) || !(acceleration_m_s2 > 0.0) || !std::isfinite(acceleration_m_s2)) {
    throw Error(ErrorCode::invalid_argument,
                "feed profile: length must be >= 0 and speed and acceleration positive, got " +
                    std::to_string(length_m) + " m, " + std::to_string(speed_m_s) + " m/s, " +
                    std::to_string(acceleration_m_s2) + " m/s^2");
  }
  // Accelerating to v and back covers v^2 / a; a shorter move peaks lower.
  peak_m_s_ = std::min(speed_m_s, std::sqrt(length_m * acceleration_m_s2));
  if (peak_m_s_ == 0.0) return;
  ramp_s_ = peak_m_s_ / acceleration_m_s2;
  cruise_s_ = std::max(0.0, (length_m - peak_m_s_ * ramp_s_) / peak_m_s_);
}

double TrapezoidProfile::speed_at(double t_s) const noexcept {
  const double t = std::clamp(t_s, 0.0, duration_s());
  if (t < ramp_s_) return acceleration_m_s2_ * t;
  if (t <= ramp_s_ + cruise_s_) return peak_m_s_;
  return std::max(0.0, acceleration_m_s2_ * (duration_s() - t));
}

double TrapezoidProfile::distance_at(double t_s) const noexcept {
  const double t = std::clamp(t_s, 0.0, duration_s());
  const double ramp_distance = 0.5 * peak_m_s_ * ramp_s_;
  if (t < ramp_s_) return 0.5 * acceleration_m_s2_ * t * t;
  if (t <= ramp_s_ + cruise_s_) return ramp_distance + peak_m_s_ * (t - ramp_s_);
  const double left = duration_s() - t;  // time to the stop
  return std::clamp(length_m_ - 0.5 * acceleration_m_s2_ * left * left, 0.0, length_m_);
}

}  // namespace cadmus::model::trajectory
