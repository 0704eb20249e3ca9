# expect: 4:7: not valid YAML: end of map flow not found
name: lag
solver: {method: rk4, step: 0.001
states:
  x: 0
derivatives:
  x: -x
