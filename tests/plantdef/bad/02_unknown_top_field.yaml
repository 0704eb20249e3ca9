# expect: 4:1: unknown field 'derivative' in the plant (did you mean 'derivatives'?)
name: lag
solver: {method: rk4, step: 0.001}
derivative:
  x: -x
states:
  x: 0
