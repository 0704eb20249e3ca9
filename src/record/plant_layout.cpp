#include "cadmus/record/plant_layout.hpp"

namespace cadmus::record {

run::RecordLayout plant_layout(const plant::Plant& plant) {
  run::RecordLayout layout;
  layout.plant_name = std::string(plant.name());
  layout.step_s = plant.sample_time_s();
  for (const auto& e : plant::recordable_elements(plant)) {
    const auto& v = plant.variables()[e.variable];
    layout.columns.push_back({e.name, v.unit, v.kind, v.type});
  }
  return layout;
}

std::vector<plant::Handle> plant_layout_handles(const plant::Plant& plant) {
  std::vector<plant::Handle> handles;
  for (const auto& e : plant::recordable_elements(plant))
    handles.push_back(plant.handle(e.variable, e.element));
  return handles;
}

}  // namespace cadmus::record
