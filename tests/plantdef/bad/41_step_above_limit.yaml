# expect: 3:29: solver step 1e308 s is above the limit of 1e7 s (about 116 days)
name: lag
solver: {method: rk4, step: 1e308}
states:
  x: 0
derivatives:
  x: -x
