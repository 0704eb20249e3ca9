// `solver:` {step, substeps}: the plant run at another sampling period than its file's
// (applied to the plant by solver_override.cpp).
#include "section_readers.hpp"

namespace cadmus::scenario {

void read_solver(SectionReader& r, const YAML::Node& n, SolverOverride& o) {
  o.where = SectionReader::at(n);
  if (!r.expect_map(n, "solver")) return;
  r.check_keys(n, "solver", "solver");
  if (const auto h = n["step"]) {
    o.step_s = r.number(h, "solver step");
    if (o.step_s && !(*o.step_s > 0.0)) r.error(h, "solver step must be a positive time in seconds");
    else if (o.step_s) r.seconds_in_range(h, "step", *o.step_s);
  }
  if (const auto k = n["substeps"]) o.substeps = r.positive_integer(k, "solver substeps");
}

}  // namespace cadmus::scenario
