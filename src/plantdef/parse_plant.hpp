// Reading plant.yaml into a PlantSpec. Structural problems (unknown fields,
// wrong node kinds, values that do not parse) are reported with their
// location; semantic checks are validate_plant's.
#pragma once

#include <filesystem>
#include <optional>

#include "diagnostics.hpp"
#include "plant_spec.hpp"

namespace cadmus::plantdef {

// nullopt when the file cannot be read or is not YAML; otherwise the spec,
// possibly with problems added to `diagnostics`.
std::optional<PlantSpec> parse_plant(const std::filesystem::path& file, Diagnostics& diagnostics);

// parse_plant followed by validate_plant: true when there is no problem.
bool check_plant(const std::filesystem::path& file, Diagnostics& diagnostics, PlantSpec& spec);

}  // namespace cadmus::plantdef
