// An FMU (FMI 2.0 or 3.0, Model Exchange or Co-Simulation) loaded as a
// Cadmus plant: the same plant::Plant the executive, the links, the recorder
// and the monitor use for a plant built from plant.yaml (docs/fmi.md).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "cadmus/plant/plant.hpp"

namespace cadmus::fmi {

// A scenario's `fmu:` section (docs/scenario-format.md); every field left
// empty takes the FMU's own or Cadmus's default.
struct FmuOptions {
  // "model_exchange" or "co_simulation"; "": Model Exchange when the FMU
  // offers it (integrated by Cadmus), Co-Simulation otherwise.
  std::string interface;
  // Model Exchange: "euler", "heun" or "rk4".
  std::string solver = "rk4";
  // The sampling period; unset: the FMU's DefaultExperiment stepSize.
  std::optional<double> step_s;
  // Solver steps (Model Exchange) or doStep calls (Co-Simulation) per period.
  int substeps = 1;
  // Model Exchange: how narrow the bisection brackets a state event (s).
  double event_tolerance_s = 1e-10;
  // The instance name the FMU and the log know it by; "": the model name.
  std::string instance;
  // Debug logging asked of the FMU (loggingOn).
  bool logging = false;
};

// True for a path ending in .fmu.
bool is_fmu_path(const std::filesystem::path& path);

// Unpacks, reads, loads and initialises the FMU. Throws cadmus::Error naming
// the file and what is wrong (docs/fmi.md lists the refusals).
plant::Plant load_fmu(const std::filesystem::path& fmu, const FmuOptions& options = {});

}  // namespace cadmus::fmi
