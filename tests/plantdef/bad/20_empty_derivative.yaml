# expect: 7:7: empty equation: the derivative of 'x' is empty
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
derivatives:
  x: ""
