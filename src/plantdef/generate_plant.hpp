// PlantSpec -> C++ source of a shared object exporting cadmus_plant_entry().
// The user's equations are emitted with #line directives that point at the
// YAML line and column where they were written, so the compiler's errors do.
#pragma once

#include <string>

#include "plant_spec.hpp"

namespace cadmus::plantdef {

// `generated_name` is the file name the source will be compiled from; lines
// that are not the user's are attributed to it.
std::string generate_plant(const PlantSpec& spec, const std::string& generated_name);

}  // namespace cadmus::plantdef
