# Three feed axes of the CNC milling centre (thesis eqs.
# 6.1-6.13, Table 6.1): per axis a servo motor turns a ball screw whose nut
# drives the table through a dead-zone backlash contact; dry and 2/3-power
# viscous friction on the screw, dry friction on the guideway; the z axis
# carries the headstock's weight.
#
# The backlash width and contact stiffness are not given by the source; the
# values here (20 um, 1e7 N/m) are the ones bench/cnc_axes_rhs.hpp uses, so
# that this generated plant can be measured against that hand-written one.
name: cnc_3axis_backlash
description: 3-axis CNC feed drives with ball-screw backlash (thesis chapter 6)
solver:
  method: rk4
  step: 0.001
includes:
  - cadmus/model/transmission/dead_zone.hpp
states:
  theta_x: {unit: rad, description: x screw angle}
  omega_x: {unit: rad/s, description: x screw speed}
  pos_x:   {unit: m, description: x table position}
  vel_x:   {unit: m/s, description: x table speed}
  theta_y: {unit: rad}
  omega_y: {unit: rad/s}
  pos_y:   {unit: m}
  vel_y:   {unit: m/s}
  theta_z: {unit: rad}
  omega_z: {unit: rad/s}
  pos_z:   {unit: m}
  vel_z:   {unit: m/s}
inputs:
  torque_x: {unit: N m, min: -12, max: 12, description: x motor torque (stall torque 12 N m)}
  torque_y: {unit: N m, min: -22, max: 22}
  torque_z: {unit: N m, min: -30, max: 30}
disturbances:
  cut_x: {unit: N, description: cutting force against the x table}
  cut_y: {unit: N}
  cut_z: {unit: N}
constants:
  mass: {length: 3, value: [130.0, 331.97, 260.0], unit: kg}
  table_friction: {length: 3, value: [200.0, 200.0, 200.0], unit: N}
  inertia: {length: 3, value: [7.9941e-3, 16.4838e-3, 19.7446e-3], unit: kg m^2}
  screw_friction: {length: 3, value: [1.1, 1.5, 2.1], unit: N m}
  viscous: {value: 0.0005, unit: N m s/rad}
  lead: {value: 0.010, unit: m}
  efficiency: {value: 0.95}
  gravity: {value: 9.80665, unit: m/s^2}
  backlash: {value: 20e-6, unit: m}
  stiffness: {value: 1e7, unit: N/m}
algebraic: |
  constexpr double travel_per_rad = lead / (2 * pi);  // h_s / (2 pi)
  // (6.3): screw-to-nut force through the backlash gap, per axis.
  const double force_x = cadmus::model::dead_zone_force(travel_per_rad * theta_x - pos_x, backlash, stiffness);
  const double force_y = cadmus::model::dead_zone_force(travel_per_rad * theta_y - pos_y, backlash, stiffness);
  const double force_z = cadmus::model::dead_zone_force(travel_per_rad * theta_z - pos_z, backlash, stiffness);
derivatives:
  # (6.2): J theta'' = T_m - h_s/(2 pi eta) F_s - (b |theta'|^(2/3) + T_f) sgn(theta')
  theta_x: omega_x
  omega_x: (torque_x - travel_per_rad / efficiency * force_x - (viscous * std::pow(std::abs(omega_x), 2.0 / 3.0) + screw_friction[0]) * sgn(omega_x)) / inertia[0]
  pos_x: vel_x
  # (6.1): m x'' = F_s - F_cut - F_f sgn(x')
  vel_x: (force_x - cut_x - table_friction[0] * sgn(vel_x)) / mass[0]
  theta_y: omega_y
  omega_y: (torque_y - travel_per_rad / efficiency * force_y - (viscous * std::pow(std::abs(omega_y), 2.0 / 3.0) + screw_friction[1]) * sgn(omega_y)) / inertia[1]
  pos_y: vel_y
  vel_y: (force_y - cut_y - table_friction[1] * sgn(vel_y)) / mass[1]
  theta_z: omega_z
  omega_z: (torque_z - travel_per_rad / efficiency * force_z - (viscous * std::pow(std::abs(omega_z), 2.0 / 3.0) + screw_friction[2]) * sgn(omega_z)) / inertia[2]
  pos_z: vel_z
  # (6.13): the z axis also carries the headstock's weight.
  vel_z: (force_z - cut_z - table_friction[2] * sgn(vel_z) - mass[2] * gravity) / mass[2]
