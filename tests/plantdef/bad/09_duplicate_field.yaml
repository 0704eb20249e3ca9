# expect: 5:19: duplicate field 'initial' in state 'x'
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: {initial: 0, initial: 1}
derivatives:
  x: -x
