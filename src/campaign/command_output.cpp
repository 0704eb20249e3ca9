#include "command_output.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

extern char** environ;

namespace cadmus::campaign {
namespace {

// Output goes to unlinked temporary files, so neither pipe can fill and block the command.
int temporary_file() {
  const char* dir = std::getenv("TMPDIR");
  std::string name = std::string(dir && *dir ? dir : "/tmp") + "/cadmus-command-XXXXXX";
  const int fd = mkstemp(name.data());
  if (fd >= 0) unlink(name.c_str());
  return fd;
}

std::string contents(int fd) {
  std::string out;
  lseek(fd, 0, SEEK_SET);
  char buffer[4096];
  for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) > 0;) out.append(buffer, static_cast<std::size_t>(n));
  close(fd);
  return out;
}

}  // namespace

CommandOutput run_command(const std::vector<std::string>& args) {
  CommandOutput r;
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int out = temporary_file(), err = temporary_file();
  if (out < 0 || err < 0) {
    r.ending = std::string("could not start: no temporary file: ") + std::strerror(errno);
    return r;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    close(out);
    close(err);
    r.ending = std::string("could not start: ") + std::strerror(rc);
    r.err = args[0] + ": " + std::strerror(rc);
    return r;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.out = contents(out);
  r.err = contents(err);
  if (WIFEXITED(status)) {
    r.status = WEXITSTATUS(status);
    r.ending = "exited with status " + std::to_string(r.status);
  } else {
    r.ending = "killed by signal " + std::to_string(WTERMSIG(status));
  }
  return r;
}

}  // namespace cadmus::campaign
