// One result file per run (runs/run-N.result, JSON): written by the worker
// when the run ends, or by the pool when the worker died or timed out, always
// whole (a temporary file renamed over it), so that resuming can trust it.
#include <fmt/core.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cadmus/campaign/results.hpp"
#include "cadmus/error.hpp"

namespace cadmus::campaign {
namespace {

namespace fs = std::filesystem;

std::string relative_name(const Campaign& c, const std::string& file) {
  return (c.runs_folder / file).lexically_relative(c.results).string();
}

nlohmann::json values_json(const std::vector<std::pair<std::string, std::string>>& values) {
  auto out = nlohmann::json::array();
  for (const auto& [k, v] : values) out.push_back({k, v});
  return out;
}

}  // namespace

std::string log_name(const Campaign& c, std::size_t index) { return relative_name(c, fmt::format("run-{}.log", index)); }

std::string recording_name(const Campaign& c, std::size_t index) {
  if (c.record == "none") return "";
  return relative_name(c, fmt::format("run-{}.{}", index, c.record));
}

fs::path result_path(const Campaign& c, std::size_t index) { return c.runs_folder / fmt::format("run-{}.result", index); }

void write_result(const Campaign& c, const RunResult& r) {
  nlohmann::json j;
  j["index"] = r.index;
  j["status"] = r.status;
  j["reason"] = r.reason;
  j["seed"] = r.seed;
  j["values"] = values_json(r.values);
  auto metrics = nlohmann::json::array();
  // JSON has no NaN: a figure without a value is null.
  for (double v : r.metrics) metrics.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json());
  j["metrics"] = metrics;
  j["wall_s"] = r.wall_s;
  const fs::path file = result_path(c, r.index);
  const fs::path temporary = file.string() + ".tmp";
  fs::create_directories(file.parent_path());
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << j.dump() << "\n";
    out.flush();
    if (!out) throw Error(ErrorCode::io, "cannot write the run's result '" + temporary.string() + "'");
  }
  fs::rename(temporary, file);
}

std::optional<RunResult> read_result(const Campaign& c, const RunPlan& plan) {
  std::ifstream in(result_path(c, plan.index));
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  try {
    const auto j = nlohmann::json::parse(text.str());
    RunResult r;
    r.index = j.at("index").get<std::size_t>();
    r.status = j.at("status").get<std::string>();
    r.reason = j.at("reason").get<std::string>();
    r.seed = j.at("seed").get<std::uint64_t>();
    for (const auto& p : j.at("values")) r.values.emplace_back(p.at(0).get<std::string>(), p.at(1).get<std::string>());
    for (const auto& m : j.at("metrics")) r.metrics.push_back(m.is_null() ? std::numeric_limits<double>::quiet_NaN() : m.get<double>());
    r.wall_s = j.value("wall_s", 0.0);
    // Made for this run as planned now, or it is another run's.
    if (r.index != plan.index || r.values != plan.values || (plan.seed && r.seed != *plan.seed)) return std::nullopt;
    if (r.metrics.size() != c.metrics.size()) return std::nullopt;
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

namespace {

bool holds(const Rule& rule, double v) {
  if (!std::isfinite(v)) return false;
  switch (rule.op) {
    case Rule::Op::less: return v < rule.value;
    case Rule::Op::less_equal: return v <= rule.value;
    case Rule::Op::greater: return v > rule.value;
    case Rule::Op::greater_equal: return v >= rule.value;
    case Rule::Op::equal: return v == rule.value;
    case Rule::Op::not_equal: return v != rule.value;
  }
  return false;
}

}  // namespace

std::string failed_rule(const Campaign& c, const RunResult& r) {
  for (const auto& rule : c.rules) {
    for (std::size_t m = 0; m < c.metrics.size() && m < r.metrics.size(); ++m) {
      if (c.metrics[m].name == rule.metric && !holds(rule, r.metrics[m])) return rule.text;
    }
  }
  return "";
}

bool passes(const Campaign& c, const RunResult& r) { return r.complete() && failed_rule(c, r).empty(); }

std::vector<RunResult> collect(const Campaign& c, const std::vector<RunPlan>& plans) {
  std::vector<RunResult> out;
  for (const auto& p : plans) {
    if (auto r = read_result(c, p)) {
      out.push_back(std::move(*r));
      continue;
    }
    RunResult pending;
    pending.index = p.index;
    pending.seed = p.seed.value_or(0);
    pending.values = p.values;
    pending.metrics.assign(c.metrics.size(), std::numeric_limits<double>::quiet_NaN());
    out.push_back(std::move(pending));
  }
  return out;
}

}  // namespace cadmus::campaign
