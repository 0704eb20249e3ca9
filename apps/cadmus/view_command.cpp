#include "view_command.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "cadmus/error.hpp"
#include "cadmus/monitor/replay_server.hpp"
#include "stop_signal.hpp"

namespace cadmus::app {
namespace {

namespace fs = std::filesystem;

// The page's plots and 3D view from --scenario, else from the scenario the log names
// when it can still be read; without either the page chooses, as for a new plant.
monitor::ScenarioMonitorLayout monitor_layout(const ViewOptions& o, const std::string& named) {
  if (!o.scenario.empty()) return monitor::scenario_monitor_layout(o.scenario);
  if (named.empty()) return {};
  const auto found = monitor::find_recorded_scenario(named, o.log);
  if (found.empty()) {
    fmt::print(stderr,
               "cadmus: warning: the scenario the recording names ('{}') is not found here or beside "
               "the log: the page chooses its own plots and no 3D view (give it with --scenario FILE)\n",
               named);
    return {};
  }
  try {
    return monitor::scenario_monitor_layout(found);
  } catch (const Error& e) {
    fmt::print(stderr, "cadmus: warning: the recorded scenario {} cannot be read now ({}); "
                       "the page chooses its own plots (give one with --scenario FILE)\n",
               found.string(), e.what());
    return {};
  }
}

}  // namespace

CLI::App* add_view_subcommand(CLI::App& app, ViewOptions& o) {
  auto* cmd = app.add_subcommand("view", "open the browser monitor on a recording (a binary log), until Ctrl-C");
  cmd->add_option("RECORDING", o.log, "the binary log a run recorded (.cadlog)")->required();
  cmd->add_option("--scenario", o.scenario,
                  "take the page's plots and 3D view from this scenario (default: the one the log names)");
  cmd->add_option("--bind", o.bind, "numeric address to serve on; any but loopback requires a token")
      ->capture_default_str();
  cmd->add_option("--port", o.port, "port (0: any free one)")->capture_default_str();
  cmd->add_option("--token", o.token, "the token every request must carry (generated off loopback)");
  return cmd;
}

int view_command(const ViewOptions& o) {
  const auto& stop_requested = stop_on_signals();  // first: an interruption while reading still ends cleanly
  if (!fs::is_regular_file(o.log)) {
    throw Error(ErrorCode::file_not_found, o.log + ": no such recording");
  }
  monitor::ReplayOptions options;
  options.bind_address = o.bind;
  options.port = o.port;
  options.token = o.token;
  options.web_root = CADMUS_WEB_ROOT;
  options.layout_for = [&](const std::string& named) { return monitor_layout(o, named); };
  monitor::ReplayServer server(o.log, options);
  for (const auto& name : server.unknown_plot_names()) {
    fmt::print(stderr, "cadmus: warning: the scenario plots '{}', which the recording does not hold\n", name);
  }
  const char* how = server.complete() ? "" : "cadmus: warning: ";
  fmt::print(server.complete() ? stdout : stderr, "{}{}: {} records; {}\n", how, o.log, server.records(),
             server.end_message());
  fmt::print("monitor: {}\n", server.url());
  std::fflush(stdout);
  std::fflush(stderr);
  while (!stop_requested.load()) ::usleep(50'000);
  server.stop();
  fmt::print("replay closed\n");
  return 0;
}

}  // namespace cadmus::app
