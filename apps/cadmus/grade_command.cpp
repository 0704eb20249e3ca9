#include "grade_command.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "cadmus/error.hpp"
#include "cadmus/campaign/backends.hpp"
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

std::string cell(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "-"; }

// Mean, smallest and largest of each figure over the runs that have it.
struct Summary {
  std::vector<double> mean, low, high;
};

Summary summarise(const std::vector<campaign::RunResult>& rows, std::size_t figures) {
  Summary s;
  for (std::size_t f = 0; f < figures; ++f) {
    double sum = 0.0, low = std::numeric_limits<double>::infinity(), high = -low;
    int n = 0;
    for (const auto& r : rows) {
      if (f >= r.metrics.size() || !std::isfinite(r.metrics[f])) continue;
      const double v = r.metrics[f];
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
std::string scorecard(const GradeOptions& o, const campaign::Campaign& c, const std::vector<campaign::RunResult>& rows) {
  std::string out = "# Scorecard" + (o.title.empty() ? "" : ": " + o.title) + "\n\n";
  out += "scenario: " + o.scenario + "\n";
  std::string command;
  for (const auto& a : o.controller) command += (command.empty() ? "" : " ") + a;
  out += "controller: " + (command.empty() ? std::string("the scenario's own") : command) + "\n\n";
  std::string header = "| run |", rule = "|---|";
  for (const auto& a : c.grid) {
    header += " " + a.name + " |";
    rule += "---|";
  }
  header += " status |";
  rule += "---|";
  for (const auto& f : c.metrics) {
    header += " " + f.name + (f.unit.empty() ? "" : " [" + f.unit + "]") + " |";
    rule += "---:|";
  }
  out += header + "\n" + rule + "\n";
  for (const auto& r : rows) {
    std::string line = fmt::format("| {} |", r.index);
    for (const auto& v : r.values) line += " " + v.second + " |";
    line += " " + r.status + " |";
    for (double v : r.metrics) line += " " + cell(v) + " |";
    out += line + "\n";
  }
  const auto s = summarise(rows, c.metrics.size());
  const std::pair<const char*, const std::vector<double>*> lines[] = {
      {"mean", &s.mean}, {"lowest", &s.low}, {"highest", &s.high}};
  for (const auto& [label, values] : lines) {
    std::string line = fmt::format("| {} |", label);
    for (std::size_t a = 0; a < c.grid.size(); ++a) line += " |";
    line += " |";
    for (double v : *values) line += " " + cell(v) + " |";
    out += line + "\n";
  }
  return out;
}

void write_csv(const fs::path& file, const campaign::Campaign& c, const std::vector<campaign::RunResult>& rows) {
  std::ofstream out(file);
  out << "run";
  for (const auto& a : c.grid) out << "," << a.name;
  out << ",status";
  for (const auto& f : c.metrics) out << "," << f.name;
  out << "\n";
  for (const auto& r : rows) {
    out << r.index;
    for (const auto& v : r.values) out << "," << v.second;
    out << "," << r.status;
    for (double v : r.metrics) out << "," << (std::isfinite(v) ? fmt::format("{:.17g}", v) : "");
    out << "\n";
  }
  if (!out) throw Error(ErrorCode::io, "cannot write '" + file.string() + "'");
}

// A YAML double-quoted string.
std::string yaml_text(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

// The grade as a campaign file in its folder: every --vary a grid axis, the
// scenario's whole score its metrics, each run's files beside the scorecard.
std::string campaign_text(const GradeOptions& o, const std::vector<Axis>& axes) {
  std::string out = "# Written by cadmus grade; `cadmus campaign` runs it again.\n";
  out += "scenario: " + yaml_text(fs::absolute(o.scenario).lexically_normal().string()) + "\n";
  if (!o.title.empty()) out += "title: " + yaml_text(o.title) + "\n";
  if (!o.controller.empty()) {
    std::string words;
    for (const auto& a : o.controller) words += (words.empty() ? "" : ", ") + yaml_text(a);
    out += "controller: [" + words + "]\n";
  }
  // The controller runs where grade was typed, as its command was written there.
  out += "controller_folder: " + yaml_text(fs::current_path().string()) + "\n";
  if (!axes.empty()) {
    out += "grid:\n";
    for (const auto& a : axes) {
      std::string values;
      for (const auto& v : a.values) values += (values.empty() ? "" : ", ") + yaml_text(v);
      out += "  " + yaml_text(a.name) + ": [" + values + "]\n";
    }
  }
  return out + "record: csv\nresults: .\nruns: .\n";
}

std::string label(const campaign::RunResult& r) {
  std::string out;
  for (const auto& [k, v] : r.values) out += (out.empty() ? "" : " ") + k + "=" + v;
  return out;
}

// The campaign grade wrote, read back; a problem in it is one of the options the
// user typed, so it is said of `--vary NAME`, not of a line of the generated file.
campaign::Campaign read_as_typed(const fs::path& file) {
  try {
    return campaign::read_campaign(file);
  } catch (const Error& e) {
    if (e.diagnostics().empty()) throw;
    std::vector<Diagnostic> typed;
    for (auto d : e.diagnostics()) {
      static constexpr std::string_view grid = "grid parameter '";
      if (d.file == file.string() && d.message.rfind(grid, 0) == 0) {
        const auto end = d.message.find('\'', grid.size());
        const std::string name = d.message.substr(grid.size(), end - grid.size());
        std::string rest = d.message.substr(end + 1);
        if (const auto set = rest.find("--set " + name + ": "); set != std::string::npos)
          rest.erase(set, name.size() + 8);  // the value's own check speaks of --set
        d.message = "--vary " + name + rest;
        d.file = "cadmus grade";
        d.line = 0;
      }
      typed.push_back(std::move(d));
    }
    throw Error(e.code(), std::move(typed));
  }
}

}  // namespace

int grade_command(const GradeOptions& o) {
  std::vector<Axis> axes;
  for (const auto& v : o.vary) axes.push_back(parse_vary(v));
  const fs::path dir = o.out_dir.empty() ? fs::path("grade-" + fs::path(o.scenario).stem().string()) : fs::path(o.out_dir);
  fs::create_directories(dir);
  const fs::path file = dir / "campaign.yaml";
  std::ofstream(file) << campaign_text(o, axes);
  // Every name and value is checked first (the scenario, each varied name and
  // value against the plant), so a mistyped --vary fails at once.
  const auto c = read_as_typed(file);
  const auto plans = campaign::plan_runs(c);
  // A grade is always graded afresh: the controller may have changed since.
  for (const auto& p : plans) fs::remove(campaign::result_path(c, p.index));
  campaign::PoolOptions pool;
  pool.jobs = o.jobs;
  pool.on_result = [&](const campaign::RunResult& r, std::size_t, std::size_t total) {
    const auto& reason = r.reason.substr(0, r.reason.find('\n'));
    fmt::print("run {}/{}{}{}: {}{} (log {})\n", r.index, total, r.values.empty() ? "" : " ", label(r), r.status,
               reason.empty() ? "" : ": " + reason, (c.results / campaign::log_name(c, r.index)).string());
    std::fflush(stdout);
  };
  fs::path self = fs::read_symlink("/proc/self/exe");
  campaign::run_pool(c, plans, {self, {"campaign-run", c.file.string()}}, pool);
  const auto rows = campaign::collect(c, plans);
  campaign::write_tables(c, rows);
  bool all_ran = true;
  for (const auto& r : rows) all_ran = all_ran && r.complete();
  const std::string card = scorecard(o, c, rows);
  std::ofstream(dir / "scorecard.md") << card;
  write_csv(dir / "scorecard.csv", c, rows);
  fmt::print("\n{}\nscorecard: {} and {}\n", card, (dir / "scorecard.md").string(),
             (dir / "scorecard.csv").string());
  return all_ran ? 0 : 1;
}

}  // namespace cadmus::app
