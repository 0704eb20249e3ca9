// A plant file (docs/plant-format.md) from the outside: checked, with every
// problem as data, and built into a shared object that Plant::load takes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cadmus/error.hpp"

namespace cadmus::plant {

// Every problem of the file, each at its line and column; empty when none.
std::vector<Diagnostic> check_file(const std::filesystem::path& file);

struct BuiltPlant {
  std::string name;                     // the plant's `name:`
  std::filesystem::path shared_object;  // for Plant::load
  bool cached = false;                  // true when nothing had to be compiled
};

// Checks, generates and compiles the plant, or finds it in the cache. Throws
// cadmus::Error: file_not_found, parse or validation (with the diagnostics),
// compile (with the compiler's messages at the file's lines).
BuiltPlant build_file(const std::filesystem::path& file);

}  // namespace cadmus::plant
