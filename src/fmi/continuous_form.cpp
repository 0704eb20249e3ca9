// continuous_form_obstacle (continuous_form.hpp). pre_solve and post_solve
// are no obstacle: they run at the sampling instants, which the exported FMU
// declares as time events. What is one:
// - a model called by the derivatives or the outputs: a model object may keep
//   state (a stiction latch, a filter) that advances with each call, and a
//   host calls the derivatives at points of its own choosing, as many times
//   as its method needs (the plant's RK4 takes four a substep);
// - the step itself (step_s, substep_s, step_index) named in that code: the
//   equations would change with the plant's step, which a host does not use.
#include "continuous_form.hpp"

#include "plantdef/names.hpp"

#include <set>

#include <fmt/core.h>

namespace cadmus::fmi {
using plantdef::add_identifiers;

std::string continuous_form_obstacle(const plantdef::PlantSpec& spec) {
  std::set<std::string> names;  // what the derivatives and outputs read
  if (spec.algebraic.present) add_identifiers(spec.algebraic.text, names);
  for (const auto& d : spec.derivatives) add_identifiers(d.expression.text, names);
  for (const auto& o : spec.outputs) add_identifiers(o.expression.text, names);
  for (const auto& m : spec.models) {
    if (names.contains(m.name)) {
      return fmt::format("model '{}' is called by the derivatives or the outputs, and a model may keep state that "
                         "only the plant's own steps advance",
                         m.name);
    }
  }
  for (const char* step : {"step_s", "substep_s", "step_index"}) {
    if (names.contains(step)) {
      return fmt::format("the derivatives or the outputs use '{}', the plant's own step", step);
    }
  }
  return "";
}

}  // namespace cadmus::fmi
