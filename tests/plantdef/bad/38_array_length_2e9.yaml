# expect: 7:32: length of constant 'table' is 2e9, above the limit of 65536 elements an array may have
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
constants:
  table: {type: uint8, length: 2e9, value: [1, 2]}
derivatives:
  x: -x
