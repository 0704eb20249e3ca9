# expect: 5:3: '1x' is not a valid C++ name
name: lag
solver: {method: rk4, step: 0.001}
states:
  1x: 0
derivatives:
  1x: 0
