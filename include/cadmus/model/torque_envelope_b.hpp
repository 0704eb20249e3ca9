// Servo motor under torque control, envelope B (thesis eq. 6.14, departure D20):
// T_max = T_r + m_T |w| below the rated speed, P_r / |w| above, P_r = (T_r + m_T w_r) w_r.
#pragma once

#include <cmath>
#include <string_view>

#include "cadmus/model/torque_saturation.hpp"
#include "cadmus/model/transmission/parameter_checks.hpp"

namespace cadmus::model {

// T_r is the stall torque (at standstill; Table 6.1 calls it the rated torque),
// m_T <= 0 the slope of the linear drop up to the rated speed w_r. The power at
// w_r carries on as the constant-power limit, so T_max is continuous at w_r.
class TorqueEnvelopeB {
 public:
  // Throws cadmus::Error unless T_r > 0, w_r > 0, m_T <= 0 and T_r + m_T w_r > 0.
  TorqueEnvelopeB(double stall_torque_nm, double rated_speed_rad_s,
                  double torque_slope_nm_s_per_rad)
      : stall_torque_nm_(stall_torque_nm),
        rated_speed_rad_s_(rated_speed_rad_s),
        slope_nm_s_per_rad_(torque_slope_nm_s_per_rad) {
    drive_checks::require_positive(part, "stall torque", stall_torque_nm, "N m");
    drive_checks::require_positive(part, "rated speed", rated_speed_rad_s, "rad/s");
    drive_checks::require_non_positive(part, "torque-speed slope", torque_slope_nm_s_per_rad,
                                       "N m s/rad");
    if (!(rated_torque_nm() > 0.0)) {
      drive_checks::reject(part, "torque at rated speed (stall torque + slope x rated speed)",
                           "positive", rated_torque_nm(), "N m");
    }
  }

  // Largest torque magnitude [N m] the drive delivers at this shaft speed.
  [[nodiscard]] double max_torque_nm(double speed_rad_s) const noexcept {
    const double w = std::abs(speed_rad_s);
    if (w < rated_speed_rad_s_) return stall_torque_nm_ + slope_nm_s_per_rad_ * w;
    return rated_power_w() / w;
  }

  // The command limited to the envelope, symmetric in sign (eq. 3.23 corrected).
  [[nodiscard]] double output_torque_nm(double command_nm, double speed_rad_s) const noexcept {
    return saturate_torque_nm(command_nm, max_torque_nm(speed_rad_s));
  }

  // Torque [N m] at the rated speed, T_r + m_T w_r.
  [[nodiscard]] double rated_torque_nm() const noexcept {
    return stall_torque_nm_ + slope_nm_s_per_rad_ * rated_speed_rad_s_;
  }
  // P_r = (T_r + m_T w_r) w_r [W].
  [[nodiscard]] double rated_power_w() const noexcept {
    return rated_torque_nm() * rated_speed_rad_s_;
  }

  [[nodiscard]] double stall_torque_nm() const noexcept { return stall_torque_nm_; }
  [[nodiscard]] double rated_speed_rad_s() const noexcept { return rated_speed_rad_s_; }
  [[nodiscard]] double torque_slope_nm_s_per_rad() const noexcept { return slope_nm_s_per_rad_; }

 private:
  static constexpr std::string_view part = "envelope B";
  double stall_torque_nm_;
  double rated_speed_rad_s_;
  double slope_nm_s_per_rad_;
};

}  // namespace cadmus::model
