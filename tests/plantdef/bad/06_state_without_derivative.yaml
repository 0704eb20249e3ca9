# expect: 6:3: state 'v' has no derivative in 'derivatives'
name: mass
solver: {method: rk4, step: 0.001}
states:
  x: 0
  v: 0
derivatives:
  x: v
