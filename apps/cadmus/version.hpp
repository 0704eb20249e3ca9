// What `cadmus --version` prints: the project's version (CMake's project VERSION, passed in
// as CADMUS_VERSION) and the plant ABI version a compiled plant must match (plant_abi.h).
#pragma once

#include <fmt/core.h>

#include <string>

#include "cadmus/plant/plant_abi.h"

namespace cadmus::app {

// "cadmus 0.1.0 (plant ABI 2)".
inline std::string version_text() {
  return fmt::format("cadmus {} (plant ABI {})", CADMUS_VERSION,
                     static_cast<unsigned>(CADMUS_PLANT_ABI_VERSION));
}

}  // namespace cadmus::app
