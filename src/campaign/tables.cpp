// runs.csv (one row per run, full precision, for scripts and for comparing
// two backends' results) and summary.md (what a person reads first).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "cadmus/campaign/results.hpp"
#include "cadmus/error.hpp"

namespace cadmus::campaign {
namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string full(double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : ""; }
std::string short_number(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "-"; }

std::string verdict(const Campaign& c, const RunResult& r) {
  if (!r.complete()) return "-";
  return passes(c, r) ? "pass" : "fail";
}

std::string seed_text(const RunResult& r) { return r.status == "pending" && r.seed == 0 ? "" : std::to_string(r.seed); }

// Larger is worse unless a rule asks for a value above something.
bool larger_is_worse(const Campaign& c, const std::string& metric) {
  for (const auto& rule : c.rules) {
    if (rule.metric == metric) return !(rule.op == Rule::Op::greater || rule.op == Rule::Op::greater_equal);
  }
  return true;
}

struct Spread {
  int n = 0;
  double mean = NAN, sd = NAN, low = NAN, high = NAN;
};

Spread spread(const std::vector<RunResult>& results, std::size_t m) {
  Spread s;
  double sum = 0.0, sq = 0.0;
  for (const auto& r : results) {
    if (!r.complete() || m >= r.metrics.size() || !std::isfinite(r.metrics[m])) continue;
    const double v = r.metrics[m];
    s.low = s.n == 0 ? v : std::min(s.low, v);
    s.high = s.n == 0 ? v : std::max(s.high, v);
    sum += v;
    ++s.n;
  }
  if (s.n == 0) return s;
  s.mean = sum / s.n;
  for (const auto& r : results) {
    if (r.complete() && m < r.metrics.size() && std::isfinite(r.metrics[m])) sq += (r.metrics[m] - s.mean) * (r.metrics[m] - s.mean);
  }
  s.sd = s.n > 1 ? std::sqrt(sq / (s.n - 1)) : 0.0;
  return s;
}

std::string worst_runs(const Campaign& c, const std::vector<RunResult>& results, std::size_t m) {
  std::vector<const RunResult*> have;
  for (const auto& r : results) {
    if (r.complete() && m < r.metrics.size() && std::isfinite(r.metrics[m])) have.push_back(&r);
  }
  const bool larger = larger_is_worse(c, c.metrics[m].name);
  std::stable_sort(have.begin(), have.end(), [&](const RunResult* a, const RunResult* b) {
    return larger ? a->metrics[m] > b->metrics[m] : a->metrics[m] < b->metrics[m];
  });
  std::string out;
  for (std::size_t i = 0; i < have.size() && i < 3; ++i) {
    out += fmt::format("{}run {} ({})", out.empty() ? "" : ", ", have[i]->index, short_number(have[i]->metrics[m]));
  }
  return out.empty() ? "-" : out;
}

std::string values_text(const RunResult& r) {
  std::string out;
  for (const auto& [k, v] : r.values) out += (out.empty() ? "" : " ") + k + "=" + v;
  return out.empty() ? "-" : out;
}

std::string counts(const Campaign& c, const std::vector<RunResult>& results) {
  int complete = 0, passed = 0, failures = 0, pending = 0;
  for (const auto& r : results) {
    if (r.complete()) {
      ++complete;
      passed += passes(c, r) ? 1 : 0;
    } else if (r.status == "pending") {
      ++pending;
    } else {
      ++failures;
    }
  }
  return fmt::format("{} runs: {} complete ({} passed, {} failed a rule), {} failed to run, {} not run yet\n",
                     results.size(), complete, passed, complete - passed, failures, pending);
}

}  // namespace

std::string runs_csv(const Campaign& c, const std::vector<RunResult>& results) {
  std::string out = "run";
  for (const auto& n : parameter_names(c)) out += "," + csv_field(n);
  out += ",seed,status,verdict";
  for (const auto& m : c.metrics) out += "," + csv_field(m.name);
  out += ",log,recording\n";
  for (const auto& r : results) {
    out += std::to_string(r.index);
    for (const auto& [k, v] : r.values) out += "," + csv_field(v);
    out += "," + seed_text(r) + "," + r.status + "," + verdict(c, r);
    for (double v : r.metrics) out += "," + full(v);
    out += "," + csv_field(log_name(c, r.index)) + "," + csv_field(r.status == "pending" ? "" : recording_name(c, r.index)) + "\n";
  }
  return out;
}

std::string summary_md(const Campaign& c, const std::vector<RunResult>& results) {
  std::string out = "# Campaign" + (c.title.empty() ? "" : ": " + c.title) + "\n\n";
  out += "campaign: " + c.file.string() + "\nscenario: " + c.scenario.string() + "\n";
  if (c.seed) out += fmt::format("seed: {}\n", *c.seed);
  out += "\n" + counts(c, results);
  if (!c.rules.empty()) {
    out += "\npass rules:";
    for (const auto& rule : c.rules) out += " `" + rule.text + "`";
    out += "\n";
  }
  if (!c.metrics.empty()) {
    out += "\n| metric | runs | mean | std dev | lowest | highest | worst runs |\n|---|---:|---:|---:|---:|---:|---|\n";
    for (std::size_t m = 0; m < c.metrics.size(); ++m) {
      const auto s = spread(results, m);
      out += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", c.metrics[m].name, s.n, short_number(s.mean),
                         short_number(s.sd), short_number(s.low), short_number(s.high), worst_runs(c, results, m));
    }
  }
  std::string failed, ruled;
  for (const auto& r : results) {
    if (!r.complete() && r.status != "pending") {
      failed += fmt::format("| {} | {} | {} | {} | {} |\n", r.index, values_text(r), r.status, r.reason.substr(0, 200), log_name(c, r.index));
    } else if (r.complete() && !passes(c, r)) {
      ruled += fmt::format("| {} | {} | `{}` | {} |\n", r.index, values_text(r), failed_rule(c, r), log_name(c, r.index));
    }
  }
  if (!failed.empty()) out += "\n## Runs that failed\n\n| run | values | status | reason | log |\n|---:|---|---|---|---|\n" + failed;
  if (!ruled.empty()) out += "\n## Runs that failed a rule\n\n| run | values | rule | log |\n|---:|---|---|---|\n" + ruled;
  return out;
}

void write_tables(const Campaign& c, const std::vector<RunResult>& results) {
  std::filesystem::create_directories(c.results);
  const std::pair<const char*, std::string> files[] = {{"runs.csv", runs_csv(c, results)}, {"summary.md", summary_md(c, results)}};
  for (const auto& [name, text] : files) {
    const auto path = c.results / name;
    const auto temporary = path.string() + ".tmp";
    {
      std::ofstream out(temporary, std::ios::trunc);
      out << text;
      if (!out) throw Error(ErrorCode::io, "cannot write '" + temporary + "'");
    }
    std::filesystem::rename(temporary, path);
  }
}

}  // namespace cadmus::campaign
