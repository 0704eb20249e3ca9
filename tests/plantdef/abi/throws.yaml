# A plant whose code throws, at each place the plant interface runs it: a
# model that refuses its size at reset, an equation that leaves its table in a
# step, a hook that throws something that is not a std::exception, an output
# that refuses an edited state. Each must come back as an error with the
# plant's message, never as std::terminate.
name: throws
solver: {method: abm4, step: 0.01, substeps: 4}
includes:
  - stdexcept
  - vector
states:
  y: {initial: 1.0}
parameters:
  table_size: {type: uint64, value: 8}
  throw_at_step: {type: int64, value: -1}
models:
  table:
    type: std::vector<double>
    init: static_cast<std::size_t>(table_size)
pre_solve: |
  if (step_index == throw_at_step) throw 42;
derivatives:
  y: "t < 0.05 ? -y : throw std::runtime_error(\"y left its table at t = 0.05 s\")"
outputs:
  y_checked: "y > 100.0 ? throw std::domain_error(\"y above 100 has no meaning\") : y"
