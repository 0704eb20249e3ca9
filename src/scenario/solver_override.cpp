#include "solver_override.hpp"

#include <cmath>
#include <string>

#include <fmt/core.h>

namespace cadmus::scenario {

bool apply_solver_override(const SolverOverride& o, plantdef::Solver& solver,
                           plantdef::Diagnostics& d) {
  if (!o.step_s && !o.substeps) return true;
  const double internal_step = solver.step_s / solver.substeps;
  const double step = o.step_s.value_or(solver.step_s);
  int substeps = solver.substeps;
  if (o.substeps) {
    substeps = *o.substeps;
  } else {
    const double ratio = step / internal_step;
    substeps = static_cast<int>(std::lround(ratio));
    if (substeps < 1 || std::abs(ratio - substeps) > 1e-9 * ratio) {
      d.error(o.where, fmt::format("solver step {:g} s is not a whole number of the plant's "
                                   "solver steps of {:g} s: give 'substeps' too",
                                   step, internal_step));
      return false;
    }
  }
  solver.step_s = step;
  solver.substeps = substeps;
  return true;
}

}  // namespace cadmus::scenario
