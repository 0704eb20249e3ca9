# Arrays at the length limit (docs/plant-format.md): checked, built and run at
# the size of a short one, since zeros are not written out element by element.
name: array_at_limit
solver: {method: rk4, step: 0.001}
states:
  x: 1
variables:
  history: {type: double, length: 65536}
  counts: {type: uint16, length: 65536}
post_solve: |
  history[step_index % 65536] = x;
  counts[65535] = static_cast<std::uint16_t>(step_index);
derivatives:
  x: -x
