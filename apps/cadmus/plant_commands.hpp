// `cadmus check`, `cadmus build` and `cadmus run --offline`: from a plant.yaml
// to problems listed, a compiled plant, or a recorded run.
#pragma once

#include <string>
#include <vector>

#include "cadmus/plant/plant.hpp"

namespace cadmus::app {

// Prints every problem as file:line:column: message; returns 0 when none.
// Every problem of the plant file at its line; with `compile`, then its
// equations compiled (and cached, as `build` does), so that an error in the
// C++ shows at its YAML line too.
int check_command(const std::string& file, bool compile);

// Checks, generates and compiles (or finds in the cache); prints where the
// shared object is. Returns 0 on success.
int build_command(const std::string& file);

struct OfflineRunOptions {
  std::string file;
  double duration_s = 0.0;
  std::vector<std::string> sets;  // name=value or name[i]=value
  std::string record_csv;         // empty: no recording
  bool quiet = false;             // no progress line
};

int run_offline_command(const OfflineRunOptions& options);

}  // namespace cadmus::app
