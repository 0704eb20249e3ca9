# expect: 7:41: type mismatch: variable 'w' is an array of length 3; give its values as a list
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
variables:
  w: {type: double, length: 3, initial: 0.5}
derivatives:
  x: -x
