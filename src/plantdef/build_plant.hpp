// Generated source -> shared object, through the system C++ compiler, cached
// by content hash: an unchanged plant (same YAML, same Cadmus headers, same
// compiler and flags) is not compiled again. A failed build leaves nothing
// in the cache.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "plant_spec.hpp"

namespace cadmus::plantdef {

struct BuildOptions {
  std::filesystem::path cache_dir;    // $CADMUS_CACHE_DIR, else $XDG_CACHE_HOME/cadmus, else ~/.cache/cadmus
  std::string compiler;               // $CXX, else c++
  std::vector<std::string> flags;     // -std=c++20 -O3 -fPIC -shared ...
  std::filesystem::path include_dir;  // Cadmus's public headers
  std::filesystem::path library_dir;  // where libcadmus_core.so is, linked by every plant
  // Link the model library into the plant, its symbols hidden (libcadmus_core_embed.a),
  // instead of against libcadmus_core.so: a plant that must run in another program,
  // which may have loaded a libcadmus_core.so of its own (an exported FMU).
  bool self_contained = false;
  // Called with the compiler's warnings about the plant's code (at plant.yaml
  // lines), again on a cached build; default_build_options() prints them on
  // stderr. Empty: only BuildResult::warnings has them.
  std::function<void(const std::string&)> report_warnings;
};

BuildOptions default_build_options();

struct BuildResult {
  std::filesystem::path shared_object;
  std::filesystem::path source;  // the generated C++, kept beside it
  bool cached = false;           // true when nothing had to be compiled
  // The compiler's warnings (-Wall -Wextra), at plant.yaml:line:column, without
  // the context lines about the generated code; "" when there were none.
  std::string warnings;
};

// Throws cadmus::Error with the compiler's output when compilation fails,
// or naming the compiler when it cannot be found.
BuildResult build_plant(const PlantSpec& spec, const BuildOptions& options);

}  // namespace cadmus::plantdef
