// Wind load on the antenna dish (thesis eqs. 4.4-4.13): drag of a
// hollow spherical cap by wind angle, and its torques about the two antenna axes.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "cadmus/error.hpp"

namespace cadmus::model::antenna {

// Frame: i = east, j = north, k = up. Angles: azimuth psi from east towards
// north, elevation theta above the horizon; the dish's concave face looks along
//   u = (cos psi cos theta, sin psi cos theta, sin theta)                (eq. 4.4)
// and the wind moves along (travels towards) u_w, given by its own yaw and pitch.
struct DishGeometry {
  double frontal_radius_m = 0.45;    // r, thesis 4.3.2
  double curvature_radius_m = 0.75;  // r_c, thesis 4.3.2
  double pressure_arm_m = 0.3;       // r_m, pivot to centre of pressure: not in the source
  double air_density_kg_m3 = 1.204;  // rho, air at 20 degrees C
};

struct WindTorques {
  double azimuth_nm;    // about k, positive turning psi up
  double elevation_nm;  // about (sin psi, -cos psi, 0), positive turning theta up
};

// A unit vector from a yaw (from east towards north) and a pitch (above the horizon).
struct Direction {
  double x, y, z;
  [[nodiscard]] static Direction from_angles(double yaw_rad, double pitch_rad) noexcept {
    const double cp = std::cos(pitch_rad);
    return {std::cos(yaw_rad) * cp, std::sin(yaw_rad) * cp, std::sin(pitch_rad)};
  }
};

class DishWindLoad {
 public:
  // Throws cadmus::Error unless 0 < r <= r_c, r_m >= 0 and rho >= 0.
  explicit DishWindLoad(const DishGeometry& g = {}) : g_(checked(g)) {
    const double alpha = std::asin(g_.frontal_radius_m / g_.curvature_radius_m);  // eq. 4.7
    side_area_m2_ = g_.curvature_radius_m * g_.curvature_radius_m *
                    (alpha - std::cos(alpha) * std::sin(alpha));  // eq. 4.6
    frontal_area_m2_ = std::numbers::pi * g_.frontal_radius_m * g_.frontal_radius_m;
  }

  // cos gamma for the dish looking along u and wind travelling along u_w.
  // Convention (departure D10 in docs/sources.md, eq. 4.5): gamma = 0 when the wind blows into the
  // concave face, i.e. travels against u, so cos gamma = -u . u_w.
  [[nodiscard]] static double cos_wind_angle(const Direction& u, const Direction& u_w) noexcept {
    return std::clamp(-(u.x * u_w.x + u.y * u_w.y + u.z * u_w.z), -1.0, 1.0);
  }

  // Eq. 4.8: A_d = A_s + (A - A_s) |cos gamma| [m^2].
  [[nodiscard]] double drag_area_m2(double cos_gamma) const noexcept {
    return side_area_m2_ + (frontal_area_m2_ - side_area_m2_) * std::abs(cos_gamma);
  }

  // Eq. 4.9 with (1 + cos 2 gamma)/2 = cos^2 gamma: 1.42 at 0 (concave face
  // upwind, Munson's cup), 0.4 at 90 degrees (Peterka), 0.95 at 180 (convex face upwind).
  [[nodiscard]] static double drag_coefficient(double cos_gamma) noexcept {
    const double c2 = cos_gamma * cos_gamma;
    return cos_gamma >= 0.0 ? 0.4 + 1.02 * c2 : 0.4 + 0.55 * c2;
  }

  // Eq. 4.10: F_d = rho/2 v^2 C_d A_d [N] for wind speed v [m/s].
  [[nodiscard]] double drag_force_n(double cos_gamma, double speed_m_s) const noexcept {
    return 0.5 * g_.air_density_kg_m3 * speed_m_s * speed_m_s * drag_coefficient(cos_gamma) *
           drag_area_m2(cos_gamma);
  }

  // Eqs. 4.11-4.13: the drag F_d u_w acting at r_m u; its moment about the pivot
  // r_m u x F_d u_w, taken about the axis each drive turns (see antenna.md for why
  // k is the azimuth axis and (sin psi, -cos psi, 0) the elevation one).
  [[nodiscard]] WindTorques torques_nm(double psi_rad, double theta_rad, const Direction& u_w,
                                       double speed_m_s) const noexcept {
    const Direction u = Direction::from_angles(psi_rad, theta_rad);
    const double f = drag_force_n(cos_wind_angle(u, u_w), speed_m_s) * g_.pressure_arm_m;
    // m = u x u_w, scaled by r_m F_d.
    const double mx = u.y * u_w.z - u.z * u_w.y;
    const double my = u.z * u_w.x - u.x * u_w.z;
    const double mz = u.x * u_w.y - u.y * u_w.x;
    return {f * mz, f * (std::sin(psi_rad) * mx - std::cos(psi_rad) * my)};
  }

  [[nodiscard]] double side_area_m2() const noexcept { return side_area_m2_; }
  [[nodiscard]] double frontal_area_m2() const noexcept { return frontal_area_m2_; }
  [[nodiscard]] const DishGeometry& geometry() const noexcept { return g_; }

 private:
  static DishGeometry checked(const DishGeometry& g) {
    auto refuse = [](const char* what, double v) {
      throw Error(ErrorCode::invalid_argument,
                  std::string("dish wind load: ") + what + ", got " + std::to_string(v));
    };
    if (!(g.frontal_radius_m > 0.0) || !std::isfinite(g.frontal_radius_m))
      refuse("frontal radius must be positive [m]", g.frontal_radius_m);
    if (!(g.curvature_radius_m >= g.frontal_radius_m) || !std::isfinite(g.curvature_radius_m))
      refuse("radius of curvature must be at least the frontal radius [m]", g.curvature_radius_m);
    if (!(g.pressure_arm_m >= 0.0) || !std::isfinite(g.pressure_arm_m))
      refuse("pressure arm must be non-negative [m]", g.pressure_arm_m);
    if (!(g.air_density_kg_m3 >= 0.0) || !std::isfinite(g.air_density_kg_m3))
      refuse("air density must be non-negative [kg/m^3]", g.air_density_kg_m3);
    return g;
  }

  DishGeometry g_;
  double side_area_m2_ = 0.0;
  double frontal_area_m2_ = 0.0;
};

}  // namespace cadmus::model::antenna
