// A campaign (docs/campaigns.md): one scenario run many times, over a grid of
// parameter values, random draws and repetitions, each run with a seed that
// follows from the campaign's seed and the run's index, its metrics (the
// scenario's score, figures over the recording) judged by pass/fail rules.
// This header is what a campaign file reads into and the runs it plans.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cadmus::campaign {

// Where something was written in the campaign file, for messages.
struct Place {
  int line = 0;
  int column = 0;
};

// A grid axis: a parameter (as `--set` takes it; `seed` is the run's seed)
// and its values as written.
struct Axis {
  std::string name;
  std::vector<std::string> values;
  Place where;
};

// A parameter drawn at random for each run from the run's seed.
struct Draw {
  enum class Kind { uniform, normal };
  std::string name;
  Kind kind = Kind::uniform;
  double a = 0.0, b = 0.0;  // uniform: low, high; normal: mean, standard deviation
  Place where;
};

// A figure of a run: a score value of the scenario, or one computed over the
// run's records with the kinds the scenario's `score:` section knows.
struct Metric {
  enum class Kind { score, mean, rms, max_abs, max, min, fraction_above, fraction_below, final_value };
  std::string name;
  Kind kind = Kind::score;
  std::string source;  // the score's name, or the recorded variable
  double threshold = 0.0;
  double from_s = 0.0;
  double until_s = 1e300;
  Place where;
  std::string unit;  // a score's unit, from the scenario
};

// "metric OP number", the scenario's condition form, with a metric's name.
struct Rule {
  enum class Op { less, less_equal, greater, greater_equal, equal, not_equal };
  std::string metric;
  Op op = Op::less;
  double value = 0.0;
  std::string text;
  Place where;
};

struct Campaign {
  std::filesystem::path file;      // the campaign file (absolute)
  std::filesystem::path scenario;  // absolute
  std::string title;
  std::vector<std::string> controller;   // empty: the scenario's own
  std::filesystem::path controller_folder;  // where the controller runs
  std::optional<std::uint64_t> seed;     // the campaign seed
  int repeat = 1;
  std::vector<Axis> grid;
  std::vector<Draw> random;
  std::vector<Metric> metrics;
  std::vector<Rule> rules;
  std::optional<double> duration_s;
  std::optional<std::string> clock;
  double timeout_s = 0.0;         // wall seconds per run; 0: none
  std::string record = "cadlog";  // cadlog, csv or none
  std::filesystem::path results;  // absolute
  std::filesystem::path runs_folder;  // where each run's files go (results/runs; `runs:`)
};

// Reads and checks a campaign file: its keys, its grid, draws, metrics and
// rules, and every parameter and metric name against the scenario and its
// plant. Throws cadmus::Error with file:line:column diagnostics. A worker,
// reading a campaign already checked, passes check_values = false: the
// names are still checked, but no grid value or draw is tried out.
Campaign read_campaign(const std::filesystem::path& file, bool check_values = true);

// One planned run: its 1-based index, the values it sets and its seed.
struct RunPlan {
  std::size_t index = 0;
  std::vector<std::pair<std::string, std::string>> values;  // grid then draws, in file order
  std::optional<std::uint64_t> seed;  // empty: the scenario's own
};

// Every run: the grid's combinations (the first axis varying slowest), each
// repeated `repeat` times, in index order.
std::vector<RunPlan> plan_runs(const Campaign& c);

// The seed of run `index` (1-based): splitmix64(splitmix64(campaign seed) + index).
std::uint64_t run_seed(std::uint64_t campaign_seed, std::uint64_t index) noexcept;
// The splitmix64 output function (Steele, Lea and Flood 2014).
std::uint64_t splitmix64(std::uint64_t x) noexcept;

// The names of the parameters, in the table's order (grid, then draws).
std::vector<std::string> parameter_names(const Campaign& c);

}  // namespace cadmus::campaign
