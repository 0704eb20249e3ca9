// One antenna axis (thesis eqs. 4.1-4.2, listing B.3): motor -> gear
// pair with dead-zone backlash -> antenna, each shaft with friction that sticks at rest.
#pragma once

#include <limits>
#include <numbers>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/friction/combined.hpp"
#include "cadmus/model/torque_envelope_a.hpp"
#include "cadmus/model/transmission/dead_zone.hpp"

namespace cadmus::model::antenna {

// One column of listing B.3's constants, plus the gear both axes share.
struct AxisTable {
  double total_inertia_kg_m2;           // split half to the motor
  double antenna_viscous_nm_s_per_rad;  // b2
  double motor_coulomb_nm;              // T_c1
  double antenna_coulomb_nm;            // T_c2
  double torque_limit_nm = 30.0;
  double corner_speed_rad_s = 1200.0 * std::numbers::pi / 30.0;  // 1200 rpm
  double motor_radius_m = 0.005;                                 // r1
  double antenna_radius_m = 0.150;                               // r2
  double contact_stiffness_nm_per_rad = 10.0;                    // at the motor shaft
};

// What the shafts feel apart from their own friction [N m].
struct AxisLoads {
  double motor_nm;    // motor torque minus the mesh's reaction
  double antenna_nm;  // mesh torque plus the external load (wind, limits)
};

// Rates of (motor angle, motor speed, antenna angle, antenna speed).
struct AxisRates {
  double motor_speed_rad_s;
  double motor_acceleration_rad_s2;
  double antenna_speed_rad_s;
  double antenna_acceleration_rad_s2;
};

// Sign convention (GearBacklash's): both shafts positive in the sense the mesh
// drives them, so without play theta_m = N theta. The play and the stiffness are
// angles at the motor shaft: delta = theta_m - N theta, tau = dead-zone law on
// delta; the motor feels -tau, the antenna +N tau (eqs. 3.4-3.7 divided by r1).
class GearedAxis {
 public:
  // internal_step_s is the solver's step (sampling period / substeps): it sizes
  // the zero-speed bands. Throws cadmus::Error on a bad table entry.
  GearedAxis(const AxisTable& t, double internal_step_s)
      : ratio_(checked(t, internal_step_s).antenna_radius_m / t.motor_radius_m),
        motor_inertia_kg_m2_(t.total_inertia_kg_m2 / 2.0),
        antenna_inertia_kg_m2_(motor_inertia_kg_m2_ * ratio_ * ratio_),
        stiffness_nm_per_rad_(t.contact_stiffness_nm_per_rad),
        envelope_(t.torque_limit_nm, t.corner_speed_rad_s, std::numeric_limits<double>::max()),
        motor_friction_(friction(t.motor_coulomb_nm,
                                 t.antenna_viscous_nm_s_per_rad * (ratio_ - 1.0) / ratio_,
                                 motor_inertia_kg_m2_, internal_step_s)),
        antenna_friction_(friction(t.antenna_coulomb_nm, t.antenna_viscous_nm_s_per_rad,
                                   antenna_inertia_kg_m2_, internal_step_s)) {}

  // The drive's torque: the command limited to 30 N m, falling as w_c / |w| above
  // the corner speed (envelope A without a cut-off speed).
  [[nodiscard]] double motor_torque_nm(double command_nm, double motor_speed_rad_s) const noexcept {
    return envelope_.output_torque_nm(command_nm, motor_speed_rad_s);
  }

  // tau [N m at the motor] for the current play [rad at the motor].
  [[nodiscard]] double mesh_torque_nm(double motor_angle_rad, double antenna_angle_rad,
                                      double backlash_rad) const noexcept {
    return dead_zone_force(motor_angle_rad - ratio_ * antenna_angle_rad, backlash_rad,
                           stiffness_nm_per_rad_);
  }

  [[nodiscard]] AxisLoads loads(double motor_torque_nm, double motor_angle_rad,
                                double antenna_angle_rad, double antenna_load_nm,
                                double backlash_rad) const noexcept {
    const double tau = mesh_torque_nm(motor_angle_rad, antenna_angle_rad, backlash_rad);
    return {motor_torque_nm - tau, ratio_ * tau + antenna_load_nm};
  }

  // Pre-solve, once per step: a shaft inside its zero-speed band whose load is
  // below its Coulomb level is stuck; its speed is set to exactly zero.
  void hold_if_stuck(const AxisLoads& l, double& motor_speed_rad_s,
                     double& antenna_speed_rad_s) const noexcept {
    (void)motor_friction_.hold_if_stuck(motor_speed_rad_s, l.motor_nm);
    (void)antenna_friction_.hold_if_stuck(antenna_speed_rad_s, l.antenna_nm);
  }

  // Derivatives, at every stage: a stuck shaft gets exactly zero rates.
  [[nodiscard]] AxisRates rates(const AxisLoads& l, double motor_speed_rad_s,
                                double antenna_speed_rad_s) const noexcept {
    const auto m = body_rates(motor_friction_.evaluate(motor_speed_rad_s, l.motor_nm),
                              motor_speed_rad_s, l.motor_nm, motor_inertia_kg_m2_);
    const auto a = body_rates(antenna_friction_.evaluate(antenna_speed_rad_s, l.antenna_nm),
                              antenna_speed_rad_s, l.antenna_nm, antenna_inertia_kg_m2_);
    return {m.position_rate_m_s, m.acceleration_m_s2, a.position_rate_m_s, a.acceleration_m_s2};
  }

  [[nodiscard]] double ratio() const noexcept { return ratio_; }
  [[nodiscard]] double motor_inertia_kg_m2() const noexcept { return motor_inertia_kg_m2_; }
  [[nodiscard]] double antenna_inertia_kg_m2() const noexcept { return antenna_inertia_kg_m2_; }
  [[nodiscard]] const CombinedFriction& motor_friction() const noexcept { return motor_friction_; }
  [[nodiscard]] const CombinedFriction& antenna_friction() const noexcept {
    return antenna_friction_;
  }

  // Karnopp's band must hold the largest speed change one solver step can make
  // on a shaft that should stick (load below T_c, friction T_c): h 2 T_c / J
  // across the band's width 2 eps. The factor 1.5 keeps the bound strict.
  [[nodiscard]] static double zero_band_rad_s(double coulomb_nm, double inertia_kg_m2,
                                              double step_s) noexcept {
    return 1.5 * step_s * coulomb_nm / inertia_kg_m2;
  }

 private:
  static CombinedFriction friction(double coulomb_nm, double viscous, double inertia,
                                   double step_s) {
    return CombinedFriction({.coulomb_force_n = coulomb_nm,
                             .stiction_force_n = coulomb_nm,
                             .viscous_coefficient = viscous,
                             .viscous_exponent = 1.0,
                             .zero_band_m_s = zero_band_rad_s(coulomb_nm, inertia, step_s)});
  }

  static const AxisTable& checked(const AxisTable& t, double step_s) {
    auto require = [](bool ok, const char* what, double v) {
      if (!ok) {
        throw Error(ErrorCode::invalid_argument,
                    std::string("antenna axis: ") + what + ", got " + std::to_string(v));
      }
    };
    require(t.total_inertia_kg_m2 > 0.0, "total inertia must be positive [kg m^2]",
            t.total_inertia_kg_m2);
    require(t.motor_radius_m > 0.0, "motor gear radius must be positive [m]", t.motor_radius_m);
    require(t.antenna_radius_m > t.motor_radius_m,
            "antenna gear radius must exceed the motor's (a reduction) [m]", t.antenna_radius_m);
    require(t.contact_stiffness_nm_per_rad >= 0.0, "contact stiffness must be non-negative",
            t.contact_stiffness_nm_per_rad);
    require(step_s > 0.0, "internal step must be positive [s]", step_s);
    return t;
  }

  double ratio_;
  double motor_inertia_kg_m2_;
  double antenna_inertia_kg_m2_;
  double stiffness_nm_per_rad_;
  TorqueEnvelopeA envelope_;
  CombinedFriction motor_friction_;
  CombinedFriction antenna_friction_;
};

}  // namespace cadmus::model::antenna
