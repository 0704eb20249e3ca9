# A damped oscillator driven by a force: continuous states and nothing else
# (no pre_solve, post_solve or model), so its exported FMU's Model Exchange
# interface is the ODE alone, with no time events. export_in_host.sh
# integrates it with the host's own RK4 and Euler and holds each to its bound.
name: oscillator
description: mass on a spring with viscous damping, driven by a force
solver:
  method: rk4
  step: 0.001
states:
  x: {initial: 1.0, unit: m, description: position}
  v: {initial: 0.0, unit: m/s, description: speed}
inputs:
  force: {unit: N, min: -100, max: 100}
parameters:
  k: {value: 4.0, unit: N/m, min: 0, max: 1000, description: stiffness}
  c: {value: 0.5, unit: N s/m, min: 0, max: 1000, description: damping}
constants:
  mass: {value: 1.0, unit: kg}
derivatives:
  x: v
  v: (force - k * x - c * v) / mass
outputs:
  position_mm: {expr: 1000 * x, unit: mm}
