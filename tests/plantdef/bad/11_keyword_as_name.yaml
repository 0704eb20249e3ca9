# expect: 7:3: 'class' is a C++ keyword and cannot be used as a name
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
constants:
  class: {value: 3}
derivatives:
  x: -x
