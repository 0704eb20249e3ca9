#include "grade_command.hpp"

#include <fcntl.h>
#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "cadmus/error.hpp"
#include "scenario_command.hpp"

namespace cadmus::app {
namespace {

namespace fs = std::filesystem;

struct Axis {
  std::string name;
  std::vector<std::string> values;
};

Axis parse_vary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw Error(ErrorCode::invalid_argument, "--vary '" + text + "': expected name=v1,v2,...");
  }
  Axis a{text.substr(0, eq), {}};
  std::stringstream list(text.substr(eq + 1));
  for (std::string v; std::getline(list, v, ',');) {
    if (v.empty()) throw Error(ErrorCode::invalid_argument, "--vary '" + text + "': an empty value");
    a.values.push_back(v);
  }
  return a;
}

// Every combination, the first axis varying slowest.
std::vector<std::vector<std::string>> combinations(const std::vector<Axis>& axes) {
  std::vector<std::vector<std::string>> out{{}};
  for (const auto& a : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& partial : out) {
      for (const auto& v : a.values) {
        next.push_back(partial);
        next.back().push_back(v);
      }
    }
    out = std::move(next);
  }
  return out;
}

// The run's own printout goes to its log file, not the terminal.
class Redirect {
 public:
  explicit Redirect(const fs::path& log) {
    std::fflush(stdout);
    std::fflush(stderr);
    out_ = dup(1);
    err_ = dup(2);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw Error(ErrorCode::invalid_argument, "cannot write '" + log.string() + "'");
    dup2(fd, 1);
    dup2(fd, 2);
    close(fd);
  }
  ~Redirect() {
    std::fflush(stdout);
    std::fflush(stderr);
    dup2(out_, 1);
    dup2(err_, 2);
    close(out_);
    close(err_);
  }
  Redirect(const Redirect&) = delete;
  Redirect& operator=(const Redirect&) = delete;

 private:
  int out_ = -1, err_ = -1;
};

// The first line of a log that reports an error, for the one-line summary.
std::string first_error(const fs::path& log) {
  std::ifstream in(log);
  const std::string prefix = "cadmus: error: ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
    if (line.find("error") != std::string::npos) return line;
  }
  return "see the log";
}

struct Row {
  std::vector<std::string> values;  // of the varied names
  ScenarioOutcome outcome;
};

std::string cell(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "-"; }

// Mean, smallest and largest of each figure over the runs that have it.
struct Summary {
  std::vector<double> mean, low, high;
};

Summary summarise(const std::vector<Row>& rows, std::size_t figures) {
  Summary s;
  for (std::size_t f = 0; f < figures; ++f) {
    double sum = 0.0, low = std::numeric_limits<double>::infinity(), high = -low;
    int n = 0;
    for (const auto& r : rows) {
      if (f >= r.outcome.score.size() || !std::isfinite(r.outcome.score[f].value)) continue;
      const double v = r.outcome.score[f].value;
      sum += v;
      low = std::min(low, v);
      high = std::max(high, v);
      ++n;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.mean.push_back(n ? sum / n : nan);
    s.low.push_back(n ? low : nan);
    s.high.push_back(n ? high : nan);
  }
  return s;
}

// A Markdown table: readable as text, and renders as a table where Markdown does.
std::string scorecard(const GradeOptions& o, const std::vector<Axis>& axes, const std::vector<Row>& rows,
                      const std::vector<ScenarioOutcome::Figure>& figures) {
  std::string out = "# Scorecard" + (o.title.empty() ? "" : ": " + o.title) + "\n\n";
  out += "scenario: " + o.scenario + "\n";
  std::string command;
  for (const auto& a : o.controller) command += (command.empty() ? "" : " ") + a;
  out += "controller: " + (command.empty() ? std::string("the scenario's own") : command) + "\n\n";
  std::string header = "| run |", rule = "|---|";
  for (const auto& a : axes) {
    header += " " + a.name + " |";
    rule += "---|";
  }
  header += " status |";
  rule += "---|";
  for (const auto& f : figures) {
    header += " " + f.name + (f.unit.empty() ? "" : " [" + f.unit + "]") + " |";
    rule += "---:|";
  }
  out += header + "\n" + rule + "\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::string line = fmt::format("| {} |", i + 1);
    for (const auto& v : rows[i].values) line += " " + v + " |";
    line += " " + rows[i].outcome.status + " |";
    for (std::size_t f = 0; f < figures.size(); ++f) {
      line += " " + (f < rows[i].outcome.score.size() ? cell(rows[i].outcome.score[f].value) : "-") + " |";
    }
    out += line + "\n";
  }
  const auto s = summarise(rows, figures.size());
  const std::pair<const char*, const std::vector<double>*> lines[] = {
      {"mean", &s.mean}, {"lowest", &s.low}, {"highest", &s.high}};
  for (const auto& [label, values] : lines) {
    std::string line = fmt::format("| {} |", label);
    for (std::size_t a = 0; a < axes.size(); ++a) line += " |";
    line += " |";
    for (double v : *values) line += " " + cell(v) + " |";
    out += line + "\n";
  }
  return out;
}

void write_csv(const fs::path& file, const std::vector<Axis>& axes, const std::vector<Row>& rows,
               const std::vector<ScenarioOutcome::Figure>& figures) {
  std::ofstream out(file);
  out << "run";
  for (const auto& a : axes) out << "," << a.name;
  out << ",status";
  for (const auto& f : figures) out << "," << f.name;
  out << "\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    out << i + 1;
    for (const auto& v : rows[i].values) out << "," << v;
    out << "," << rows[i].outcome.status;
    for (const auto& f : rows[i].outcome.score) out << "," << (std::isfinite(f.value) ? fmt::format("{:.17g}", f.value) : "");
    out << "\n";
  }
  if (!out) throw Error(ErrorCode::invalid_argument, "cannot write '" + file.string() + "'");
}

// The options of run i: the scenario, the controller, the varied values.
ScenarioRunOptions run_options(const GradeOptions& o, const std::vector<Axis>& axes,
                               const std::vector<std::string>& values, const fs::path& dir, std::size_t i) {
  ScenarioRunOptions r;
  r.file = o.scenario;
  r.controller = o.controller;
  r.no_monitor = true;
  r.record_csv = (dir / fmt::format("run-{}.csv", i + 1)).string();
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (axes[a].name == "seed") {
      r.seed = std::stoull(values[a]);
    } else {
      r.sets.push_back(axes[a].name + "=" + values[a]);
    }
  }
  return r;
}

// One run (or check) with its printout in `log`; its exit status.
int run_logged(const ScenarioRunOptions& r, const fs::path& log) {
  Redirect to(log);
  try {
    return run_scenario_command(r);
  } catch (const std::exception& e) {
    fmt::print(stderr, "cadmus: error: {}\n", e.what());
    return 1;
  }
}

}  // namespace

int grade_command(const GradeOptions& o) {
  std::vector<Axis> axes;
  for (const auto& v : o.vary) axes.push_back(parse_vary(v));
  const fs::path dir = o.out_dir.empty() ? fs::path("grade-" + fs::path(o.scenario).stem().string()) : fs::path(o.out_dir);
  fs::create_directories(dir);
  const auto runs = combinations(axes);
  std::vector<Row> rows;
  std::vector<ScenarioOutcome::Figure> figures;
  int worst = 0;
  // Every combination is checked first (names, values, the scenario), so that a
  // mistyped --vary fails at once instead of once per run.
  for (std::size_t i = 0; i < runs.size(); ++i) {
    auto check = run_options(o, axes, runs[i], dir, i);
    check.check_only = true;
    const fs::path log = dir / "check.log";
    if (run_logged(check, log) != 0) {
      fmt::print(stderr, "cadmus: error: {} (log {})\n", first_error(log), log.string());
      return 1;
    }
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    auto r = run_options(o, axes, runs[i], dir, i);
    std::string label;
    for (std::size_t a = 0; a < axes.size(); ++a) label += (label.empty() ? "" : " ") + axes[a].name + "=" + runs[i][a];
    Row row{runs[i], {}};
    r.outcome = &row.outcome;
    const fs::path log = dir / fmt::format("run-{}.log", i + 1);
    fmt::print("run {}/{}{}{}: ", i + 1, runs.size(), label.empty() ? "" : " ", label);
    std::fflush(stdout);
    const int rc = run_logged(r, log);
    if (row.outcome.status.empty()) {  // it did not run: say why, from its log
      row.outcome.status = "error";
      row.outcome.reason = first_error(log);
    }
    fmt::print("{}{} (log {})\n", row.outcome.status, row.outcome.reason.empty() ? "" : ": " + row.outcome.reason,
               log.string());
    if (figures.empty()) figures = row.outcome.score;
    worst = std::max(worst, rc);
    rows.push_back(std::move(row));
  }
  const std::string card = scorecard(o, axes, rows, figures);
  std::ofstream(dir / "scorecard.md") << card;
  write_csv(dir / "scorecard.csv", axes, rows, figures);
  fmt::print("\n{}\nscorecard: {} and {}\n", card, (dir / "scorecard.md").string(),
             (dir / "scorecard.csv").string());
  return worst == 0 ? 0 : 1;
}

}  // namespace cadmus::app
