// Received signal strength (thesis eq. 4.3): a narrow Gaussian peak
// of 10 V when the antenna points at the satellite, with the azimuth error wrapped.
#pragma once

#include <cmath>
#include <numbers>

namespace cadmus::model::antenna {

// An angle [rad] brought into (-pi, pi]. std::remainder is exact, so the result
// differs from angle - 2 pi k only by the rounding of the double 2 pi itself.
[[nodiscard]] inline double wrap_angle_rad(double angle_rad) noexcept {
  const double r = std::remainder(angle_rad, 2.0 * std::numbers::pi);
  return r <= -std::numbers::pi ? r + 2.0 * std::numbers::pi : r;
}

inline constexpr double signal_peak_v = 10.0;          // eq. 4.3: U on target
inline constexpr double signal_beam_width_rad = 0.04;  // error at which U falls to U/e

// Eq. 4.3: U = 10 exp(-((psi_R - psi)^2 + (theta_R - theta)^2) / 0.04^2) [V], the
// azimuth error wrapped to (-pi, pi] so that a full turn is no error.
[[nodiscard]] inline double signal_strength_v(double azimuth_ref_rad, double elevation_ref_rad,
                                              double azimuth_rad, double elevation_rad) noexcept {
  const double e_az = wrap_angle_rad(azimuth_ref_rad - azimuth_rad);
  const double e_el = elevation_ref_rad - elevation_rad;
  const double w2 = signal_beam_width_rad * signal_beam_width_rad;
  return signal_peak_v * std::exp(-(e_az * e_az + e_el * e_el) / w2);
}

}  // namespace cadmus::model::antenna
