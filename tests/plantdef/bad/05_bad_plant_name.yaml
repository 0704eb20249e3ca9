# expect: 2:7: plant name '2nd-order' is not a valid C++ name
name: 2nd-order
solver: {method: rk4, step: 0.001}
states:
  x: 0
derivatives:
  x: -x
