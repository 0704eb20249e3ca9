# expect: 2:1: the plant declares 327681 values, above the limit of 262144 (every element of every array counts)
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
variables:
  a: {length: 65536}
  b: {length: 65536}
  c: {length: 65536}
  d: {length: 65536}
  e: {length: 65536}
derivatives:
  x: -x
