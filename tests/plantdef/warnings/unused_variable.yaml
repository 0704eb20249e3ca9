# A plant that builds, with one thing the compiler warns about: a variable in
# the algebraic block that nothing uses. The warning must name line 13,
# column 16 of this file, and nothing of the generated code around it.
name: unused_variable
solver: {method: rk4, step: 0.001}
states:
  x: {initial: 1.0}
parameters:
  rate: {value: 2.0}
algebraic: |
  const double decay = rate * x;
  // the line below is left over from an earlier model
  const double spare = rate * rate;
derivatives:
  x: -decay
