#include "grade_command.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "cadmus/error.hpp"
#include "cadmus/session.hpp"
#include "run_summary.hpp"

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

// What a graded run ended with: its status (or "error" when it could not
// run), why, and its score figures.
struct Outcome {
  std::string status, reason;
  std::vector<run::ScoreValue> score;
};

struct Row {
  std::vector<std::string> values;  // of the varied names
  Outcome outcome;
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
                      const std::vector<run::ScoreValue>& figures) {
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
               const std::vector<run::ScoreValue>& figures) {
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

// The options of run i: the controller, the varied values, its recording
// and its log (which the controller program writes to as well).
SessionOptions run_options(const GradeOptions& o, const std::vector<Axis>& axes,
                           const std::vector<std::string>& values, const fs::path& dir, std::size_t i) {
  SessionOptions r;
  r.controller = o.controller;
  r.monitor = false;
  r.record = (dir / fmt::format("run-{}.csv", i + 1)).string();
  r.controller_output = (dir / fmt::format("run-{}.log", i + 1)).string();
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (axes[a].name == "seed") {
      char* end = nullptr;
      const auto seed = std::strtoull(values[a].c_str(), &end, 10);
      if (values[a].empty() || *end != '\0' || values[a][0] == '-') {
        throw Error(ErrorCode::invalid_argument, "--vary seed: '" + values[a] + "' is not a seed (0 or more)");
      }
      r.seed = seed;
    } else {
      r.sets.push_back(axes[a].name + "=" + values[a]);
    }
  }
  return r;
}

// The head of a run's log: what this run was.
std::string log_head(const GradeOptions& o, const std::vector<Axis>& axes, const std::vector<std::string>& values,
                     const SessionOptions& r) {
  std::string out = "scenario: " + o.scenario + "\n";
  if (r.seed) out += fmt::format("seed: {}\n", *r.seed);
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (axes[a].name != "seed") out += axes[a].name + ": " + values[a] + "\n";
  }
  return out;
}

// One run; its outcome, with the run's summary appended to its log.
Outcome run_logged(const GradeOptions& o, SessionOptions r, const std::string& head) {
  const std::string log = r.controller_output;
  std::ofstream(log, std::ios::trunc) << head;
  Outcome out;
  std::string text;
  try {
    auto session = Session::open(o.scenario, std::move(r));
    if (session.report().seed && head.find("seed:") == std::string::npos) {
      text += fmt::format("seed: {}\n", session.report().seed);
    }
    session.run();
    const auto& report = session.finish();
    text += run_summary(report);
    out.status = std::string(run::to_string(report.status));
    out.reason = report.reason;
    out.score = report.score;
  } catch (const Error& e) {
    out.status = "error";
    out.reason = e.what();
    text += std::string("cadmus: error: ") + e.what() + "\n";
  }
  std::ofstream(log, std::ios::app) << text;
  return out;
}

}  // namespace

int grade_command(const GradeOptions& o) {
  std::vector<Axis> axes;
  for (const auto& v : o.vary) axes.push_back(parse_vary(v));
  const fs::path dir = o.out_dir.empty() ? fs::path("grade-" + fs::path(o.scenario).stem().string()) : fs::path(o.out_dir);
  fs::create_directories(dir);
  const auto runs = combinations(axes);
  // Every combination is checked first (names, values, the scenario), so that a
  // mistyped --vary fails at once instead of once per run.
  for (std::size_t i = 0; i < runs.size(); ++i) {
    (void)Session::open(o.scenario, run_options(o, axes, runs[i], dir, i));
  }
  std::vector<Row> rows;
  std::vector<run::ScoreValue> figures;
  bool all_ran = true;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto r = run_options(o, axes, runs[i], dir, i);
    std::string label;
    for (std::size_t a = 0; a < axes.size(); ++a) label += (label.empty() ? "" : " ") + axes[a].name + "=" + runs[i][a];
    fmt::print("run {}/{}{}{}: ", i + 1, runs.size(), label.empty() ? "" : " ", label);
    std::fflush(stdout);
    Row row{runs[i], run_logged(o, r, log_head(o, axes, runs[i], r))};
    fmt::print("{}{} (log {})\n", row.outcome.status, row.outcome.reason.empty() ? "" : ": " + row.outcome.reason,
               r.controller_output);
    if (figures.empty()) figures = row.outcome.score;
    all_ran = all_ran && (row.outcome.status == "finished" || row.outcome.status == "stopped");
    rows.push_back(std::move(row));
  }
  const std::string card = scorecard(o, axes, rows, figures);
  std::ofstream(dir / "scorecard.md") << card;
  write_csv(dir / "scorecard.csv", axes, rows, figures);
  fmt::print("\n{}\nscorecard: {} and {}\n", card, (dir / "scorecard.md").string(),
             (dir / "scorecard.csv").string());
  return all_ran ? 0 : 1;
}

}  // namespace cadmus::app
