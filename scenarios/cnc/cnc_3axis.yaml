# The 3-axis CNC milling centre of the scenario (thesis
# section 6.2, eqs. 6.1-6.18, Table 6.1), for a controller that follows a
# G-code tool path. Per axis a servo motor (torque envelope B, eq. 6.14)
# turns a ball screw whose nut drives the table through a dead-zone contact
# (eqs. 6.3-6.4); dry and 2/3-power viscous friction on the screw, dry
# friction on the guideway; the z axis carries the headstock's weight
# (eq. 6.10). The cutting force F* of each axis comes from a float32 file and
# acts against the feed only while the axis moves the way its reference does
# (eq. 6.18). The references (x_ref, vref_x, ...) come from the G-code reader
# (`source: gcode` in the scenario). The three axes' blocks differ only in
# their Table 6.1 values and the weight on z.
#
# Backlash D and contact stiffness k are not in the source: D = 20 um is a
# worn ball-screw nut's play, k = 1e8 N/m a ball-screw nut's axial stiffness
# (order of magnitude); both are parameters, D = 0 is "backlash off" (the
# same stiff contact, no play). The contact mode is then about 890 rad/s on
# x, so RK4 takes 4 substeps per 1 ms sample (h w = 0.22).
name: cnc_3axis
description: 3-axis CNC feed drives, ball screws with backlash, cutting forces, G-code references
solver:
  method: rk4
  step: 0.001
  substeps: 4
includes:
  - cadmus/model/disturbance/feed_direction.hpp
  - cadmus/model/friction/combined.hpp
  - cadmus/model/torque_envelope_b.hpp
  - cadmus/model/transmission/ball_screw.hpp
  - cadmus/model/transmission/dead_zone.hpp
states:
  theta_x: {unit: rad, description: x screw and rotor angle}
  omega_x: {unit: rad/s, description: x screw speed}
  pos_x: {unit: m, description: x table (cart and workpiece) position}
  vel_x: {unit: m/s, description: x table speed}
  theta_y: {unit: rad, description: y screw and rotor angle}
  omega_y: {unit: rad/s, description: y screw speed}
  pos_y: {unit: m, description: "y saddle position, carrying the x axis"}
  vel_y: {unit: m/s, description: y table speed}
  theta_z: {unit: rad, description: z screw and rotor angle}
  omega_z: {unit: rad/s, description: z screw speed}
  pos_z: {unit: m, description: z headstock position}
  vel_z: {unit: m/s, description: z table speed}
inputs:
  torque_x: {unit: N m, min: -12.0, max: 12.0, description: "x motor torque command T* (stall torque 12.0 N m)"}
  torque_y: {unit: N m, min: -22.0, max: 22.0, description: "y motor torque command T* (stall torque 22.0 N m)"}
  torque_z: {unit: N m, min: -30.0, max: 30.0, description: "z motor torque command T* (stall torque 30.0 N m)"}
disturbances:
  fcut_x: {unit: N, description: "F* on x, the cutting force's magnitude (eq. 6.15)"}
  x_ref: {unit: m, description: x reference position from the tool path}
  vref_x: {unit: m/s, description: "x reference speed v* (eq. 6.18)"}
  fcut_y: {unit: N, description: "F* on y, the cutting force's magnitude (eq. 6.15)"}
  y_ref: {unit: m, description: y reference position from the tool path}
  vref_y: {unit: m/s, description: "y reference speed v* (eq. 6.18)"}
  fcut_z: {unit: N, description: "F* on z, the cutting force's magnitude (eq. 6.15)"}
  z_ref: {unit: m, description: z reference position from the tool path}
  vref_z: {unit: m/s, description: "z reference speed v* (eq. 6.18)"}
parameters:
  backlash: {value: 20e-6, unit: m, min: 0, max: 1e-3, description: "total backlash D of every nut (0: backlash off)"}
  contact_stiffness: {value: 1e8, unit: N/m, min: 1e6, max: 1e10, description: axial stiffness k of every nut}
constants:
  # Table 6.1 (thesis chapter 6).
  mass_x: {value: 130.0, unit: kg}
  inertia_x: {value: 7.9941e-3, unit: kg m^2, description: x screw and rotor J}
  screw_friction_x: {value: 1.1, unit: N m, description: x dry friction torque T_f}
  stall_torque_x: {value: 12.0, unit: N m}
  torque_slope_x: {value: -0.00955, unit: N m s/rad}
  mass_y: {value: 331.97, unit: kg}
  inertia_y: {value: 16.4838e-3, unit: kg m^2, description: y screw and rotor J}
  screw_friction_y: {value: 1.5, unit: N m, description: y dry friction torque T_f}
  stall_torque_y: {value: 22.0, unit: N m}
  torque_slope_y: {value: -0.01910, unit: N m s/rad}
  mass_z: {value: 260.0, unit: kg}
  inertia_z: {value: 19.7446e-3, unit: kg m^2, description: z screw and rotor J}
  screw_friction_z: {value: 2.1, unit: N m, description: z dry friction torque T_f}
  stall_torque_z: {value: 30.0, unit: N m}
  torque_slope_z: {value: -0.04297, unit: N m s/rad}
  table_friction: {value: 200.0, unit: N, description: "guideway dry friction F_f, every axis"}
  viscous: {value: 0.0005, unit: N m s/rad, description: "b, with exponent 2/3, every axis"}
  lead: {value: 0.010, unit: m}
  efficiency: {value: 0.95}
  rated_speed: {value: 209.44, unit: rad/s}
  gravity: {value: 9.80665, unit: m/s^2}
models:
  screw:
    type: cadmus::model::BallScrew
    init: lead, efficiency
  motor_x:
    type: cadmus::model::TorqueEnvelopeB
    init: stall_torque_x, rated_speed, torque_slope_x
  screw_friction_law_x:
    type: cadmus::model::CombinedFriction
    init: |
      cadmus::model::CombinedFrictionParameters{
          .coulomb_force_n = screw_friction_x, .stiction_force_n = screw_friction_x,
          .viscous_coefficient = viscous, .viscous_exponent = 2.0 / 3.0, .zero_band_m_s = 1e-3}
  table_friction_law_x:
    type: cadmus::model::CombinedFriction
    init: |
      cadmus::model::CombinedFrictionParameters{
          .coulomb_force_n = table_friction, .stiction_force_n = table_friction,
          .zero_band_m_s = 1e-5}
  motor_y:
    type: cadmus::model::TorqueEnvelopeB
    init: stall_torque_y, rated_speed, torque_slope_y
  screw_friction_law_y:
    type: cadmus::model::CombinedFriction
    init: |
      cadmus::model::CombinedFrictionParameters{
          .coulomb_force_n = screw_friction_y, .stiction_force_n = screw_friction_y,
          .viscous_coefficient = viscous, .viscous_exponent = 2.0 / 3.0, .zero_band_m_s = 1e-3}
  table_friction_law_y:
    type: cadmus::model::CombinedFriction
    init: |
      cadmus::model::CombinedFrictionParameters{
          .coulomb_force_n = table_friction, .stiction_force_n = table_friction,
          .zero_band_m_s = 1e-5}
  motor_z:
    type: cadmus::model::TorqueEnvelopeB
    init: stall_torque_z, rated_speed, torque_slope_z
  screw_friction_law_z:
    type: cadmus::model::CombinedFriction
    init: |
      cadmus::model::CombinedFrictionParameters{
          .coulomb_force_n = screw_friction_z, .stiction_force_n = screw_friction_z,
          .viscous_coefficient = viscous, .viscous_exponent = 2.0 / 3.0, .zero_band_m_s = 1e-3}
  table_friction_law_z:
    type: cadmus::model::CombinedFriction
    init: |
      cadmus::model::CombinedFrictionParameters{
          .coulomb_force_n = table_friction, .stiction_force_n = table_friction,
          .zero_band_m_s = 1e-5}
variables:
  motor_torque_x: {unit: N m, description: "T_m on x, the command within envelope B, held over the step"}
  cut_x: {unit: N, description: "F_d on the x table (eq. 6.18), held over the step"}
  motor_torque_y: {unit: N m, description: "T_m on y, the command within envelope B, held over the step"}
  cut_y: {unit: N, description: "F_d on the y table (eq. 6.18), held over the step"}
  motor_torque_z: {unit: N m, description: "T_m on z, the command within envelope B, held over the step"}
  cut_z: {unit: N, description: "F_d on the z table (eq. 6.18), held over the step"}
  settled: {type: uint8, description: 1 once the headstock rests on its nut}
pre_solve: |
  // The headstock starts resting on its nut: the play closed from below and
  // the contact compressed by the weight, so the run does not begin with a drop.
  if (!settled) {
    pos_z = screw.nut_position_m(theta_z) - (0.5 * backlash + mass_z * gravity / contact_stiffness);
    settled = 1;
  }
  motor_torque_x = motor_x.output_torque_nm(torque_x, omega_x);
  cut_x = cadmus::model::feed_opposing_force_n(fcut_x, vel_x, vref_x);
  {
    const double nut = cadmus::model::dead_zone_force(screw.nut_position_m(theta_x) - pos_x, backlash, contact_stiffness);
    screw_friction_law_x.hold_if_stuck(omega_x, motor_torque_x - screw.screw_torque_nm(nut));
    table_friction_law_x.hold_if_stuck(vel_x, nut + cut_x - 0.0);
  }
  motor_torque_y = motor_y.output_torque_nm(torque_y, omega_y);
  cut_y = cadmus::model::feed_opposing_force_n(fcut_y, vel_y, vref_y);
  {
    const double nut = cadmus::model::dead_zone_force(screw.nut_position_m(theta_y) - pos_y, backlash, contact_stiffness);
    screw_friction_law_y.hold_if_stuck(omega_y, motor_torque_y - screw.screw_torque_nm(nut));
    table_friction_law_y.hold_if_stuck(vel_y, nut + cut_y - 0.0);
  }
  motor_torque_z = motor_z.output_torque_nm(torque_z, omega_z);
  cut_z = cadmus::model::feed_opposing_force_n(fcut_z, vel_z, vref_z);
  {
    const double nut = cadmus::model::dead_zone_force(screw.nut_position_m(theta_z) - pos_z, backlash, contact_stiffness);
    screw_friction_law_z.hold_if_stuck(omega_z, motor_torque_z - screw.screw_torque_nm(nut));
    table_friction_law_z.hold_if_stuck(vel_z, nut + cut_z - mass_z * gravity);
  }
algebraic: |
  // x: (6.3) on d = h theta/(2 pi) - x; the screw feels h/(2 pi eta) F_s (6.2), the table F_s + F_d (6.1).
  const double nut_x = cadmus::model::dead_zone_force(screw.nut_position_m(theta_x) - pos_x, backlash, contact_stiffness);
  const double screw_drive_x = motor_torque_x - screw.screw_torque_nm(nut_x);
  const double table_drive_x = nut_x + cut_x - 0.0;
  const auto screw_x = cadmus::model::body_rates(screw_friction_law_x.evaluate(omega_x, screw_drive_x), omega_x, screw_drive_x, inertia_x);
  const auto table_x = cadmus::model::body_rates(table_friction_law_x.evaluate(vel_x, table_drive_x), vel_x, table_drive_x, mass_x);
  // y: (6.3) on d = h theta/(2 pi) - x; the screw feels h/(2 pi eta) F_s (6.2), the table F_s + F_d (6.1).
  const double nut_y = cadmus::model::dead_zone_force(screw.nut_position_m(theta_y) - pos_y, backlash, contact_stiffness);
  const double screw_drive_y = motor_torque_y - screw.screw_torque_nm(nut_y);
  const double table_drive_y = nut_y + cut_y - 0.0;
  const auto screw_y = cadmus::model::body_rates(screw_friction_law_y.evaluate(omega_y, screw_drive_y), omega_y, screw_drive_y, inertia_y);
  const auto table_y = cadmus::model::body_rates(table_friction_law_y.evaluate(vel_y, table_drive_y), vel_y, table_drive_y, mass_y);
  // z: (6.3) on d = h theta/(2 pi) - x; the screw feels h/(2 pi eta) F_s (6.2), the table F_s + F_d (6.1).
  const double nut_z = cadmus::model::dead_zone_force(screw.nut_position_m(theta_z) - pos_z, backlash, contact_stiffness);
  const double screw_drive_z = motor_torque_z - screw.screw_torque_nm(nut_z);
  const double table_drive_z = nut_z + cut_z - mass_z * gravity;
  const auto screw_z = cadmus::model::body_rates(screw_friction_law_z.evaluate(omega_z, screw_drive_z), omega_z, screw_drive_z, inertia_z);
  const auto table_z = cadmus::model::body_rates(table_friction_law_z.evaluate(vel_z, table_drive_z), vel_z, table_drive_z, mass_z);
derivatives:
  theta_x: screw_x.position_rate_m_s
  omega_x: screw_x.acceleration_m_s2
  pos_x: table_x.position_rate_m_s
  vel_x: table_x.acceleration_m_s2
  theta_y: screw_y.position_rate_m_s
  omega_y: screw_y.acceleration_m_s2
  pos_y: table_y.position_rate_m_s
  vel_y: table_y.acceleration_m_s2
  theta_z: screw_z.position_rate_m_s
  omega_z: screw_z.acceleration_m_s2
  pos_z: table_z.position_rate_m_s
  vel_z: table_z.acceleration_m_s2
outputs:
  theta_ref_x:
    expr: x_ref / screw.travel_per_rad_m()
    unit: rad
    description: the screw angle that puts a rigid nut at x_ref (the controller reads it as encoder counts)
  omega_ref_x: {expr: vref_x / screw.travel_per_rad_m(), unit: rad/s, description: the screw speed of v*}
  error_x: {expr: x_ref - pos_x, unit: m, description: "x table (cart) position error"}
  motor_error_x: {expr: x_ref - screw.nut_position_m(theta_x), unit: m, description: "x motor position error, at the nut"}
  theta_ref_y:
    expr: y_ref / screw.travel_per_rad_m()
    unit: rad
    description: the screw angle that puts a rigid nut at y_ref (the controller reads it as encoder counts)
  omega_ref_y: {expr: vref_y / screw.travel_per_rad_m(), unit: rad/s, description: the screw speed of v*}
  error_y: {expr: y_ref - pos_y, unit: m, description: "y table (cart) position error"}
  motor_error_y: {expr: y_ref - screw.nut_position_m(theta_y), unit: m, description: "y motor position error, at the nut"}
  theta_ref_z:
    expr: z_ref / screw.travel_per_rad_m()
    unit: rad
    description: the screw angle that puts a rigid nut at z_ref (the controller reads it as encoder counts)
  omega_ref_z: {expr: vref_z / screw.travel_per_rad_m(), unit: rad/s, description: the screw speed of v*}
  error_z: {expr: z_ref - pos_z, unit: m, description: "z table (cart) position error"}
  motor_error_z: {expr: z_ref - screw.nut_position_m(theta_z), unit: m, description: "z motor position error, at the nut"}
