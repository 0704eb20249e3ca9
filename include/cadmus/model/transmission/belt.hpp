// Two-pulley belt (thesis eqs. 3.17-3.21): rigid, omega2/omega1 = r1/r2 and T2/T1 = r2/r1
// (departure D5: the thesis prints r1/r2); elastic, span force f = k (r1 theta1 - r2 theta2).
#pragma once

#include <cmath>
#include <string_view>

#include "cadmus/model/transmission/dead_zone.hpp"
#include "cadmus/model/transmission/dead_zone_coupling.hpp"
#include "cadmus/model/transmission/parameter_checks.hpp"
#include "cadmus/model/transmission/shaft_torques.hpp"

namespace cadmus::model {

// Inextensible (timing) belt: both pulleys turn the same way, one belt speed.
class RigidBelt {
 public:
  // Throws cadmus::Error unless both radii are positive.
  RigidBelt(double driving_radius_m, double driven_radius_m)
      : r1_m_(driving_radius_m), r2_m_(driven_radius_m) {
    drive_checks::require_positive(part, "driving pulley radius", driving_radius_m, "m");
    drive_checks::require_positive(part, "driven pulley radius", driven_radius_m, "m");
  }

  // Speed reduction r2/r1 (> 1 when the driven pulley is larger).
  [[nodiscard]] double ratio() const noexcept { return r2_m_ / r1_m_; }

  // Eq. 3.18: omega2 = omega1 r1/r2.
  [[nodiscard]] double output_speed_rad_s(double input_speed_rad_s) const noexcept {
    return input_speed_rad_s * r1_m_ / r2_m_;
  }
  [[nodiscard]] double output_angle_rad(double input_angle_rad) const noexcept {
    return input_angle_rad * r1_m_ / r2_m_;
  }
  // Eq. 3.17 corrected: the belt tension T1/r1 acts on r2, so T2 = T1 r2/r1.
  [[nodiscard]] double output_torque_nm(double input_torque_nm) const noexcept {
    return input_torque_nm * r2_m_ / r1_m_;
  }
  // The driven side's inertia seen at the driving shaft, J2 (r1/r2)^2.
  [[nodiscard]] double reflected_inertia_kg_m2(double driven_inertia_kg_m2) const noexcept {
    return driven_inertia_kg_m2 / (ratio() * ratio());
  }

  [[nodiscard]] double driving_radius_m() const noexcept { return r1_m_; }
  [[nodiscard]] double driven_radius_m() const noexcept { return r2_m_; }

 private:
  static constexpr std::string_view part = "belt";
  double r1_m_;
  double r2_m_;
};

// Creep-theory belt: each of the two spans is a spring k; their tensions change
// by +-f, so each pulley feels 2 r f. The plant carries theta1, omega1, theta2,
// omega2 and integrates
//   J1 omega1' = T1 - 2 r1 f,   J2 omega2' = T2 + 2 r2 f   (eqs. 3.19-3.20),
// adding the torques this class returns. Without damping elsewhere (bearing
// friction, a load) the pulleys oscillate against each other forever. The two
// spans together are one spring 2k along the rims: a dead-zone coupling without play.
class ElasticBelt {
 public:
  // Throws cadmus::Error unless both radii and the span stiffness are positive.
  ElasticBelt(double driving_radius_m, double driven_radius_m, double span_stiffness_n_per_m)
      : coupling_(
            DeadZone(part, 0.0,
                     2 * drive_checks::require_positive(part, "span stiffness",
                                                        span_stiffness_n_per_m, "N/m")),
            drive_checks::require_positive(part, "driving pulley radius", driving_radius_m, "m"),
            drive_checks::require_positive(part, "driven pulley radius", driven_radius_m, "m"),
            driving_radius_m, driven_radius_m),
        r1_m_(driving_radius_m),
        r2_m_(driven_radius_m),
        k_n_per_m_(span_stiffness_n_per_m) {}

  // Belt stretch [m]: how far the driving pulley's rim leads the driven one's.
  [[nodiscard]] double stretch_m(double driving_angle_rad, double driven_angle_rad) const noexcept {
    return coupling_.offset_m(driving_angle_rad, driven_angle_rad);
  }

  // Eq. 3.21: spring force [N] of one span, f = k (r1 theta1 - r2 theta2).
  [[nodiscard]] double span_force_n(double driving_angle_rad,
                                    double driven_angle_rad) const noexcept {
    return k_n_per_m_ * stretch_m(driving_angle_rad, driven_angle_rad);
  }

  // The belt's torques in eqs. 3.19-3.20: -2 r1 f on the driving shaft, +2 r2 f on the driven.
  [[nodiscard]] ShaftTorques torques_nm(double driving_angle_rad,
                                        double driven_angle_rad) const noexcept {
    const auto l = coupling_.loads(driving_angle_rad, driven_angle_rad, 0.0, 0.0);
    return {l.first, l.second};
  }

  // Energy [J] in both spans, 2 x k s^2 / 2.
  [[nodiscard]] double energy_j(double driving_angle_rad, double driven_angle_rad) const noexcept {
    return coupling_.energy_j(driving_angle_rad, driven_angle_rad);
  }

  // Angular frequency [rad/s] of the pulleys swinging against each other,
  // sqrt(2 k (r1^2/J1 + r2^2/J2)); choose the step so RK4's h times it stays small.
  [[nodiscard]] double natural_frequency_rad_s(double driving_inertia_kg_m2,
                                               double driven_inertia_kg_m2) const {
    drive_checks::require_positive(part, "driving pulley inertia", driving_inertia_kg_m2, "kg m^2");
    drive_checks::require_positive(part, "driven pulley inertia", driven_inertia_kg_m2, "kg m^2");
    return std::sqrt(
        2 * k_n_per_m_ *
        (r1_m_ * r1_m_ / driving_inertia_kg_m2 + r2_m_ * r2_m_ / driven_inertia_kg_m2));
  }

  [[nodiscard]] double driving_radius_m() const noexcept { return r1_m_; }
  [[nodiscard]] double driven_radius_m() const noexcept { return r2_m_; }
  [[nodiscard]] double span_stiffness_n_per_m() const noexcept { return k_n_per_m_; }

 private:
  static constexpr std::string_view part = "belt";

  DeadZoneCoupling coupling_;
  double r1_m_;
  double r2_m_;
  double k_n_per_m_;
};

}  // namespace cadmus::model
