// `cadmus demo spindle`: the spindle drive of thesis chapter 5 under a constant
// torque command, solved two ways side by side (RK4 ODE and ZOH difference
// equations), printed as a table.
#pragma once

namespace cadmus::app {

struct SpindleDemoOptions {
  double duration_s = 20.0;
  double command_nm = 30.0;
  double print_every_s = 1.0;
};

int run_spindle_demo(const SpindleDemoOptions& options);

}  // namespace cadmus::app
