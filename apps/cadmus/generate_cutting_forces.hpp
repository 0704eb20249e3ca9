// `cadmus cutting-forces`: the three per-axis cutting-force records of thesis
// section 6.2.2 (eqs. 6.15-6.17) as raw little-endian float32 files.
#pragma once

#include <string>

namespace cadmus::app {

struct CuttingForcesOptions {
  std::string load = "light";  // light, medium or heavy: 1, 2.5 or 4 kN peak resultant
  double duration_s = 30.0;
  double step_s = 0.001;
  std::string out_dir;  // created if missing
  std::string name;     // file prefix; empty = the load's name
};

int run_cutting_forces(const CuttingForcesOptions& options);

}  // namespace cadmus::app
