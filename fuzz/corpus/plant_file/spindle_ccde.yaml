# Spindle drive of a turning centre (thesis chapter 5) as constant-coefficient
# difference equations: the zero-order-hold discretisations of
# omega/T_net = 1/(J s + b) and theta/T_net = 1/(J s^2 + b s) at 1 ms, which
# are the transfer functions the thesis prints as eqs. 5.1 and 5.2
# (0.01428/(z - 0.9999) and (7.143e-6 z + 7.142e-6)/(z^2 - 2z + 0.9999); departure D16
# in docs/sources.md).
name: spindle_ccde
description: Spindle drive, ZOH difference equations with the envelope-A motor
solver:
  method: none       # no ODE: the difference equations step themselves
  step: 0.001
includes:
  - cadmus/model/torque_envelope_a.hpp
  - cadmus/solve/difference_equation.hpp
  - cadmus/solve/discretise.hpp
inputs:
  torque_command: {unit: N m, min: -35, max: 35, description: "T*, from the controller"}
disturbances:
  load_torque: {unit: N m, description: cutting torque T_d on the spindle}
constants:
  J: {value: 0.07, unit: kg m^2, description: equivalent inertia J_eq}
  b: {value: 0.008, unit: N m s/rad, description: equivalent viscous friction b_eq}
models:
  motor:
    type: cadmus::model::TorqueEnvelopeA
    init: 35.0, 1500 * rpm, 8000 * rpm
  speed_equation:
    type: cadmus::solve::DifferenceEquation
    init: cadmus::solve::zoh(cadmus::solve::TransferFunction::continuous({1.0}, {J, b}), step_s)
  angle_equation:
    type: cadmus::solve::DifferenceEquation
    init: cadmus::solve::zoh(cadmus::solve::TransferFunction::continuous({1.0}, {J, b, 0.0}), step_s)
variables:
  theta: {initial: 0.0, unit: rad, description: spindle angle}
  omega: {initial: 0.0, unit: rad/s, description: spindle speed}
  motor_torque: {initial: 0.0, unit: N m, description: "T_m, held over the sample"}
pre_solve: |
  motor_torque = motor.output_torque_nm(torque_command, omega);
post_solve: |
  // The net torque, held over the sample just ended, gives the values at its end.
  const double net_torque = motor_torque - load_torque;
  omega = speed_equation.advance(net_torque);
  theta = angle_equation.advance(net_torque);
outputs:
  speed_rpm: {expr: omega / rpm, unit: rpm}
