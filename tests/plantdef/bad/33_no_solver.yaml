# expect: 1:1: the plant needs a 'solver'
name: lag
states:
  x: 0
derivatives:
  x: -x
