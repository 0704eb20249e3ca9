# expect: 3:46: solver substeps must be a positive integer, got '0'
name: lag
solver: {method: rk4, step: 0.001, substeps: 0}
states:
  x: 0
derivatives:
  x: -x
