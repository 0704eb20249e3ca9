// Where an executable is: the path itself when it names a folder, else the
// first match on PATH (an empty PATH entry being the current folder).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace cadmus::common {

std::optional<std::filesystem::path> find_program(const std::string& program);

}  // namespace cadmus::common
