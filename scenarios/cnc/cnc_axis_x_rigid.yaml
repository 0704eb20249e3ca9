# The x feed axis of the CNC milling centre without backlash (thesis chapter 6,
# thesis eqs. 6.5-6.9, Table 6.1): screw, rotor and table as one body at the
# screw, J_eq theta'' = T_m - (b |theta'|^(2/3) + T_f,eq) sgn(theta') - h/(2 pi eta) F_cut.
# The servo motor follows torque envelope B (eq. 6.14). Dry friction holds the
# axis at rest below T_f,eq (Karnopp's band, 1e-3 rad/s); the source gives no
# separate stiction level, so break-away equals the dry friction.
name: cnc_axis_x_rigid
description: CNC x axis, rigid ball screw (no backlash)
solver:
  method: rk4
  step: 0.001
includes:
  - cadmus/model/friction/combined.hpp
  - cadmus/model/torque_envelope_b.hpp
  - cadmus/model/transmission/ball_screw.hpp
states:
  theta: {unit: rad, description: screw angle}
  omega: {unit: rad/s, description: screw speed}
inputs:
  torque_command: {unit: N m, min: -12, max: 12, description: "T*, from the controller"}
disturbances:
  cutting_force: {unit: N, description: "F_cut on the table, opposing positive x"}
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
  screw:
    type: cadmus::model::BallScrew
    init: lead, efficiency
  motor:
    type: cadmus::model::TorqueEnvelopeB
    init: stall_torque, rated_speed, torque_slope
  inertia_eq:     # eq. 6.6: J + h^2 m / (4 pi^2 eta), 0.00834 kg m^2 in Table 6.1
    type: double
    init: screw.rigid_axis_inertia_kg_m2(screw_inertia, table_mass)
  friction:       # eq. 6.7: T_f,eq = h F_f / (2 pi eta) + T_f, 1.435 N m in Table 6.1
    type: cadmus::model::CombinedFriction
    init: |
      cadmus::model::CombinedFrictionParameters{
          .coulomb_force_n = screw.rigid_axis_friction_torque_nm(screw_friction, table_friction),
          .stiction_force_n = screw.rigid_axis_friction_torque_nm(screw_friction, table_friction),
          .viscous_coefficient = viscous, .viscous_exponent = 2.0 / 3.0, .zero_band_m_s = 1e-3}
variables:
  motor_torque: {unit: N m, description: "T_m, held over the step"}
  drive_torque: {unit: N m, description: "motor torque less the cutting load, at the screw"}
pre_solve: |
  motor_torque = motor.output_torque_nm(torque_command, omega);
  drive_torque = motor_torque - screw.screw_torque_nm(cutting_force);
  friction.hold_if_stuck(omega, drive_torque);
algebraic: |
  const auto rates = cadmus::model::body_rates(friction.evaluate(omega, drive_torque), omega,
                                               drive_torque, inertia_eq);
derivatives:
  theta: rates.position_rate_m_s
  omega: rates.acceleration_m_s2
outputs:
  position: {expr: screw.nut_position_m(theta), unit: m, description: table position x}
  speed: {expr: screw.nut_speed_m_s(omega), unit: m/s}
