# Spindle drive of a turning centre (thesis chapter 5) as an
# ODE: envelope-A induction motor under direct torque control, ideal timing
# belt (ratio 1), lumped inertia and viscous friction.
name: spindle_ode
description: Spindle drive, RK4 ODE form with the envelope-A motor
solver:
  method: rk4
  step: 0.001        # sampling period [s], the thesis's 1 ms
  substeps: 1
includes:
  - cadmus/model/torque_envelope_a.hpp
states:
  theta: {initial: 0.0, unit: rad, description: spindle angle}
  omega: {initial: 0.0, unit: rad/s, description: spindle speed}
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
    init: 35.0, 1500 * rpm, 8000 * rpm     # T_r [N m], w_r, w_p [rad/s]
variables:
  motor_torque: {initial: 0.0, unit: N m, description: "T_m, held over the step"}
pre_solve: |
  // The drive decides its torque from the speed at the start of the step and
  // holds it (zero-order hold), as the thesis's runtime does.
  motor_torque = motor.output_torque_nm(torque_command, omega);
derivatives:
  theta: omega
  omega: (motor_torque - load_torque - b * omega) / J
outputs:
  speed_rpm: {expr: omega / rpm, unit: rpm}
