# expect: 7:3: input 'u': initial value 2.000000 is outside [min, max]
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
inputs:
  u: {initial: 2, min: -1, max: 1}
derivatives:
  x: -x + u
