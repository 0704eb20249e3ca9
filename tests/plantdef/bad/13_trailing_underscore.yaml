# expect: 7:3: 'gain_' is reserved: names may not end in _
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
parameters:
  gain_: {value: 1}
derivatives:
  x: -gain_ * x
