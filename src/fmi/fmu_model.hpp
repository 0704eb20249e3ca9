// What one loaded FMU shares among its instances: the unpacked files, the
// binary, the model description, the variable map and the plant table the
// rest of Cadmus calls (plant_abi.h). It outlives every instance.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "archive.hpp"
#include "cadmus/fmi/fmu_plant.hpp"
#include "cadmus/plant/plant_abi.h"
#include "fmu_calls.hpp"
#include "me_integrator.hpp"
#include "model_description.hpp"
#include "variable_map.hpp"

namespace cadmus::fmi {

struct Library {
  void* handle = nullptr;
  Library() = default;
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  ~Library();
};

struct FmuModel {
  ExtractedFmu files;  // declared first: removed after the binary is closed
  Library library;
  std::string fmu_name;
  ModelDescription md;
  VariableMap map;
  InterfaceKind kind = InterfaceKind::model_exchange;
  Method method = Method::rk4;
  FmuOptions options;
  std::filesystem::path so;
  std::string solver_name;
  std::vector<cadmus_variable_info> infos;
  cadmus_plant_abi abi{};
};

// The table's functions (fmu_plant.cpp); `instance` is an FmuInstance.
void fill_plant_table(FmuModel& model);
// A new instance, initialised; throws cadmus::Error.
void* create_instance(FmuModel& model);

}  // namespace cadmus::fmi
