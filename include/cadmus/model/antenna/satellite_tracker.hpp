// The satellite the antenna tracks (thesis listing B.5): a circular
// orbit over a turning Earth, seen from the antenna as azimuth and elevation.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "cadmus/error.hpp"

namespace cadmus::model::antenna {

// Orbit and site, listing B.5. node_longitude_rad is the listing's "ascending
// node at 90 degrees" restated in Earth-fixed terms (docs/models/antenna.md): the
// listing counts its orbital phase from the orbit's southern apex, 90 degrees
// before the node, and starts the Earth's turn at -0.01 rad, which puts the node
// at 90 + 90 degrees + 0.01 rad east of the antenna when the run starts.
struct OrbitParameters {
  double earth_radius_m = 6371e3;
  double altitude_m = 200e3;
  double period_s = 1800.0;  // sped up for the course
  double inclination_rad = 15.0 * std::numbers::pi / 180.0;
  // Earth-fixed longitude of the ascending node at t = 0 (east positive).
  double node_longitude_rad = std::numbers::pi + 0.01;
  double sidereal_day_s = 86164.091;  // one turn of the Earth
  double antenna_latitude_rad = 0.0;
  double antenna_longitude_rad = 0.0;
  double rise_elevation_rad = -1.0 * std::numbers::pi / 180.0;  // t = 0 is this crossing
};

// Seen from the antenna, in its local frame i = east, j = north, k = up:
// azimuth from east towards north (counter-clockwise seen from above), in
// (-pi, pi]; elevation above the horizon, in [-pi/2, pi/2].
struct LookAngles {
  double azimuth_rad;
  double elevation_rad;
};

class SatelliteTracker {
 public:
  // Throws cadmus::Error when a parameter is out of range or the orbit never
  // climbs above the rise elevation as seen from the antenna.
  explicit SatelliteTracker(const OrbitParameters& p = {}) : p_(checked(p)) {
    orbit_radius_m_ = p_.earth_radius_m + p_.altitude_m;
    mean_motion_rad_s_ = 2.0 * std::numbers::pi / p_.period_s;
    earth_rate_rad_s_ = 2.0 * std::numbers::pi / p_.sidereal_day_s;
    rise_phase_rad_ = find_rise_phase();
    set_time_s_ = find_set_time();
    culmination_time_s_ = find_culmination();
  }

  // Look angles at time t [s] after the rise.
  [[nodiscard]] LookAngles look_angles(double t_s) const noexcept {
    return look_angles_at(rise_phase_rad_ + mean_motion_rad_s_ * t_s, t_s);
  }

  // Argument of latitude at t = 0 [rad, in [0, 2 pi)]: the phase that makes t = 0 the rise.
  [[nodiscard]] double rise_phase_rad() const noexcept { return rise_phase_rad_; }
  // Time [s] after the rise at which the elevation falls back through the rise
  // elevation: the pass's duration.
  [[nodiscard]] double set_time_s() const noexcept { return set_time_s_; }
  // Time [s] of the highest elevation in the pass, and that elevation.
  [[nodiscard]] double culmination_time_s() const noexcept { return culmination_time_s_; }
  [[nodiscard]] double max_elevation_rad() const noexcept {
    return look_angles(culmination_time_s_).elevation_rad;
  }
  [[nodiscard]] const OrbitParameters& parameters() const noexcept { return p_; }

  // Look angles for argument of latitude u [rad] at time t [s] (the Earth's
  // turn is counted from t = 0, when the Earth-fixed frame is the inertial one).
  [[nodiscard]] LookAngles look_angles_at(double u_rad, double t_s) const noexcept {
    // Satellite in Earth-fixed coordinates (x to latitude 0 longitude 0, z north):
    // the node's longitude drifts west as the Earth turns east under the orbit.
    const double node = p_.node_longitude_rad - earth_rate_rad_s_ * t_s;
    const double cn = std::cos(node), sn = std::sin(node);
    const double cu = std::cos(u_rad), su = std::sin(u_rad);
    const double ci = std::cos(p_.inclination_rad), si = std::sin(p_.inclination_rad);
    const double r = orbit_radius_m_;
    const double sx = r * (cn * cu - sn * ci * su);
    const double sy = r * (sn * cu + cn * ci * su);
    const double sz = r * (si * su);
    // Antenna site and its east, north, up unit vectors.
    const double cl = std::cos(p_.antenna_latitude_rad), sl = std::sin(p_.antenna_latitude_rad);
    const double co = std::cos(p_.antenna_longitude_rad), so = std::sin(p_.antenna_longitude_rad);
    const double dx = sx - p_.earth_radius_m * cl * co;
    const double dy = sy - p_.earth_radius_m * cl * so;
    const double dz = sz - p_.earth_radius_m * sl;
    const double east = -so * dx + co * dy;
    const double north = -sl * co * dx - sl * so * dy + cl * dz;
    const double up = cl * co * dx + cl * so * dy + sl * dz;
    return {std::atan2(north, east), std::atan2(up, std::hypot(east, north))};
  }

 private:
  static constexpr double two_pi = 2.0 * std::numbers::pi;
  // Coarse scan resolutions, then bisection: the scan brackets the crossing, the
  // bisection halves the bracket until it stops shrinking (at most 200 halvings).
  static constexpr int phase_scan_points = 3600;  // 0.1 degree of orbit
  static constexpr double time_scan_s = 1.0;      // 0.2 degree of orbit at 1800 s
  static constexpr int max_halvings = 200;

  static OrbitParameters checked(const OrbitParameters& p) {
    require(p.earth_radius_m > 0.0 && std::isfinite(p.earth_radius_m), "Earth radius",
            p.earth_radius_m, "m");
    require(p.altitude_m > 0.0 && std::isfinite(p.altitude_m), "altitude", p.altitude_m, "m");
    require(p.period_s > 0.0 && std::isfinite(p.period_s), "period", p.period_s, "s");
    require(p.sidereal_day_s > p.period_s && std::isfinite(p.sidereal_day_s),
            "sidereal day (longer than the orbit period)", p.sidereal_day_s, "s");
    require(std::abs(p.inclination_rad) <= std::numbers::pi, "inclination", p.inclination_rad,
            "rad");
    require(std::abs(p.antenna_latitude_rad) <= std::numbers::pi / 2, "antenna latitude",
            p.antenna_latitude_rad, "rad");
    require(std::isfinite(p.node_longitude_rad) && std::isfinite(p.antenna_longitude_rad),
            "longitudes", p.node_longitude_rad, "rad");
    require(std::abs(p.rise_elevation_rad) < std::numbers::pi / 2, "rise elevation",
            p.rise_elevation_rad, "rad");
    return p;
  }

  static void require(bool ok, const char* what, double value, const char* unit) {
    if (!ok) {
      throw Error(ErrorCode::invalid_argument,
                  std::string("satellite: bad ") + what + " " + std::to_string(value) + " " + unit);
    }
  }

  // Elevation above the rise level at t = 0 for argument of latitude u.
  [[nodiscard]] double rise_margin(double u_rad) const noexcept {
    return look_angles_at(u_rad, 0.0).elevation_rad - p_.rise_elevation_rad;
  }
  // The same along the pass: phase and Earth both move with t.
  [[nodiscard]] double pass_margin(double t_s) const noexcept {
    return look_angles(t_s).elevation_rad - p_.rise_elevation_rad;
  }

  // Bisection of f on [lo, hi] with f(lo) and f(hi) of opposite signs.
  template <class F>
  [[nodiscard]] static double bisect(F f, double lo, double hi) noexcept {
    const bool rising = f(lo) < 0.0;
    for (int k = 0; k < max_halvings; ++k) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;  // the bracket is two adjacent doubles
      ((f(mid) < 0.0) == rising ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }

  // At t = 0 the orbit (a fixed circle) enters the visible cap once per turn:
  // find the scan interval where the margin goes from below to at-or-above zero,
  // then bisect it. The satellite moves with increasing u, so this is a rise.
  [[nodiscard]] double find_rise_phase() const {
    const double du = two_pi / phase_scan_points;
    for (int k = 0; k < phase_scan_points; ++k) {
      const double lo = k * du, hi = (k + 1) * du;
      if (rise_margin(lo) < 0.0 && rise_margin(hi) >= 0.0) {
        return bisect([this](double x) { return rise_margin(x); }, lo, hi);
      }
    }
    throw Error(ErrorCode::invalid_argument,
                "satellite: the orbit never rises above " +
                    std::to_string(p_.rise_elevation_rad * 180.0 / std::numbers::pi) +
                    " degrees as seen from the antenna");
  }

  // First downward crossing after the rise, within one orbit period. A pass
  // already below the rise level after the first scan step only grazed it.
  [[nodiscard]] double find_set_time() const {
    const int n = static_cast<int>(std::ceil(p_.period_s / time_scan_s));
    if (pass_margin(time_scan_s) >= 0.0) {
      for (int k = 2; k <= n; ++k) {
        const double lo = (k - 1) * time_scan_s, hi = k * time_scan_s;
        if (pass_margin(lo) >= 0.0 && pass_margin(hi) < 0.0) {
          return bisect([this](double t) { return pass_margin(t); }, lo, hi);
        }
      }
    }
    throw Error(ErrorCode::invalid_argument,
                "satellite: the pass does not climb and set within one orbit period");
  }

  // Golden-section search for the highest elevation on [0, set time]; the
  // elevation of one pass has a single maximum. The bracket shrinks by 0.618
  // per iteration; 100 iterations take it far below one ulp of the pass length.
  [[nodiscard]] double find_culmination() const noexcept {
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    double a = 0.0, b = set_time_s_;
    double c = b - g * (b - a), d = a + g * (b - a);
    double fc = pass_margin(c), fd = pass_margin(d);
    for (int k = 0; k < 100 && b - a > 1e-9; ++k) {
      if (fc > fd) {
        b = d, d = c, fd = fc;
        c = b - g * (b - a), fc = pass_margin(c);
      } else {
        a = c, c = d, fc = fd;
        d = a + g * (b - a), fd = pass_margin(d);
      }
    }
    return 0.5 * (a + b);
  }

  OrbitParameters p_;
  double orbit_radius_m_ = 0.0;
  double mean_motion_rad_s_ = 0.0;
  double earth_rate_rad_s_ = 0.0;
  double rise_phase_rad_ = 0.0;
  double set_time_s_ = 0.0;
  double culmination_time_s_ = 0.0;
};

}  // namespace cadmus::model::antenna
