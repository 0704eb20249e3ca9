// Which kind of YAML file `cadmus run` was given: a scenario, a plant, or neither yet.
#include "parse_scenario.hpp"

#include <yaml-cpp/yaml.h>

namespace cadmus::scenario {

RunFileKind run_file_kind(const std::filesystem::path& file) {
  if (file.extension() == ".fmu") return RunFileKind::plant;  // an FMU, run as a plant (docs/fmi.md)
  try {
    const auto root = YAML::LoadFile(file.string());
    return root.IsMap() && root["plant"] ? RunFileKind::scenario : RunFileKind::plant;
  } catch (const YAML::Exception&) {  // missing, unreadable or not YAML: its reader says which
    return RunFileKind::unreadable;
  }
}

bool looks_like_scenario(const std::filesystem::path& file) {
  return run_file_kind(file) == RunFileKind::scenario;
}

}  // namespace cadmus::scenario
