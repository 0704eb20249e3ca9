# expect: 7:22: variable 'history' is an empty array
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
variables:
  history: {initial: []}
derivatives:
  x: -x
