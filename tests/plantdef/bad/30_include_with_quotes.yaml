# expect: 3:12: include '<cmath>' must be a bare header path
name: lag
includes: ["<cmath>"]
solver: {method: rk4, step: 0.001}
states:
  x: 0
derivatives:
  x: -x
