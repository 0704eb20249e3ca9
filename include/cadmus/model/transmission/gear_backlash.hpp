// Gear pair with dead-zone backlash (thesis eqs. 3.4-3.7): d = r1 theta1 - r2 theta2 along
// the pitch line, F_t by the dead-zone law, torques F_t r1 and F_t r2 of opposite sign.
#pragma once

#include <string_view>

#include "cadmus/model/transmission/dead_zone.hpp"
#include "cadmus/model/transmission/dead_zone_coupling.hpp"
#include "cadmus/model/transmission/parameter_checks.hpp"
#include "cadmus/model/transmission/shaft_torques.hpp"

namespace cadmus::model {

// Sign convention (unlike GearPair): each shaft's angle is positive in the sense
// the mesh drives it, so theta2 counts opposite to theta1 for an external mesh and
// meshing without play means r1 theta1 = r2 theta2. With d = r1 theta1 - r2 theta2 the
// mesh applies -F_t r1 to the input shaft (it resists being driven ahead) and
// +F_t r2 to the output shaft (it is pushed along). These are the generalised
// forces of the contact energy, so the pair itself neither makes nor loses energy.
class GearBacklash {
 public:
  // Backlash D [m] and stiffness k [N/m] are along the pitch line; damping [N s/m]
  // acts only in contact and is off by default. Throws cadmus::Error on a radius
  // that is not positive or a negative backlash, stiffness or damping.
  GearBacklash(double input_radius_m, double output_radius_m, double backlash_m,
               double stiffness_n_per_m, double damping_n_s_per_m = 0.0)
      : coupling_(DeadZone(part, backlash_m, stiffness_n_per_m, damping_n_s_per_m),
                  drive_checks::require_positive(part, "input pitch radius", input_radius_m, "m"),
                  drive_checks::require_positive(part, "output pitch radius", output_radius_m, "m"),
                  input_radius_m, output_radius_m),
        input_radius_m_(input_radius_m),
        output_radius_m_(output_radius_m) {}

  // The same mesh from play and stiffness measured as angles at the input shaft
  // (listing B.3 gives 70 urad and 10 N m/rad at the motor): D = r1 D_rad,
  // k = k_rot / r1^2, c = c_rot / r1^2, so that for the input shaft alone the
  // torque is -k_rot (theta1 - D_rad/2) past the play.
  [[nodiscard]] static GearBacklash from_input_shaft(double input_radius_m, double output_radius_m,
                                                     double backlash_rad,
                                                     double stiffness_nm_per_rad,
                                                     double damping_nm_s_per_rad = 0.0) {
    const double r1 =
        drive_checks::require_positive(part, "input pitch radius", input_radius_m, "m");
    drive_checks::require_non_negative(part, "backlash", backlash_rad, "rad");
    drive_checks::require_non_negative(part, "contact stiffness", stiffness_nm_per_rad, "N m/rad");
    drive_checks::require_non_negative(part, "contact damping", damping_nm_s_per_rad, "N m s/rad");
    return GearBacklash(r1, output_radius_m, backlash_rad * r1, stiffness_nm_per_rad / (r1 * r1),
                        damping_nm_s_per_rad / (r1 * r1));
  }

  // Eq. 3.4: offset along the pitch line [m]; positive when the input gear leads.
  [[nodiscard]] double offset_m(double input_angle_rad, double output_angle_rad) const noexcept {
    return coupling_.offset_m(input_angle_rad, output_angle_rad);
  }
  [[nodiscard]] double offset_rate_m_s(double input_speed_rad_s,
                                       double output_speed_rad_s) const noexcept {
    return coupling_.offset_rate_m_s(input_speed_rad_s, output_speed_rad_s);
  }

  // Eq. 3.5: transmission force [N] at the tooth contact.
  [[nodiscard]] double force_n(double input_angle_rad, double output_angle_rad,
                               double input_speed_rad_s = 0.0,
                               double output_speed_rad_s = 0.0) const noexcept {
    return coupling_.force_n(input_angle_rad, output_angle_rad, input_speed_rad_s,
                             output_speed_rad_s);
  }

  // Eqs. 3.6-3.7 with their signs: input shaft -F_t r1, output shaft +F_t r2.
  [[nodiscard]] ShaftTorques torques_nm(double input_angle_rad, double output_angle_rad,
                                        double input_speed_rad_s = 0.0,
                                        double output_speed_rad_s = 0.0) const noexcept {
    const auto l =
        coupling_.loads(input_angle_rad, output_angle_rad, input_speed_rad_s, output_speed_rad_s);
    return {l.first, l.second};
  }

  // Energy [J] stored in the tooth contact.
  [[nodiscard]] double energy_j(double input_angle_rad, double output_angle_rad) const noexcept {
    return coupling_.energy_j(input_angle_rad, output_angle_rad);
  }

  [[nodiscard]] const DeadZone& contact() const noexcept { return coupling_.contact(); }
  [[nodiscard]] double input_radius_m() const noexcept { return input_radius_m_; }
  [[nodiscard]] double output_radius_m() const noexcept { return output_radius_m_; }

 private:
  static constexpr std::string_view part = "gear backlash";

  DeadZoneCoupling coupling_;
  double input_radius_m_;
  double output_radius_m_;
};

}  // namespace cadmus::model
