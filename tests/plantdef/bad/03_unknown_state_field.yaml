# expect: 5:7: unknown field 'inital' in state 'x' (did you mean 'initial'?)
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: {inital: 1.0, unit: m}
derivatives:
  x: -x
