// Motor under direct torque control, envelope A (thesis eq. 3.22): the rated
// torque up to the rated speed, constant power T_r w_r / |w| up to the peak
// speed, nothing beyond. Saturation per eq. 3.23 with departure D6 (docs/sources.md).
#pragma once

#include <cmath>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/torque_saturation.hpp"

namespace cadmus::model {

class TorqueEnvelopeA {
 public:
  // Throws cadmus::Error unless 0 < rated torque, 0 < rated speed <= peak speed.
  TorqueEnvelopeA(double rated_torque_nm, double rated_speed_rad_s, double peak_speed_rad_s)
      : rated_torque_nm_(rated_torque_nm),
        rated_speed_rad_s_(rated_speed_rad_s),
        peak_speed_rad_s_(peak_speed_rad_s) {
    if (!(rated_torque_nm > 0.0) || !std::isfinite(rated_torque_nm)) {
      throw Error(ErrorCode::invalid_argument, "envelope A: rated torque must be positive, got " +
                                                   std::to_string(rated_torque_nm) + " N m");
    }
    if (!(rated_speed_rad_s > 0.0) || !(peak_speed_rad_s >= rated_speed_rad_s) ||
        !std::isfinite(peak_speed_rad_s)) {
      throw Error(ErrorCode::invalid_argument,
                  "envelope A: need 0 < rated speed <= peak speed, got " +
                      std::to_string(rated_speed_rad_s) + " and " +
                      std::to_string(peak_speed_rad_s) + " rad/s");
    }
  }

  // Largest torque magnitude the drive can deliver at this shaft speed.
  [[nodiscard]] double max_torque_nm(double speed_rad_s) const noexcept {
    const double w = std::abs(speed_rad_s);
    if (w <= rated_speed_rad_s_) return rated_torque_nm_;
    if (w <= peak_speed_rad_s_) return rated_torque_nm_ * rated_speed_rad_s_ / w;
    return 0.0;
  }

  // The command limited to the envelope, symmetric in sign (eq. 3.23, departure D6).
  [[nodiscard]] double output_torque_nm(double command_nm, double speed_rad_s) const noexcept {
    return saturate_torque_nm(command_nm, max_torque_nm(speed_rad_s));
  }

  [[nodiscard]] double rated_power_w() const noexcept {
    return rated_torque_nm_ * rated_speed_rad_s_;
  }

 private:
  double rated_torque_nm_;
  double rated_speed_rad_s_;
  double peak_speed_rad_s_;
};

}  // namespace cadmus::model
