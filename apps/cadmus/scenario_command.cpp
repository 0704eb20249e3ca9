#include "scenario_command.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cadmus/error.hpp"
#include "cadmus/session.hpp"
#include "progress_line.hpp"
#include "run_summary.hpp"
#include "stop_signal.hpp"

namespace cadmus::app {
namespace {

namespace fs = std::filesystem;

void write_file(const std::string& path, const std::string& text, const std::string& what) {
  std::ofstream out(path);
  out << text;
  if (!out) throw Error(ErrorCode::io, "cannot write " + what + " '" + path + "'");
}

SessionOptions session_options(const ScenarioRunOptions& o) {
  SessionOptions s;
  if (o.duration_s > 0) s.duration_s = o.duration_s;
  if (!o.record_csv.empty()) s.record = o.record_csv;
  s.seed = o.seed;
  s.sets = o.sets;
  if (o.monitor) s.monitor = true;
  if (o.monitor_port >= 0) s.monitor_port = o.monitor_port;
  if (o.pace >= 0.0) s.pace = o.pace;
  if (!o.clock.empty()) s.clock = o.clock;
  s.controller = o.controller;
  s.interrupt = &stop_flag();
  s.on_linger = [](double seconds, const std::string& url) {
    fmt::print("monitor: serving the ended run for {} s more at {}\n", seconds, url);
    std::fflush(stdout);
  };
  return s;
}

// What the run prints before its first step: where to look, where to connect.
void announce(const Session& session, const ScenarioRunOptions& o) {
  if (const auto url = session.monitor_url(); !url.empty()) fmt::print("monitor: {}\n", url);
  for (const auto& w : session.warnings()) fmt::print(stderr, "cadmus: warning: {}\n", w);
  const auto& r = session.report();
  const auto& link = session.controller_device();
  fmt::print("running {} ({} clock, seed {}){}\n", o.file, r.clock, r.seed,
             session.link_description().empty() ? "" : ", link " + session.link_description());
  if (!link.empty() && session.waits_for_first_commands() && !session.starts_controller()) {
    const double timeout = session.start_timeout_s();
    fmt::print("waiting for the controller's first commands on {}{}\n", session.connect_to(),
               timeout > 0.0 ? fmt::format(" (for {:g} s)", timeout) : " (Ctrl-C ends the run)");
  }
  std::fflush(stdout);
}

}  // namespace

int run_scenario_command(const ScenarioRunOptions& options) {
  auto session = Session::open(options.file, session_options(options));
  if (options.check_only) {
    fmt::print("{}: ok (plant '{}')\n", options.file, session.plant().name());
    return 0;
  }
  stop_on_signals();
  session.start();
  announce(session, options);
  {
    ProgressLine line(session, !options.quiet && isatty(STDERR_FILENO));
    session.run();
  }
  const auto& report = session.finish();
  fmt::print("{}", run_summary(report));
  if (!options.timing_json.empty()) write_file(options.timing_json, run::timing_json(report), "timing statistics");
  if (!options.score_json.empty()) write_file(options.score_json, run::score_json(report), "the score");
  return exit_status(report.status);
}

}  // namespace cadmus::app
