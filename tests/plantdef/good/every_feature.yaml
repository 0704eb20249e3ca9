# Uses every part of the format once; must check clean, build and run.
name: every_feature
description: "A mass on a spring with friction, arrays, integer types and a model"
solver:
  method: abm4
  step: 0.002
  substeps: 4
includes:
  - cadmus/model/torque_envelope_a.hpp
states:
  x: {initial: 0.1, unit: m}
  v: 0.0
inputs:
  force: {initial: 0.0, unit: N, min: -10, max: 10}
disturbances:
  push: {unit: N}
constants:
  mass: {value: 2.0, unit: kg}
  weights: {type: float, length: 3, value: [0.5, 0.25, 0.25]}
  code: {type: int16, value: -300}
parameters:
  stiffness: {value: 40.0, unit: N/m, min: 0, max: 1000}
  taps: {type: uint8, value: [1, 2, 3]}
variables:
  samples: {type: uint32, initial: 0}
  history: {type: double, length: 3}
models:
  limiter:
    type: cadmus::model::TorqueEnvelopeA
    init: 10.0, 1.0, 100.0
algebraic: |
  const double spring = -stiffness * x;
pre_solve: |
  history[2] = history[1];
  history[1] = history[0];
  history[0] = x;
derivatives:
  x: v
  v: (spring + limiter.output_torque_nm(force + push, v) - 0.8 * v) / mass
post_solve: |
  samples = samples + 1;
outputs:
  smoothed: {expr: "weights[0] * history[0] + weights[1] * history[1] + weights[2] * history[2]", unit: m}
  energy: 0.5 * mass * v * v + 0.5 * stiffness * x * x
