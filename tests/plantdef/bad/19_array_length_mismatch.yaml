# expect: 7:42: array length mismatch: constant 'gains' has length 3 but 2 values
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
constants:
  gains: {type: float, length: 3, value: [1.0, 2.0]}
derivatives:
  x: -gains[0] * x
