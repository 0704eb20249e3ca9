# expect: 7:3: duplicate name 'k': already declared as state at line 5
name: lag
solver: {method: rk4, step: 0.001}
states:
  k: 0
parameters:
  k: {value: 2.0}
derivatives:
  k: -k
