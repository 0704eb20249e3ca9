# expect: 7:35: length of variable 'history' is 100000000, above the limit of 65536 elements an array may have
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
variables:
  history: {type: double, length: 100000000}
derivatives:
  x: -x
