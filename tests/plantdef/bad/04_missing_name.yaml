# expect: 1:1: the plant needs a 'name'
solver: {method: rk4, step: 0.001}
states:
  x: 0
derivatives:
  x: -x
