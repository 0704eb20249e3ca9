# expect: 2:7: plant name is 129 characters long, above the limit of 128 (it names the built plant's folder in the cache)
name: aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa
solver: {method: rk4, step: 0.001}
states:
  x: 0
derivatives:
  x: -x
