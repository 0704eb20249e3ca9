# expect: 7:33: bad initial value for variable 'count': 2.5 is not an integer, as int32 requires
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
variables:
  count: {type: int32, initial: 2.5}
derivatives:
  x: -x
