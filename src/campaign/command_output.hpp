// A scheduler command (sbatch, squeue, sacct, sinfo) run to its end, its
// output captured: the Slurm backend's only way of talking to Slurm.
#pragma once

#include <string>
#include <vector>

namespace cadmus::campaign {

struct CommandOutput {
  int status = -1;     // the exit status; -1 when it could not start or was killed
  std::string out, err;
  std::string ending;  // "exited with status 1", "could not start: No such file or directory"
};

// args[0] is looked up on PATH.
CommandOutput run_command(const std::vector<std::string>& args);

}  // namespace cadmus::campaign
