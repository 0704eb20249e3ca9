# A plant that computes nothing: two inputs passed to two outputs, no state.
# The executive's benchmark (bench/bench_executive.cpp) steps it so that what
# is measured is the executive's own step, not a plant's.
name: pass_through
description: Two inputs to two outputs, no dynamics
solver: {method: none, step: 0.001}
inputs:
  u1: {unit: "1"}
  u2: {unit: "1"}
disturbances:
  d: {unit: "1"}
outputs:
  y1: {expr: u1 + d, unit: "1"}
  y2: {expr: u2, unit: "1"}
