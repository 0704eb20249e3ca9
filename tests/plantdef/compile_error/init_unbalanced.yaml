# A model whose init leaves a bracket open: every message of the compiler must
# point at this file (line 11, where the init is), none at the generated C++,
# which a failed build does not keep.
name: init_unbalanced
solver: {method: rk4, step: 0.001}
states:
  x: {initial: 1.0}
models:
  gain:
    type: double
    init: (2.0 * 3.0
derivatives:
  x: -gain * x
