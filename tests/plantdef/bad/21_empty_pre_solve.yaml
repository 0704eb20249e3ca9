# expect: 8:13: empty equation: 'pre_solve' is empty
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
derivatives:
  x: -x
pre_solve: ''
