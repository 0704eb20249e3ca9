// `cadmus view RECORDING`: the browser monitor on a finished recording (docs/monitor.md
// "Replay"), served until SIGINT or SIGTERM.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace cadmus::app {

struct ViewOptions {
  std::string log;        // the binary log (.cadlog)
  std::string scenario;   // its monitor section; default: the scenario the log names
  std::string bind = "127.0.0.1";
  int port = 0;
  std::string token;
};

CLI::App* add_view_subcommand(CLI::App& app, ViewOptions& options);

// Serves the replay, prints `monitor: URL`, waits for SIGINT or SIGTERM and returns 0;
// throws cadmus::Error for a log that cannot be read or an address that cannot be bound.
int view_command(const ViewOptions& options);

}  // namespace cadmus::app
