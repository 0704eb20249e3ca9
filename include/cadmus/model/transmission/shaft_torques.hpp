// The pair of torques a two-shaft coupling (gear mesh with backlash, elastic belt)
// applies to its shafts; used by gear_backlash.hpp (eqs. 3.6-3.7) and belt.hpp (3.19-3.20).
#pragma once

namespace cadmus::model {

// Torque [N m] the coupling applies to each shaft, positive in that shaft's own
// positive sense; a plant adds each to the matching shaft's equation of motion.
struct ShaftTorques {
  double input_nm;
  double output_nm;
};

}  // namespace cadmus::model
