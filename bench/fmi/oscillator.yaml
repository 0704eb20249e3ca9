# The harmonic oscillator of tests/fmi/models/linear.c as a plant file, for
# the benchmark of an imported Model Exchange FMU against the same equations
# generated natively (bench_fmi.cpp, BENCHMARKS.md "FMI").
name: oscillator
description: x' = v, v' = -k x + u
solver:
  method: rk4
  step: 0.001
  substeps: 1
states:
  x: {initial: 1.0, unit: m}
  v: {initial: 0.0, unit: m/s}
inputs:
  u: {unit: m/s2, min: -10, max: 10}
parameters:
  k: {value: 4.0, unit: 1/s2}
derivatives:
  x: v
  v: -k * x + u
