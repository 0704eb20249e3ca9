// A scenario's `solver:` section applied to its plant's solver before the
// build: another sampling period, with the solver's own step kept unless the
// scenario gives substeps (docs/scenario-format.md).
#pragma once

#include "plantdef/diagnostics.hpp"
#include "plantdef/plant_spec.hpp"
#include "scenario_spec.hpp"

namespace cadmus::scenario {

// False, with the problem at the scenario's `solver:` line, when the period
// is not a whole number of the plant's solver steps.
bool apply_solver_override(const SolverOverride& o, plantdef::Solver& solver,
                           plantdef::Diagnostics& scenario_diagnostics);

}  // namespace cadmus::scenario
