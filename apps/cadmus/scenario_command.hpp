// `cadmus run SCENARIO.yaml`: a plant, a clock, a controller link, sources,
// events and a recording, run to the end, with a summary and timing figures.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cadmus::app {

// What a run ended with, for a caller that runs several (`cadmus grade`).
struct ScenarioOutcome {
  struct Figure {
    std::string name, unit;
    double value;  // NaN: no step in its window
  };
  std::string status, reason;
  long long steps = 0;
  std::vector<Figure> score;
};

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
  ScenarioOutcome* outcome = nullptr;   // filled at the end when given
  std::optional<std::uint64_t> seed;    // overrides the scenario's seed
  double pace = -1.0;             // >= 0 overrides a lockstep clock's pace
};

int run_scenario_command(const ScenarioRunOptions& options);

}  // namespace cadmus::app
