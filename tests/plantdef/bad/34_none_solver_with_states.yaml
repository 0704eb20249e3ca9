# expect: 3:18: solver method 'none' is for plants without states; this one has 1
name: lag
solver: {method: none, step: 0.001}
states:
  x: 0
derivatives:
  x: -x
