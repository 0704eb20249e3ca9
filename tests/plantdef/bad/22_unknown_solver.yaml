# expect: 2:18: unknown solver method 'rk45' (did you mean 'rk4'?)
solver: {method: rk45, step: 0.001}
name: lag
states:
  x: 0
derivatives:
  x: -x
