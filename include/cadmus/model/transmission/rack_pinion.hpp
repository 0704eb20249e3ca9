// Rack and pinion (thesis eqs. 3.8-3.12, departure D3: F = T/r, the thesis prints T r):
// x = theta r, v = omega r; with backlash d = r theta - x, F_t by the dead-zone law, T = F_t r.
#pragma once

#include <string_view>

#include "cadmus/model/transmission/parameter_checks.hpp"
#include "cadmus/model/transmission/rotary_linear_backlash.hpp"

namespace cadmus::model {

// Rigid mesh: the rack moves r per radian of the pinion, in the pinion's positive sense.
class RackPinion {
 public:
  // Throws cadmus::Error unless the pitch radius is positive.
  explicit RackPinion(double pitch_radius_m) : radius_m_(pitch_radius_m) {
    drive_checks::require_positive(part_name, "pitch radius", pitch_radius_m, "m");
  }

  // Eq. 3.8 corrected: the tooth force [N] a pinion torque produces, F = T / r.
  [[nodiscard]] double rack_force_n(double pinion_torque_nm) const noexcept {
    return pinion_torque_nm / radius_m_;
  }
  // The pinion torque [N m] that holds a force F on the rack, T = F r.
  [[nodiscard]] double pinion_torque_nm(double rack_force_n) const noexcept {
    return rack_force_n * radius_m_;
  }
  // Eq. 3.9.
  [[nodiscard]] double rack_position_m(double pinion_angle_rad) const noexcept {
    return pinion_angle_rad * radius_m_;
  }
  // Eq. 3.10.
  [[nodiscard]] double rack_speed_m_s(double pinion_speed_rad_s) const noexcept {
    return pinion_speed_rad_s * radius_m_;
  }
  // The rack's mass seen at the pinion shaft, m r^2 (equal kinetic energy).
  [[nodiscard]] double reflected_inertia_kg_m2(double rack_mass_kg) const noexcept {
    return rack_mass_kg * radius_m_ * radius_m_;
  }

  // What RotaryLinearBacklash needs: contact travel per radian and torque per newton, both r.
  [[nodiscard]] double travel_per_rad_m() const noexcept { return radius_m_; }
  [[nodiscard]] double torque_per_force_m() const noexcept { return radius_m_; }
  [[nodiscard]] double pitch_radius_m() const noexcept { return radius_m_; }

  static constexpr std::string_view part_name = "rack and pinion";

 private:
  double radius_m_;
};

// Mesh with play: d = r theta - x (eq. 3.11); the rack feels +F_t, the pinion
// the reaction -F_t r (eq. 3.12 gives its size). Built as
// RackPinionBacklash(RackPinion(r), D, k[, c]).
using RackPinionBacklash = RotaryLinearBacklash<RackPinion>;

}  // namespace cadmus::model
