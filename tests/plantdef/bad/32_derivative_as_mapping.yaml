# expect: 7:6: type mismatch: the derivative of 'x' must be a single value, not a mapping
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
derivatives:
  x: {expr: -x}
