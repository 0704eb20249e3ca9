// Ball screw (thesis eqs. 3.13-3.16, departure D4: d = x_s - x) and the backlash-free axis
// reduction J_eq = J + h^2 m/(4 pi^2 eta), T_f,eq = h F_f/(2 pi eta) + T_f (eqs. 6.5-6.7).
#pragma once

#include <numbers>
#include <string_view>

#include "cadmus/model/transmission/parameter_checks.hpp"
#include "cadmus/model/transmission/rotary_linear_backlash.hpp"

namespace cadmus::model {

// Lead h_s [m] is the nut travel per screw revolution; efficiency eta_s the share
// of the screw's power that reaches the nut. As in the thesis, the same relations
// hold whichever way power flows: with the nut driving the screw (braking, a
// falling z axis) the screw receives 1/eta_s of the power the nut gives up, where
// a real screw would lose some instead.
class BallScrew {
 public:
  // Throws cadmus::Error unless the lead is positive and the efficiency in (0, 1].
  BallScrew(double lead_m, double efficiency) : lead_m_(lead_m), efficiency_(efficiency) {
    drive_checks::require_positive(part_name, "lead", lead_m, "m");
    drive_checks::require_efficiency(part_name, efficiency);
  }

  // Eq. 3.13: nut force [N] from screw torque, F = T 2 pi eta / h.
  [[nodiscard]] double nut_force_n(double screw_torque_nm) const noexcept {
    return screw_torque_nm / torque_per_force_m();
  }
  // Eq. 3.16: the screw torque [N m] that a nut force F takes, T = F h / (2 pi eta).
  [[nodiscard]] double screw_torque_nm(double nut_force_n) const noexcept {
    return nut_force_n * torque_per_force_m();
  }
  // Eq. 3.15: x_s = theta h / (2 pi); a positive turn moves the nut forward.
  [[nodiscard]] double nut_position_m(double screw_angle_rad) const noexcept {
    return screw_angle_rad * travel_per_rad_m();
  }
  [[nodiscard]] double nut_speed_m_s(double screw_speed_rad_s) const noexcept {
    return screw_speed_rad_s * travel_per_rad_m();
  }

  // Eq. 6.6: inertia [kg m^2] of screw, rotor and table as one body at the screw.
  [[nodiscard]] double rigid_axis_inertia_kg_m2(double screw_inertia_kg_m2,
                                                double table_mass_kg) const {
    drive_checks::require_non_negative(part_name, "screw inertia", screw_inertia_kg_m2, "kg m^2");
    drive_checks::require_non_negative(part_name, "table mass", table_mass_kg, "kg");
    return screw_inertia_kg_m2 + table_mass_kg * lead_m_ * lead_m_ /
                                     (4 * std::numbers::pi * std::numbers::pi * efficiency_);
  }
  // Eq. 6.7: dry friction torque [N m] of the whole axis seen at the screw.
  [[nodiscard]] double rigid_axis_friction_torque_nm(double screw_friction_torque_nm,
                                                     double table_friction_force_n) const {
    drive_checks::require_non_negative(part_name, "screw friction torque", screw_friction_torque_nm,
                                       "N m");
    drive_checks::require_non_negative(part_name, "table friction force", table_friction_force_n,
                                       "N");
    return screw_torque_nm(table_friction_force_n) + screw_friction_torque_nm;
  }

  // Nut travel per radian, h / (2 pi) [m/rad].
  [[nodiscard]] double travel_per_rad_m() const noexcept {
    return lead_m_ / (2 * std::numbers::pi);
  }
  // Screw torque per newton on the nut, h / (2 pi eta) [N m/N].
  [[nodiscard]] double torque_per_force_m() const noexcept {
    return lead_m_ / (2 * std::numbers::pi * efficiency_);
  }
  [[nodiscard]] double lead_m() const noexcept { return lead_m_; }
  [[nodiscard]] double efficiency() const noexcept { return efficiency_; }

  static constexpr std::string_view part_name = "ball screw";

 private:
  double lead_m_;
  double efficiency_;
};

// Screw and nut with play (eq. 3.14 corrected, 6.3-6.4): d = x_s - x, positive when
// the thread leads the nut; the nut feels +F_t, the screw -F_t h / (2 pi eta)
// (eqs. 3.16, 6.2). Built as BallScrewBacklash(BallScrew(h, eta), D, k[, c]).
using BallScrewBacklash = RotaryLinearBacklash<BallScrew>;

}  // namespace cadmus::model
