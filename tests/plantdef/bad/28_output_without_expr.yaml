# expect: 9:3: output 'y' needs 'expr'
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
derivatives:
  x: -x
outputs:
  y: {unit: m}
