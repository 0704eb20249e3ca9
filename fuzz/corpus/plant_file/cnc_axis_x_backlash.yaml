# The x feed axis of the CNC milling centre with backlash between screw and
# nut (thesis eqs. 6.1-6.4, Table 6.1): the screw and the table
# are separate bodies joined by the dead-zone law on d = h theta/(2 pi) - x.
#   J theta'' = T_m - h/(2 pi eta) F_s - (b |theta'|^(2/3) + T_f) sgn(theta')
#   m x''     = F_s - F_cut - F_f sgn(x')
# Both bodies stick at rest below their dry friction (Karnopp's band). The
# source gives neither the backlash nor the contact stiffness: 20 um and
# 1e8 N/m (a ball-screw nut's axial stiffness is of that order) are this
# file's choices, both parameters. The contact mode is then about 880 rad/s,
# so RK4 takes 4 substeps per 1 ms sample (h w = 0.22).
name: cnc_axis_x_backlash
description: CNC x axis, ball screw with backlash
solver:
  method: rk4
  step: 0.001
  substeps: 4
includes:
  - cadmus/model/friction/combined.hpp
  - cadmus/model/torque_envelope_b.hpp
  - cadmus/model/transmission/ball_screw.hpp
  - cadmus/model/transmission/dead_zone.hpp
states:
  theta: {unit: rad, description: screw angle}
  omega: {unit: rad/s, description: screw speed}
  position: {unit: m, description: table position x}
  speed: {unit: m/s, description: table speed}
inputs:
  torque_command: {unit: N m, min: -12, max: 12, description: "T*, from the controller"}
disturbances:
  cutting_force: {unit: N, description: "F_cut on the table, opposing positive x"}
parameters:
  backlash: {value: 20e-6, unit: m, min: 0, max: 1e-3, description: total backlash D}
  contact_stiffness: {value: 1e8, unit: N/m, min: 0, max: 1e10}
constants:
  screw_inertia: {value: 7.9941e-3, unit: kg m^2, description: screw and rotor J}
  table_mass: {value: 130.0, unit: kg}
  screw_friction: {value: 1.1, unit: N m, description: dry friction torque T_f}
  table_friction: {value: 200.0, unit: N, description: guideway dry friction F_f}
  viscous: {value: 0.0005, unit: N m s/rad, description: "b, with exponent 2/3"}
  lead: {value: 0.010, unit: m}
  efficiency: {value: 0.95}
  stall_torque: {value: 12.0, unit: N m}
  rated_speed: {value: 209.44, unit: rad/s}
  torque_slope: {value: -0.00955, unit: N m s/rad}
models:
  motor:
    type: cadmus::model::TorqueEnvelopeB
    init: stall_torque, rated_speed, torque_slope
  screw:
    type: cadmus::model::BallScrew
    init: lead, efficiency
  screw_friction_law:
    type: cadmus::model::CombinedFriction
    init: |
      cadmus::model::CombinedFrictionParameters{
          .coulomb_force_n = screw_friction, .stiction_force_n = screw_friction,
          .viscous_coefficient = viscous, .viscous_exponent = 2.0 / 3.0, .zero_band_m_s = 1e-3}
  table_friction_law:
    type: cadmus::model::CombinedFriction
    init: |
      cadmus::model::CombinedFrictionParameters{
          .coulomb_force_n = table_friction, .stiction_force_n = table_friction,
          .zero_band_m_s = 1e-5}
variables:
  motor_torque: {unit: N m, description: "T_m, held over the step"}
pre_solve: |
  motor_torque = motor.output_torque_nm(torque_command, omega);
  // The contact law is evaluated from the parameters themselves, so a change of
  // backlash or stiffness while running takes effect at the next step.
  const double nut_force = cadmus::model::dead_zone_force(
      screw.nut_position_m(theta) - position, backlash, contact_stiffness);
  screw_friction_law.hold_if_stuck(omega, motor_torque - screw.screw_torque_nm(nut_force));
  table_friction_law.hold_if_stuck(speed, nut_force - cutting_force);
algebraic: |
  // (6.3) on d = h theta/(2 pi) - x; the screw feels the reaction h/(2 pi eta) F_s.
  const double nut_force = cadmus::model::dead_zone_force(
      screw.nut_position_m(theta) - position, backlash, contact_stiffness);
  const double screw_drive = motor_torque - screw.screw_torque_nm(nut_force);
  const double table_drive = nut_force - cutting_force;
  const auto screw = cadmus::model::body_rates(screw_friction_law.evaluate(omega, screw_drive),
                                               omega, screw_drive, screw_inertia);
  const auto table = cadmus::model::body_rates(table_friction_law.evaluate(speed, table_drive),
                                               speed, table_drive, table_mass);
derivatives:
  theta: screw.position_rate_m_s
  omega: screw.acceleration_m_s2
  position: table.position_rate_m_s
  speed: table.acceleration_m_s2
outputs:
  screw_force:
    expr: cadmus::model::dead_zone_force(screw.nut_position_m(theta) - position, backlash, contact_stiffness)
    unit: N
    description: F_s through the nut
