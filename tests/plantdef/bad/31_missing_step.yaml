# expect: 3:9: solver needs 'step', the sampling period in seconds
name: lag
solver: {method: rk4}
states:
  x: 0
derivatives:
  x: -x
