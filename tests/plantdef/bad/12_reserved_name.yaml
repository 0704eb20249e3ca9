# expect: 7:3: 'pi' is reserved: the equations already use it
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
constants:
  pi: {value: 3.14}
derivatives:
  x: -x
