// Ideal gear pair (thesis eqs. 3.1-3.3): T2 = -T1 N2/N1 and theta1/theta2 = omega1/omega2
// = -N2/N1; an external mesh reverses the direction, power passes unchanged.
#pragma once

#include <string>

#include "cadmus/error.hpp"

namespace cadmus::model {

// Both shafts are measured in one common positive sense, hence the minus signs.
// Shaft 1 is the driving (input) gear with N1 teeth, shaft 2 the driven one.
class GearPair {
 public:
  // Throws cadmus::Error unless both tooth counts are positive.
  GearPair(int input_teeth, int output_teeth)
      : input_teeth_(input_teeth), output_teeth_(output_teeth) {
    check_teeth("input teeth", input_teeth);
    check_teeth("output teeth", output_teeth);
  }

  // Gear ratio N_g = N2/N1 (> 1 for a reduction).
  [[nodiscard]] double ratio() const noexcept {
    return static_cast<double>(output_teeth_) / static_cast<double>(input_teeth_);
  }

  // Eq. 3.1: torque on the driven shaft for a drive torque on the input shaft.
  [[nodiscard]] double output_torque_nm(double input_torque_nm) const noexcept {
    return -input_torque_nm * ratio();
  }
  // Eq. 3.3: omega2 = -omega1 N1/N2.
  [[nodiscard]] double output_speed_rad_s(double input_speed_rad_s) const noexcept {
    return -input_speed_rad_s / ratio();
  }
  // Eq. 3.2: theta2 = -theta1 N1/N2 (angles counted from a common meshed start).
  [[nodiscard]] double output_angle_rad(double input_angle_rad) const noexcept {
    return -input_angle_rad / ratio();
  }
  // The inverse of eq. 3.3: the input speed that drives the output at omega2.
  [[nodiscard]] double input_speed_rad_s(double output_speed_rad_s) const noexcept {
    return -output_speed_rad_s * ratio();
  }
  // The drive torque the input shaft must supply to hold a torque T2 on the output.
  [[nodiscard]] double input_torque_nm(double output_torque_nm) const noexcept {
    return -output_torque_nm / ratio();
  }
  // An output-side inertia seen from the input shaft, J2 / N_g^2 (equal kinetic energy).
  [[nodiscard]] double reflected_inertia_kg_m2(double output_inertia_kg_m2) const noexcept {
    return output_inertia_kg_m2 / (ratio() * ratio());
  }

  [[nodiscard]] int input_teeth() const noexcept { return input_teeth_; }
  [[nodiscard]] int output_teeth() const noexcept { return output_teeth_; }

 private:
  static void check_teeth(const char* name, int teeth) {
    if (teeth <= 0) {
      throw Error(
          ErrorCode::invalid_argument,
          std::string("gear pair: ") + name + " must be positive, got " + std::to_string(teeth));
    }
  }

  int input_teeth_;
  int output_teeth_;
};

}  // namespace cadmus::model
