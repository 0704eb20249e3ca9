# expect: 7:3: input 'u': min 5.000000 is above max -5.000000
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
inputs:
  u: {min: 5, max: -5}
derivatives:
  x: -x + u
