# expect: 3:29: solver step must be a positive, finite time in seconds, got -0.001
name: lag
solver: {method: rk4, step: -0.001}
states:
  x: 0
derivatives:
  x: -x
