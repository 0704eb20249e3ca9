# expect: 5:16: bad initial value for state 'x': 'one' is not a number
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: {initial: one}
derivatives:
  x: -x
