# A plant whose equation names a variable that does not exist: the compiler's
# error must point at line 17, column 21 of this file, where it is written.
name: misspelt
solver: {method: rk4, step: 0.001}
states:
  x: {initial: 0.0, unit: m}
  v: {initial: 0.0, unit: m/s}
inputs:
  force: {unit: N}
constants:
  mass: {value: 2.0, unit: kg}
pre_solve: |
  // nothing to decide here
  const double unused = 0.0;
derivatives:
  x: v
  v: (force - 0.5 * velocity) / mass
