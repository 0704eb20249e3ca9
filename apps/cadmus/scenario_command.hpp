// `cadmus run SCENARIO.yaml`: a plant, a clock, a controller link, sources,
// events and a recording, run to the end, with a summary and timing figures.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cadmus::app {

struct ScenarioRunOptions {
  std::string file;
  double duration_s = 0.0;        // > 0 overrides the scenario's
  std::string record_csv;         // overrides the scenario's recording file
  std::string timing_json;        // write the timing statistics here
  std::vector<std::string> sets;  // name=value before the first step
  bool check_only = false;        // check the scenario and its plant, do not run
  bool monitor = false;           // serve the browser monitor (as `monitor:` in the scenario)
  int monitor_port = -1;          // >= 0 overrides the scenario's monitor port
  std::string score_json;         // write the score here
  std::vector<std::string> controller;  // non-empty: replaces the scenario's controller command
  bool no_monitor = false;        // do not serve the monitor even if the scenario asks
  std::optional<std::uint64_t> seed;    // overrides the scenario's seed
  double pace = -1.0;             // >= 0 overrides a lockstep clock's pace
  std::string clock;              // non-empty: replaces the scenario's clock (--clock)
  bool quiet = false;             // no progress line on a terminal
};

int run_scenario_command(const ScenarioRunOptions& options);

}  // namespace cadmus::app
