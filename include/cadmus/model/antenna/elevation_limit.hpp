// Elevation end stops (thesis listing B.3): the elevation is kept in
// [0, pi] by a restoring torque proportional to the overshoot.
#pragma once

#include <numbers>

namespace cadmus::model::antenna {

// Elevation kept in [0, pi] (listing B.3): a restoring torque of 2500 N m/rad
// times the overshoot beyond either end, zero inside.
[[nodiscard]] inline double elevation_limit_torque_nm(
    double theta_rad, double stiffness_nm_per_rad = 2500.0) noexcept {
  if (theta_rad < 0.0) return -stiffness_nm_per_rad * theta_rad;
  if (theta_rad > std::numbers::pi) return stiffness_nm_per_rad * (std::numbers::pi - theta_rad);
  return 0.0;
}

}  // namespace cadmus::model::antenna
