// A controller program Cadmus starts at the other end of the link, standing in
// for the user's board (the reference controller, or a student's PC program).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace cadmus::run {

// The program a controller command starts, as it will be found from `folder`, the
// folder it runs in: a path with a slash (./my_controller, bin/ctl) relative to that
// folder, as its arguments are; a bare name on PATH, then in this build's firmware
// folder. Empty when there is no such executable.
std::string find_controller(const std::string& program, const std::string& folder);

class ControllerProcess {
 public:
  // Starts `command` (argv[0] searched on PATH) with {device} and {port}
  // replaced, in `folder` (the scenario's, so its relative paths work from
  // anywhere), its standard output and error appended to `output` when given
  // (a graded run's log). Throws cadmus::Error (controller_exit) naming the
  // program if it cannot start.
  ControllerProcess(std::vector<std::string> command, const std::string& device, int port,
                    const std::string& folder, const std::string& output = {});
  ~ControllerProcess();
  ControllerProcess(const ControllerProcess&) = delete;
  ControllerProcess& operator=(const ControllerProcess&) = delete;

  // Waits up to timeout_s for it to exit, then SIGTERM, then SIGKILL.
  // Returns a description: "exited with 0", "killed by signal 15 after 5 s".
  std::string finish(double timeout_s);
  // True while the program has not exited (reaps it, without waiting, if it has).
  [[nodiscard]] bool running();
  // Once running() has seen it exit: "exited with 3", "killed by signal 11".
  [[nodiscard]] std::string ending() const;
  [[nodiscard]] const std::string& program() const noexcept { return program_; }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool exited_ = false;
  std::string program_;
};

}  // namespace cadmus::run
