// Semantic checks of a parsed plant: names, one derivative per state, the
// solver, input ranges, empty equations. Problems go to `diagnostics`.
#pragma once

#include "diagnostics.hpp"
#include "plant_spec.hpp"

namespace cadmus::plantdef {

void validate_plant(const PlantSpec& spec, Diagnostics& diagnostics);

}  // namespace cadmus::plantdef
