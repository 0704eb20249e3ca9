#include "controller_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

#include "cadmus/error.hpp"
#include "common/find_program.hpp"

extern char** environ;

namespace cadmus::run {
namespace {

std::string substitute(std::string arg, const std::string& key, const std::string& value) {
  for (auto pos = arg.find(key); pos != std::string::npos; pos = arg.find(key, pos + value.size())) {
    arg.replace(pos, key.size(), value);
  }
  return arg;
}

// Polls waitpid for up to `seconds`; true when the child has exited.
bool wait_for(pid_t pid, double seconds, int& status) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  do {
    if (waitpid(pid, &status, WNOHANG) == pid) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  } while (std::chrono::steady_clock::now() < end);
  return false;
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited with " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "ended";
}

}  // namespace

std::string find_controller(const std::string& program, const std::string& folder) {
  namespace fs = std::filesystem;
  if (program.find('/') != std::string::npos) {
    const fs::path path = program[0] == '/' ? fs::path(program) : fs::absolute(folder.empty() ? "." : folder) / program;
    return access(path.c_str(), X_OK) == 0 ? path.lexically_normal().string() : std::string();
  }
  if (auto found = common::find_program(program)) return found->string();
  const std::string built = std::string(CADMUS_FIRMWARE_BIN_DIR) + "/" + program;
  return access(built.c_str(), X_OK) == 0 ? built : std::string();
}

ControllerProcess::ControllerProcess(std::vector<std::string> command, const std::string& device,
                                     int port, const std::string& folder, const std::string& output) {
  if (command.empty()) throw Error(ErrorCode::controller_exit, "controller command is empty");
  for (auto& arg : command) {
    arg = substitute(substitute(arg, "{device}", device), "{port}", std::to_string(port));
  }
  program_ = command[0];
  // Absolute before the chdir; when not found, posix_spawn names it in its error.
  if (auto found = find_controller(command[0], folder); !found.empty()) command[0] = found;
  std::vector<char*> argv;
  for (auto& arg : command) argv.push_back(arg.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!folder.empty()) posix_spawn_file_actions_addchdir_np(&actions, folder.c_str());
  // The child opens its log after the chdir: the path must not depend on it.
  const std::string log = output.empty() ? std::string() : std::filesystem::absolute(output).string();
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  }
  const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    pid_ = -1;
    throw Error(ErrorCode::controller_exit,
                "cannot start controller '" + program_ + "': " + std::strerror(rc));
  }
}

ControllerProcess::~ControllerProcess() {
  if (pid_ > 0) finish(0.5);
}

bool ControllerProcess::running() {
  if (pid_ <= 0 || exited_) return false;
  if (waitpid(pid_, &status_, WNOHANG) == pid_) exited_ = true;
  return !exited_;
}

std::string ControllerProcess::ending() const { return exited_ ? describe(status_) : "running"; }

std::string ControllerProcess::finish(double timeout_s) {
  if (pid_ <= 0) return "not running";
  int status = status_;
  std::string how;
  if (exited_ || wait_for(pid_, timeout_s, status)) {
    how = describe(status);
  } else {
    kill(pid_, SIGTERM);
    if (!wait_for(pid_, 2.0, status)) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status, 0);
    }
    how = describe(status) + " after " + std::to_string(timeout_s) + " s";
  }
  pid_ = -1;
  return how;
}

}  // namespace cadmus::run
