# expect: 8:3: derivative given for 'y', which is not a declared state
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
derivatives:
  x: -x
  y: -y
