// A shaft driving a linear body through a dead-zone contact (rack and pinion, eqs.
// 3.11-3.12; ball screw, eqs. 3.14-3.16 with d = x_s - x (departure D4), as in 6.3-6.4).
#pragma once

#include <concepts>
#include <string_view>

#include "cadmus/model/transmission/dead_zone.hpp"
#include "cadmus/model/transmission/dead_zone_coupling.hpp"

namespace cadmus::model {

// The rigid kinematics a backlash contact is added to: how far the contact point
// travels per radian of the shaft, the shaft torque per newton at the contact, and
// the part's name for error messages.
template <class Rigid>
concept RotaryToLinear = requires(const Rigid& rigid) {
  { rigid.travel_per_rad_m() } -> std::convertible_to<double>;
  { rigid.torque_per_force_m() } -> std::convertible_to<double>;
  { Rigid::part_name } -> std::convertible_to<std::string_view>;
};

// What the contact applies to each body, positive in its own sense.
struct RotaryLinearLoads {
  double shaft_torque_nm;
  double linear_force_n;
};

// Shaft angle and linear position are separate states of the plant. The offset
// is d = travel theta - x (positive when the shaft's side leads); the linear body
// feels +F_t and the shaft the reaction -F_t torque_per_force.
template <RotaryToLinear Rigid>
class RotaryLinearBacklash {
 public:
  // Backlash D [m] and stiffness k [N/m] along the line of motion; damping
  // [N s/m] only in contact, off by default. Throws cadmus::Error on a negative
  // backlash, stiffness or damping (the rigid part has checked itself).
  RotaryLinearBacklash(const Rigid& rigid, double backlash_m, double stiffness_n_per_m,
                       double damping_n_s_per_m = 0.0)
      : rigid_(rigid),
        coupling_(DeadZone(Rigid::part_name, backlash_m, stiffness_n_per_m, damping_n_s_per_m),
                  rigid.travel_per_rad_m(), 1.0, rigid.torque_per_force_m(), 1.0) {}

  [[nodiscard]] double offset_m(double shaft_angle_rad, double linear_position_m) const noexcept {
    return coupling_.offset_m(shaft_angle_rad, linear_position_m);
  }

  // Contact force [N] on the linear body (eq. 3.5 on d).
  [[nodiscard]] double force_n(double shaft_angle_rad, double linear_position_m,
                               double shaft_speed_rad_s = 0.0,
                               double linear_speed_m_s = 0.0) const noexcept {
    return coupling_.force_n(shaft_angle_rad, linear_position_m, shaft_speed_rad_s,
                             linear_speed_m_s);
  }

  [[nodiscard]] RotaryLinearLoads loads(double shaft_angle_rad, double linear_position_m,
                                        double shaft_speed_rad_s = 0.0,
                                        double linear_speed_m_s = 0.0) const noexcept {
    const auto l =
        coupling_.loads(shaft_angle_rad, linear_position_m, shaft_speed_rad_s, linear_speed_m_s);
    return {l.first, l.second};
  }

  // Energy [J] stored in the compressed contact.
  [[nodiscard]] double energy_j(double shaft_angle_rad, double linear_position_m) const noexcept {
    return coupling_.energy_j(shaft_angle_rad, linear_position_m);
  }

  [[nodiscard]] const Rigid& rigid() const noexcept { return rigid_; }
  [[nodiscard]] const DeadZone& contact() const noexcept { return coupling_.contact(); }

 private:
  Rigid rigid_;
  DeadZoneCoupling coupling_;
};

}  // namespace cadmus::model
