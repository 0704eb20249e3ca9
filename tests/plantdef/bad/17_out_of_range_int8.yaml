# expect: 7:29: bad initial value for constant 'code': 300 is out of range for int8 (-128 to 127)
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
constants:
  code: {type: int8, value: 300}
derivatives:
  x: -x
