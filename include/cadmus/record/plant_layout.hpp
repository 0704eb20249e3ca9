// What a recording of a plant run on its own holds (`cadmus run plant.yaml
// --offline --record PATH`): time, then every variable but the constants,
// arrays element by element (plant::recordable_elements), with their units.
#pragma once

#include <vector>

#include "cadmus/plant/plant.hpp"
#include "cadmus/run/record_sink.hpp"

namespace cadmus::record {

[[nodiscard]] run::RecordLayout plant_layout(const plant::Plant& plant);

// The handles of plant_layout()'s columns, in order: a record is
// [plant.time_s(), handles[0].get(), ...].
[[nodiscard]] std::vector<plant::Handle> plant_layout_handles(const plant::Plant& plant);

}  // namespace cadmus::record
