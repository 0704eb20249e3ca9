# expect: 7:13: unknown type 'float64' for parameter 'k' (did you mean 'double'?)
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
parameters:
  k: {type: float64, value: 1}
derivatives:
  x: -k * x
