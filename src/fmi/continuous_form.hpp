// Whether a plant file can be offered to another host as a continuous-time
// model (an exported FMU's Model Exchange interface, docs/fmi.md "Export"):
// the host integrates the states with its own method and step, so the
// derivatives and outputs must not depend on the plant's own solver.
#pragma once

#include <string>

#include "plantdef/plant_spec.hpp"

namespace cadmus::fmi {

// "" when the plant's derivatives and outputs are functions of its states,
// inputs, parameters, held variables and time alone; otherwise what ties them
// to the plant's own fixed-step loop, for the message that says Model Exchange
// is not offered.
std::string continuous_form_obstacle(const plantdef::PlantSpec& spec);

}  // namespace cadmus::fmi
