#include "plant_commands.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <thread>

#include "cadmus/error.hpp"
#include "cadmus/plant/plant.hpp"
#include "cadmus/plantdef/plant_file.hpp"
#include "cadmus/session.hpp"
#include "progress_line.hpp"
#include "run_summary.hpp"

namespace cadmus::app {

int check_command(const std::string& file, bool compile) {
  const auto problems = plant::check_file(file);
  for (const auto& p : problems) fmt::print(stderr, "{}\n", p.text());
  if (!problems.empty()) {
    fmt::print(stderr, "{}: {} problem{}\n", file, problems.size(), problems.size() == 1 ? "" : "s");
    return 1;
  }
  if (!compile) {
    fmt::print("{}: ok (not compiled)\n", file);
    return 0;
  }
  try {
    (void)plant::build_file(file);  // its warnings, at their lines, go to stderr
  } catch (const Error& e) {
    if (e.code() != ErrorCode::compile) throw;
    const std::string what = e.what();
    fmt::print(stderr, "{}", what.substr(what.find('\n') + 1));  // the messages, without "compiling ... failed"
    fmt::print(stderr, "{}: its equations do not compile (the messages above are at its lines)\n", file);
    return exit_status(e.code());
  }
  fmt::print("{}: ok (checked and compiled)\n", file);
  return 0;
}

int build_command(const std::string& file) {
  const auto built = plant::build_file(file);
  fmt::print("{} plant '{}': {}\n", built.cached ? "cached" : "built", built.name, built.shared_object.string());
  return 0;
}

int run_offline_command(const OfflineRunOptions& options) {
  if (!(options.duration_s > 0.0) || !std::isfinite(options.duration_s)) {
    throw Error(ErrorCode::invalid_argument, "--duration must be a positive number of seconds");
  }
  SessionOptions o;
  o.plant_offline = true;
  o.duration_s = options.duration_s;
  o.sets = options.sets;
  if (!options.record_csv.empty()) o.record = options.record_csv;
  auto session = Session::open(options.file, std::move(o));
  const bool progress = !options.quiet && isatty(STDERR_FILENO);
  {
    ProgressLine line(session, progress);
    session.run();
  }
  const auto& r = session.finish();
  fmt::print("{}", run_summary(r));
  fmt::print("plant '{}': {:.0f} steps/s, {:.1f} x real time\n", session.plant().name(),
             r.wall_s > 0 ? static_cast<double>(r.steps) / r.wall_s : 0.0, r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0);
  return exit_status(r.status);
}

}  // namespace cadmus::app
