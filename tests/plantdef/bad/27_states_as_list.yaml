# expect: 5:3: states must be a mapping of name: value
name: lag
solver: {method: rk4, step: 0.001}
states:
  - x
derivatives:
  x: -x
